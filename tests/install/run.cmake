# Installs the build tree into a fresh prefix, then configures, builds and
# runs a tiny user script against it with find_package(swarmnet); runs a
# copied example script (the paper's Fig. 2 through the library, recorded into
# a results database with --db) and the installed bin/swarmnet's plot on that
# database.
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix
  RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "cmake --install failed: ${rc}")
endif()
# The user's project: the tiny script, plus one of the tree's own example
# scripts copied out as-is (issue #8: a user copies an example and builds it).
file(COPY ${SOURCE_DIR}/ DESTINATION ${WORK_DIR}/project)
if(EXAMPLE_SOURCE)
  file(COPY ${EXAMPLE_SOURCE} DESTINATION ${WORK_DIR}/project)
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${WORK_DIR}/project -B ${WORK_DIR}/build
  -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_BUILD_TYPE=Release
  RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "configuring the out-of-tree script failed: ${rc}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/build RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "building the out-of-tree script failed: ${rc}")
endif()
execute_process(COMMAND ${WORK_DIR}/build/myscript --events=1000 RESULT_VARIABLE rc OUTPUT_VARIABLE out)
message(STATUS "${out}")
if(rc OR NOT out MATCHES "executed 1000 events")
  message(FATAL_ERROR "the out-of-tree script did not run as expected (rc ${rc}): ${out}")
endif()
if(EXAMPLE_SOURCE)
  get_filename_component(example ${EXAMPLE_SOURCE} NAME_WE)
  execute_process(COMMAND ${WORK_DIR}/build/${example} ${EXAMPLE_ARGS} RESULT_VARIABLE rc
    OUTPUT_VARIABLE out)
  if(rc OR NOT out MATCHES "${EXAMPLE_MATCH}")
    message(FATAL_ERROR "the copied example ${example} did not run as expected (rc ${rc}): ${out}")
  endif()
  message(STATUS "copied example ${example} built and ran against the installed package")
endif()

# The installed command reads what the script wrote.
if(PLOT_DB)
  set(swarmnet_bin ${WORK_DIR}/prefix/bin/swarmnet)
  if(NOT EXISTS ${swarmnet_bin})
    message(FATAL_ERROR "cmake --install did not put swarmnet into bin/: ${swarmnet_bin}")
  endif()
  execute_process(COMMAND ${swarmnet_bin} plot ${PLOT_DB} --out ${WORK_DIR}/plots
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc OR NOT EXISTS ${WORK_DIR}/plots/trajectories.svg OR NOT EXISTS ${WORK_DIR}/plots/throughput.svg)
    message(FATAL_ERROR "installed swarmnet plot failed on the script's database (rc ${rc}): ${out} ${err}")
  endif()
  message(STATUS "installed swarmnet plotted the script's run: ${out}")
endif()
