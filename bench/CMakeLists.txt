find_package(benchmark REQUIRED)
# The allocation counter from the tests: benchmarks report allocations per item.
if(NOT TARGET swarmnet_test_support)
  add_library(swarmnet_test_support STATIC ${PROJECT_SOURCE_DIR}/tests/support/alloc-counter.cc)
  target_include_directories(swarmnet_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests/support)
endif()
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*-bench.cc)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  # The event-queue benchmarks use sim-core alone: they build without the stack.
  if(name STREQUAL "event-queue-bench")
    set(libs swarmnet::core)
  else()
    set(libs swarmnet::swarmnet)
  endif()
  target_link_libraries(${name} PRIVATE ${libs} swarmnet_test_support benchmark::benchmark benchmark::benchmark_main)
  swarmnet_warnings(${name})
endforeach()

# Fixed-work driver for callgrind instruction counts.
add_executable(hold-model hold-model.cc)
target_link_libraries(hold-model PRIVATE swarmnet::core)
swarmnet_warnings(hold-model)

# One swarm run without the database, for callgrind (docs/PERFORMANCE.md).
add_executable(swarm-run swarm-run.cc)
target_link_libraries(swarm-run PRIVATE swarmnet::swarmnet)
swarmnet_warnings(swarm-run)
