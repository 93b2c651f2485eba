# experiment: scenarios and their files, the whole-stack builder
# (SwarmSimulation) and the paper's scenarios, the SQLite results database,
# sweeps (local worker processes and MPI), the link-budget computation. What
# the swarmnet command runs, as a library a C++ script can use too.
find_package(SQLite3 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# FindMPI's C component needs the C language (for its probe, not for our code).
include(CheckLanguage)
check_language(C)
if(CMAKE_C_COMPILER)
  enable_language(C)
  find_package(MPI COMPONENTS C QUIET)
endif()
if(MPI_C_FOUND)
  message(STATUS "swarmnet: MPI found (${MPI_C_LIB_NAMES}): swarmnet sweep --mpi enabled")
else()
  message(STATUS "swarmnet: MPI not found: swarmnet sweep --mpi disabled")
endif()

swarmnet_module(experiment DEPS swarmnet::swarm swarmnet::wifi SQLite::SQLite3
  PRIVATE_DEPS tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json Eigen3::Eigen Boost::headers)
# Internal headers (schema, MPI protocol, TOML helpers) live beside the sources.
target_include_directories(swarmnet_experiment PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(swarmnet_experiment PRIVATE SWARMNET_VERSION="${PROJECT_VERSION}")
if(MPI_C_FOUND)
  # Imported targets' include directories are SYSTEM for their users, which
  # keeps Open MPI's old-style-cast macros out of -Werror. MPI stays private:
  # no public header includes mpi.h.
  target_link_libraries(swarmnet_experiment PRIVATE MPI::MPI_C)
  target_compile_definitions(swarmnet_experiment PRIVATE SWARMNET_HAVE_MPI=1 OMPI_SKIP_MPICXX=1
    MPICH_SKIP_MPICXX=1)
endif()
set(SWARMNET_HAVE_MPI ${MPI_C_FOUND} CACHE INTERNAL "")
