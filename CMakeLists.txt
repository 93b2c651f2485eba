cmake_minimum_required(VERSION 3.20)
project(swarmnet VERSION 0.1.0 DESCRIPTION "Packet-level network simulator for potential-field vehicle swarms" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(SWARMNET_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SWARMNET_WERROR "Treat compiler warnings as errors" OFF)
option(SWARMNET_BUILD_BENCH "Build the Google Benchmark programs in bench/" OFF)
option(SWARMNET_BUILD_TESTS "Build the tests" ON)
# The model-validation tests (label validation) and scripts/validate's table
# program; scripts/test's sanitizer pass, which does not run them, leaves them out.
option(SWARMNET_BUILD_VALIDATION "Build the validation tests (tests/validation/)" ON)
option(SWARMNET_BUILD_EXAMPLES "Build the example scripts" ON)
option(SWARMNET_BUILD_APPS "Build the swarmnet command (apps/)" ON)
# The pending-event set behind Simulation (docs/PERFORMANCE.md, "Event queue:
# the hold model"); both pop in the same order, so results do not depend on it.
set(SWARMNET_EVENT_QUEUE "heap" CACHE STRING "Event queue behind Simulation: heap, calendar or array-calendar")
set_property(CACHE SWARMNET_EVENT_QUEUE PROPERTY STRINGS heap calendar array-calendar)
option(SWARMNET_FUZZ "Build the libFuzzer targets in fuzz/ (clang; scripts/fuzz)" OFF)

if(SWARMNET_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# libFuzzer: every library gets coverage instrumentation and ASan/UBSan; the
# fuzz-* programs in fuzz/ add the libFuzzer driver (-fsanitize=fuzzer).
if(SWARMNET_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SWARMNET_FUZZ=ON needs clang (libFuzzer), e.g. "
      "-DCMAKE_CXX_COMPILER=clang++; this is ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
include(cmake/SwarmnetModule.cmake)

find_package(Boost 1.74 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)

add_subdirectory(sim-core)
# In dependency order: each module links only modules listed before it
# (tests/architecture checks the includes against the same order).
foreach(module wifi routing mobility control swarm experiment)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()

# The umbrella target a user script links: swarmnet::swarmnet.
add_library(swarmnet_swarmnet INTERFACE)
add_library(swarmnet::swarmnet ALIAS swarmnet_swarmnet)
set_target_properties(swarmnet_swarmnet PROPERTIES EXPORT_NAME swarmnet)
target_link_libraries(swarmnet_swarmnet INTERFACE ${SWARMNET_MODULE_TARGETS})
install(TARGETS swarmnet_swarmnet EXPORT swarmnetTargets)

if(SWARMNET_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(SWARMNET_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(SWARMNET_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SWARMNET_BUILD_TESTS OR SWARMNET_FUZZ)
  add_subdirectory(fuzz)
endif()
if(SWARMNET_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# --- installation: headers, libraries, CMake package -----------------------
include(CMakePackageConfigHelpers)
install(EXPORT swarmnetTargets NAMESPACE swarmnet:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/swarmnet)
configure_package_config_file(cmake/swarmnetConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/swarmnetConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/swarmnet)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/swarmnetConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/swarmnetConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/swarmnetConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/swarmnet)
