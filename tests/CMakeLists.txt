find_package(GTest REQUIRED)
include(GoogleTest)

add_library(swarmnet_test_support STATIC support/alloc-counter.cc support/bianchi-model.cc)
target_include_directories(swarmnet_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)

# One GoogleTest program per module: tests/<module>/*-test.cc, linked to the
# libraries given after the module's name.
function(swarmnet_module_tests module)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*-test.cc)
  list(FILTER srcs EXCLUDE REGEX "sweep-mpi-test\\.cc$")  # its own main, under mpiexec
  if(NOT srcs)
    return()
  endif()
  add_executable(swarmnet-${module}-tests ${srcs})
  target_link_libraries(swarmnet-${module}-tests PRIVATE ${ARGN} swarmnet_test_support
    GTest::gtest GTest::gtest_main)
  target_include_directories(swarmnet-${module}-tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  swarmnet_warnings(swarmnet-${module}-tests)
  # A unity build where CMAKE_UNITY_BUILD is on (scripts/test), like the
  # libraries: a program's files share translation units, so two test files
  # of one module may not both define a file-local name (anonymous namespace,
  # `static`), nor may a helper take the name of a type in the headers
  # (`Packet`, `Node`): helpers are named after their file (`DeviceNet`,
  # `PcapNode`; docs/TESTING.md, "Unity builds of the tests"). (GoogleTest's
  # header precompiled per program saved about 1 s of CPU per test file, but
  # GCC 12 at -O2 then reported false -Warray-bounds errors on std::string
  # operator+ in experiment tests, so it is not used.)
  gtest_discover_tests(swarmnet-${module}-tests TEST_PREFIX "${module}." DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS ${module})
endfunction()

swarmnet_module_tests(core swarmnet::core)
foreach(module wifi mobility control swarm experiment)
  if(TARGET swarmnet::${module})
    swarmnet_module_tests(${module} swarmnet::${module})
  endif()
endforeach()
# The routing library needs only core; its tests build their stacks on wifi devices.
if(TARGET swarmnet::routing)
  swarmnet_module_tests(routing swarmnet::routing swarmnet::wifi)
endif()
# The closed-loop controller tests build whole stacks with SwarmSimulation.
target_link_libraries(swarmnet-swarm-tests PRIVATE swarmnet::experiment)
# Tests may look at a module's internals (schema, MPI protocol).
target_include_directories(swarmnet-experiment-tests PRIVATE ${PROJECT_SOURCE_DIR}/experiment/src)
target_compile_definitions(swarmnet-experiment-tests PRIVATE
  SWARMNET_SCENARIOS_DIR="${CMAKE_SOURCE_DIR}/examples/scenarios"
  SWARMNET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# White-box tests of a module's internals (headers under <module>/src, not
# installed) include them as "<folder>/<file>.h".
if(TARGET swarmnet-routing-tests)
  target_include_directories(swarmnet-routing-tests PRIVATE ${PROJECT_SOURCE_DIR}/routing/src)
endif()
# The wire property tests share their properties with the fuzz targets.
foreach(t swarmnet-wifi-tests swarmnet-routing-tests)
  if(TARGET ${t})
    target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
  endif()
endforeach()

# Example scripts: exit codes of the command-line contract.
if(SWARMNET_BUILD_EXAMPLES)
  add_test(NAME cli.bad-option-exits-2
    COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:hello-events> -DARGS=--no-such-option -DEXPECT=2
      -DMATCH=no-such-option -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect-exit.cmake)
  add_test(NAME cli.bad-value-exits-2
    COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:hello-events> -DARGS=--customers=abc -DEXPECT=2
      -DMATCH=customers -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect-exit.cmake)
  add_test(NAME cli.help-exits-0
    COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:hello-events> -DARGS=--help -DEXPECT=0
      -DMATCH=customers -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect-exit.cmake)
  add_test(NAME examples.hello-events COMMAND hello-events --customers=20000)
  # RTS/CTS must at least double delivered throughput with hidden terminals.
  add_test(NAME examples.hidden-terminal-rts-helps
    COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:hidden-terminal> "-DARGS_A=--rts=0 --duration=5"
      "-DARGS_B=--rts=1 --duration=5" -DRATIO_PERCENT=200
      -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/compare-throughput.cmake)
  # Our 802.11 (and IPv4/UDP) bytes as Wireshark sees them, both link types.
  add_test(NAME pcap.tshark-decodes-radiotap
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/tshark-check.sh $<TARGET_FILE:wifi-saturation>
      --stations=3 --rts=1 --duration=0.05 --warmup=0)
  add_test(NAME pcap.tshark-decodes-80211
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/tshark-check.sh $<TARGET_FILE:wifi-saturation>
      --stations=3 --duration=0.05 --warmup=0 --pcap-format=80211 --standard=80211a --rate=54)
  # The internet stack's ARP, IPv4 and UDP (unicast and broadcast) as tshark decodes them.
  add_test(NAME pcap.tshark-decodes-arp-ipv4-udp
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/tshark-check.sh $<TARGET_FILE:udp-two-nodes>
      --packets=20 --size=700)
  # The link graph of Fig. 3's swarm: one line per snapshot and the summary.
  add_test(NAME examples.swarm-connectivity
    COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:swarm-connectivity> "-DARGS=--duration=6"
      -DEXPECT=0 "-DMATCH=snap +t_s +links.* 5 +5.0 +[0-9]+ +[1-9] .*snapshots [67], split into more than one component in [0-9]"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect-exit.cmake)
  # The same from C++ with Algorithm 2 in band and the connectivity term on.
  add_test(NAME examples.swarm-connectivity-inband-term
    COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:swarm-connectivity>
      "-DARGS=--duration=6 --inband --connectivity-weight=1000 --lambda2-min=1"
      -DEXPECT=0 "-DMATCH=snapshots [67], split into more than one component in [0-9]+, mean lambda2 [0-9]"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect-exit.cmake)
  add_test(NAME examples.swarm-connectivity-bad-threshold-exits-2
    COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:swarm-connectivity> -DARGS=--threshold=0
      -DEXPECT=2 -DMATCH=link_threshold -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect-exit.cmake)
  add_test(NAME examples.link-behind-obstacle COMMAND link-behind-obstacle --frames=20 --step=5)
  set_tests_properties(examples.link-behind-obstacle PROPERTIES
    PASS_REGULAR_EXPRESSION "25.0 +-[0-9.]+ +0.00 +[0-9.]+ +1.000")
  # The paper's three flows: exits 0 and every flow delivers something.
  add_test(NAME examples.paper-flows-static
    COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:paper-flows-static> "-DARGS=--duration=3"
      -DEXPECT=0 "-DMATCH=flow1 0->3 tx=[1-9][0-9]* rx=[1-9].*flow2 2->0 tx=[1-9][0-9]* rx=[1-9].*flow3 1->2 tx=[1-9][0-9]* rx=[1-9]"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect-exit.cmake)
  add_test(NAME examples.paper-flows-static-bad-rate-exits-2
    COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:paper-flows-static> -DARGS=--rate=0 -DEXPECT=2
      -DMATCH=rate -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect-exit.cmake)
  # DSR examples: the classic random-waypoint benchmark delivers most packets
  # (a short, small run), the grid runs and delivers, bad options exit 2.
  add_test(NAME examples.dsr-random-waypoint
    COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:dsr-random-waypoint>
      "-DARGS=--nodes=20 --width=800 --height=300 --sources=5 --duration=60 --start-spread=10"
      -DEXPECT=0 "-DMATCH=pdr=0[.][89]" -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect-exit.cmake)
  add_test(NAME examples.dsr-random-waypoint-bad-speed-exits-2
    COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:dsr-random-waypoint> -DARGS=--min-speed=0
      -DEXPECT=2 -DMATCH=min-speed -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect-exit.cmake)
  add_test(NAME examples.dsr-bad-config-exits-2
    COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:grid-dsr-cbr> -DARGS=--dsr-max-salvage-count=16
      -DEXPECT=2 -DMATCH=max_salvage_count -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect-exit.cmake)
  # Fault injection: node 2 fails and recovers at the given times, bad windows exit 2.
  add_test(NAME examples.faults-dsr-diamond
    COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:faults-dsr-diamond> "-DARGS=--duration=14"
      -DEXPECT=0 "-DMATCH=t=5.000 s  rule 0: node 2 fails.*t=12.000 s  rule 0: node 2 recovers.*flow 0->3: tx=[1-9]"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect-exit.cmake)
  add_test(NAME examples.faults-dsr-diamond-bad-window-exits-2
    COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:faults-dsr-diamond> "-DARGS=--fail=5 --recover=3"
      -DEXPECT=2 -DMATCH=end -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect-exit.cmake)
  add_test(NAME examples.grid-dsr-cbr
    COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:grid-dsr-cbr> "-DARGS=--duration=3"
      -DEXPECT=0 "-DMATCH=delivered_packets=[1-9]" -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect-exit.cmake)
  # The line of scripts/compare-ns3: four nodes 10 m apart all hear each other,
  # so the three light flows are delivered almost completely; bad options exit 2.
  add_test(NAME examples.line-dsr-cbr
    COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:line-dsr-cbr> "-DARGS=--duration=5"
      -DEXPECT=0 "-DMATCH=delivery_ratio=(0[.]9[5-9]|1[.]0)" -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect-exit.cmake)
  add_test(NAME examples.line-dsr-cbr-bad-spacing-exits-2
    COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:line-dsr-cbr> -DARGS=--spacing=0
      -DEXPECT=2 -DMATCH=spacing -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect-exit.cmake)
  # tshark's DSR dissector reads our Route Requests, Replies and Source Routes.
  add_test(NAME pcap.tshark-decodes-dsr
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/tshark-dsr-check.sh $<TARGET_FILE:dsr-random-waypoint>
      --nodes=10 --width=600 --height=300 --sources=3 --duration=20 --start-spread=5)
  add_test(NAME determinism.dsr-random-waypoint
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/determinism.sh $<TARGET_FILE:dsr-random-waypoint>
      --nodes=10 --width=600 --height=300 --sources=3 --duration=20 --start-spread=5)
  # The paper's closed-loop scenario: CSV output, the four figures run, bad options exit 2.
  add_test(NAME examples.paper-scenario-csv
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/paper-scenario-csv.sh $<TARGET_FILE:paper-scenario>
      --figure=2 --duration=12)
  foreach(fig 3 4 5)
    add_test(NAME examples.paper-scenario-fig${fig}
      COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:paper-scenario> "-DARGS=--figure=${fig} --duration=25"
        -DEXPECT=0 "-DMATCH=flow1 0->3 tx=[1-9]" -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect-exit.cmake)
  endforeach()
  add_test(NAME examples.paper-scenario-inband
    COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:paper-scenario>
      "-DARGS=--figure=4 --exchange=inband --duration=15" -DEXPECT=0 "-DMATCH=flow3 1->2 tx=[1-9]"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect-exit.cmake)
  add_test(NAME examples.swarm-two-obstacles
    COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:swarm-two-obstacles> "-DARGS=--algorithm=2"
      -DEXPECT=0 "-DMATCH=reached the target.*flow 0->2: tx=[1-9][0-9]* rx=[1-9].*mission over"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect-exit.cmake)
  add_test(NAME examples.paper-scenario-bad-figure-exits-2
    COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:paper-scenario> -DARGS=--figure=7 -DEXPECT=2
      -DMATCH=figure -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect-exit.cmake)
  add_test(NAME determinism.paper-scenario
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/determinism.sh $<TARGET_FILE:paper-scenario>
      --figure=4 --exchange=inband --duration=8)
  # Same seed + run => byte-identical results (stdout and every pcap file).
  add_test(NAME determinism.line-dsr-cbr
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/determinism.sh $<TARGET_FILE:line-dsr-cbr> --duration=3)
  add_test(NAME determinism.wifi-saturation
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/determinism.sh $<TARGET_FILE:wifi-saturation>
      --stations=5 --duration=0.3 --warmup=0)
  add_test(NAME determinism.hidden-terminal
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/determinism.sh $<TARGET_FILE:hidden-terminal>
      --rts=1 --duration=0.3)
  add_test(NAME examples.wifi-saturation-bad-rate-exits-2
    COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:wifi-saturation> -DARGS=--rate=3 -DEXPECT=2
      -DMATCH=5.5 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect-exit.cmake)
endif()

# The swarmnet command-line program (apps/swarmnet): runs the binary and
# checks its JSON against independently computed numbers and its exit codes.
if(TARGET swarmnet)
  find_package(nlohmann_json 3 REQUIRED)
  add_executable(swarmnet-cli-tests cli/swarmnet-link-test.cc)
  target_link_libraries(swarmnet-cli-tests PRIVATE nlohmann_json::nlohmann_json
    GTest::gtest GTest::gtest_main)
  target_compile_definitions(swarmnet-cli-tests PRIVATE
    SWARMNET_CLI_PATH="$<TARGET_FILE:swarmnet>")
  add_dependencies(swarmnet-cli-tests swarmnet)
  swarmnet_warnings(swarmnet-cli-tests)
  gtest_discover_tests(swarmnet-cli-tests TEST_PREFIX "cli." DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS cli)
endif()

# Model validation: simulations against independent analytical references.
if(SWARMNET_BUILD_EXAMPLES AND SWARMNET_BUILD_VALIDATION)
  add_executable(swarmnet-validation-tests validation/bianchi-validation-test.cc)
  target_link_libraries(swarmnet-validation-tests PRIVATE swarmnet_test_support GTest::gtest
    GTest::gtest_main)
  target_compile_definitions(swarmnet-validation-tests PRIVATE
    SWARMNET_WIFI_SATURATION="$<TARGET_FILE:wifi-saturation>")
  add_dependencies(swarmnet-validation-tests wifi-saturation)
  swarmnet_warnings(swarmnet-validation-tests)
  gtest_discover_tests(swarmnet-validation-tests TEST_PREFIX "validation." DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS validation TIMEOUT 900)
  # The full tables of docs/VALIDATION.md (scripts/validate), not run by ctest.
  add_executable(bianchi-table validation/bianchi-table.cc)
  target_link_libraries(bianchi-table PRIVATE swarmnet_test_support)
  swarmnet_warnings(bianchi-table)
endif()

# The obstruction-reuse approximation's error and cost (docs/models/propagation.md,
# scripts/obstruction-reuse-table); a small run in ctest checks that the exact
# row has no error and that 0.1 m reuses and is approximate.
if(NOT SWARMNET_SANITIZE)
  add_executable(obstruction-reuse-table validation/obstruction-reuse-table.cc)
  target_link_libraries(obstruction-reuse-table PRIVATE swarmnet::experiment)
  swarmnet_warnings(obstruction-reuse-table)
  add_test(NAME validation.obstruction-reuse-table
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/validation/obstruction-reuse-check.sh
      $<TARGET_FILE:obstruction-reuse-table>)
  set_tests_properties(validation.obstruction-reuse-table PROPERTIES LABELS validation TIMEOUT 300)
endif()

# The shadowing experiment (docs/EXPERIMENT-SHADOWING.md): scripts/relay-experiment
# on 2 run numbers of 20 s gives every row and column finite, and each remedy's
# runs do what its keys say (AVs from t = 0 and counted in the graph, requests
# before any dispatch, the link term changes the paths, the loss rule drops
# knowledge). Label validation: a statistical script, like scripts/validate;
# the sanitizer pass of scripts/test leaves it out.
if(TARGET swarmnet)
  find_package(Python3 3.9 COMPONENTS Interpreter REQUIRED)
  add_test(NAME validation.relay-experiment
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/experiment/relay-experiment-test.py
      ${PROJECT_SOURCE_DIR} $<TARGET_FILE:swarmnet> ${CMAKE_CURRENT_BINARY_DIR}/relay-experiment)
  set_tests_properties(validation.relay-experiment PROPERTIES LABELS validation TIMEOUT 600)
  # scripts/delivery-floor-table (docs/models/wifi-phy.md, "The delivery
  # floor") on a tiny sweep: a row per floor, paired changes, fewer
  # deliveries at the higher floor, and a missing sweep file refused.
  add_test(NAME validation.delivery-floor-table
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/validation/delivery-floor-check.sh
      ${PROJECT_SOURCE_DIR} $<TARGET_FILE:swarmnet> ${CMAKE_CURRENT_BINARY_DIR}/delivery-floor-table)
  set_tests_properties(validation.delivery-floor-table PROPERTIES LABELS validation TIMEOUT 300)
endif()

# A user's script outside the tree builds against `cmake --install`.
if(NOT SWARMNET_SANITIZE)
  add_test(NAME install.out-of-tree-script
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install-test -DCXX=${CMAKE_CXX_COMPILER}
      -DEXAMPLE_SOURCE=${CMAKE_SOURCE_DIR}/examples/paper-scenario.cc
      "-DEXAMPLE_ARGS=--figure=2;--duration=5;--db=${CMAKE_CURRENT_BINARY_DIR}/install-test/fig2.db"
      "-DEXAMPLE_MATCH=flow1 0->3 tx=[1-9]" -DPLOT_DB=${CMAKE_CURRENT_BINARY_DIR}/install-test/fig2.db
      -P ${CMAKE_CURRENT_SOURCE_DIR}/install/run.cmake)
  set_tests_properties(install.out-of-tree-script PROPERTIES LABELS install TIMEOUT 600)
endif()

# The swarmnet program end to end, and the experiment library under MPI.
if(TARGET swarmnet)
  if(SWARMNET_HAVE_MPI)
    enable_language(C)  # FindMPI's C probe (see experiment/CMakeLists.txt)
    find_package(MPI COMPONENTS C REQUIRED)
  endif()
  # Open MPI itself leaks at MPI_Finalize (its MCA components, loaded with
  # dlopen, so LeakSanitizer cannot even name them for a suppression file):
  # under the sanitizers the MPI tests keep address/UB checking, without the
  # leak report.
  set(mpi_env "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  if(SWARMNET_SANITIZE)
    list(APPEND mpi_env "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  endif()
  if(SWARMNET_HAVE_MPI)
    add_executable(swarmnet-sweep-mpi-test experiment/sweep-mpi-test.cc)
    target_link_libraries(swarmnet-sweep-mpi-test PRIVATE swarmnet::experiment MPI::MPI_C
      GTest::gtest)
    target_include_directories(swarmnet-sweep-mpi-test PRIVATE ${PROJECT_SOURCE_DIR}/experiment/src
      ${CMAKE_CURRENT_SOURCE_DIR}/experiment)
    target_compile_definitions(swarmnet-sweep-mpi-test PRIVATE SWARMNET_HAVE_MPI=1
      OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
    swarmnet_warnings(swarmnet-sweep-mpi-test)
    add_test(NAME mpi.sweep COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 --oversubscribe
      $<TARGET_FILE:swarmnet-sweep-mpi-test>)
    set_tests_properties(mpi.sweep PROPERTIES LABELS mpi TIMEOUT 120
      ENVIRONMENT "${mpi_env};OMPI_MCA_rmaps_base_oversubscribe=1")
  endif()

  # kill -9 in the middle of `swarmnet sweep`, then resume.
  add_test(NAME sweep.kill-resume COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/experiment/kill-resume.sh
    $<TARGET_FILE:swarmnet> ${CMAKE_CURRENT_SOURCE_DIR}/cli/kill-resume-sweep.toml)
  set_tests_properties(sweep.kill-resume PROPERTIES SKIP_RETURN_CODE 77 LABELS cli TIMEOUT 600)

  # The worker pool: -j 1 = -j 2 = -j 3 table by table; SIGKILL of the
  # coordinator then resume, and of one worker then --retry-failed, give the
  # uninterrupted sweep's database.
  add_test(NAME sweep.worker-pool COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/sweep-pool.sh
    $<TARGET_FILE:swarmnet> ${CMAKE_CURRENT_SOURCE_DIR}/cli/kill-resume-sweep.toml)
  set_tests_properties(sweep.worker-pool PROPERTIES SKIP_RETURN_CODE 77 LABELS cli TIMEOUT 600)

  # SIGKILL at 16 + 16 seeded random points of `swarmnet run` and `swarmnet
  # sweep`: integrity_check, no half-written run, resume completes exactly.
  # Under the sanitizers 8 + 8, drawn the same way (half of each series in
  # the last 15 % of the command, where results are written): the code
  # killed and resumed is the same, what ASan adds is memory checking of it,
  # and every kill costs up to a whole run of the instrumented program
  # (docs/TESTING.md, "What scripts/test runs").
  set(kill_random_kills 16)
  if(SWARMNET_SANITIZE)
    set(kill_random_kills 8)
  endif()
  add_test(NAME sweep.kill-random COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/experiment/kill-random.sh
    $<TARGET_FILE:swarmnet> ${CMAKE_CURRENT_SOURCE_DIR}/cli/kill-random-sweep.toml
    ${kill_random_kills} 14)
  set_tests_properties(sweep.kill-random PROPERTIES SKIP_RETURN_CODE 77 LABELS cli TIMEOUT 600)

  # The bad-input corpus (docs/TESTING.md): every scenario and sweep file
  # under cli/bad-input/, and every --set line of cli/bad-input/set.list, is
  # exit 2 with a message naming the key, and writes no database.
  set(bad_input_tests "")
  file(GLOB bad_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad-input/scenario/*
    ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad-input/sweep/* ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad-input/plot/*
    ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad-input/replay/*)
  list(FILTER bad_files EXCLUDE REGEX "\\.expect$")
  foreach(f IN LISTS bad_files)
    get_filename_component(dir ${f} DIRECTORY)
    get_filename_component(mode ${dir} NAME)
    get_filename_component(name ${f} NAME_WE)
    set(mode_arg run)
    if(mode MATCHES "^(sweep|plot|replay)$")
      set(mode_arg ${mode})
    endif()
    list(APPEND bad_input_tests bad-input.${mode}.${name})
    add_test(NAME bad-input.${mode}.${name}
      COMMAND ${CMAKE_COMMAND} -DSWARMNET=$<TARGET_FILE:swarmnet> -DMODE=${mode_arg} -DFILE=${f}
        -DWORK=${CMAKE_CURRENT_BINARY_DIR}/bad-input/${mode}-${name}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad-input.cmake)
  endforeach()
  file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad-input/set.list set_lines ENCODING UTF-8)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad-input/set.list)
  set(i 0)
  foreach(line IN LISTS set_lines)
    if(line MATCHES "^#" OR NOT line MATCHES "^(.*) \\| (.*) \\| (.*)$")
      continue()
    endif()
    math(EXPR i "${i} + 1")
    string(REPLACE "\\n" "\n" assignment "${CMAKE_MATCH_3}")
    list(APPEND bad_input_tests bad-input.set.${i})
    add_test(NAME bad-input.set.${i}
      COMMAND ${CMAKE_COMMAND} -DSWARMNET=$<TARGET_FILE:swarmnet> -DMODE=set "-DSET=${assignment}"
        "-DKEY=${CMAKE_MATCH_1}" "-DMESSAGE=${CMAKE_MATCH_2}"
        -DWORK=${CMAKE_CURRENT_BINARY_DIR}/bad-input/set-${i}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad-input.cmake)
  endforeach()
  set_property(TEST ${bad_input_tests} PROPERTY LABELS "cli;bad-input")
  set_property(TEST ${bad_input_tests} PROPERTY TIMEOUT 90)

  # swarmnet merge: a split sweep merged equals the whole, bad inputs exit 2
  # with OUT unchanged, SIGKILL at 12 seeded random points leaves OUT as it
  # was or complete.
  add_test(NAME cli.swarmnet-merge COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/swarmnet-merge.sh
    $<TARGET_FILE:swarmnet> 12 7)
  set_tests_properties(cli.swarmnet-merge PROPERTIES SKIP_RETURN_CODE 77 LABELS cli TIMEOUT 600)
  # The generated `swarm` world at N = 8 end to end, deterministic byte for byte.
  add_test(NAME cli.swarm-scenario COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/swarm-scenario.sh
    $<TARGET_FILE:swarmnet>)
  set_tests_properties(cli.swarm-scenario PROPERTIES LABELS cli TIMEOUT 600)

  # The swarmnet run/sweep/plot/scenarios subcommands end to end.
  add_test(NAME cli.swarmnet-commands COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/swarmnet-commands.sh
    $<TARGET_FILE:swarmnet> ${CMAKE_SOURCE_DIR}/examples/scenarios)
  set_tests_properties(cli.swarmnet-commands PROPERTIES SKIP_RETURN_CODE 77 LABELS cli TIMEOUT 600)
  # swarmnet replay: the page's file, a sweep's index, bad input.
  add_test(NAME cli.replay COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/replay-commands.sh
    $<TARGET_FILE:swarmnet>)
  set_tests_properties(cli.replay PROPERTIES SKIP_RETURN_CODE 77 LABELS cli TIMEOUT 300)
  # The replay viewer in headless Chromium (tests/browser/; docs/VIEWER.md):
  # skipped (77, with the reason) where chromium, node or playwright-core are
  # missing; scripts/test sets SWARMNET_BROWSER_TEST_REQUIRED=1 so it must run.
  foreach(mode fig2 relays swarm1000)
    add_test(NAME browser.replay-${mode}
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/browser/run-replay-test.sh $<TARGET_FILE:swarmnet>
        ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/browser-${mode} ${mode})
    set_tests_properties(browser.replay-${mode} PROPERTIES SKIP_RETURN_CODE 77 LABELS browser
      TIMEOUT 900)
  endforeach()
  if(SWARMNET_HAVE_MPI)
    add_test(NAME mpi.swarmnet-sweep COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/swarmnet-mpi-sweep.sh
      $<TARGET_FILE:swarmnet> ${MPIEXEC_EXECUTABLE})
    set_tests_properties(mpi.swarmnet-sweep PROPERTIES LABELS mpi TIMEOUT 300
      ENVIRONMENT "${mpi_env}")
  endif()
endif()

# Every code block of README.md and docs/**/*.md runs or is checked
# (tests/docs/run-doc-blocks.py; the convention is in docs/ARCHITECTURE.md),
# globbed when the test runs, so a new document is covered without a
# reconfigure; and the runner rejects a fixture of broken blocks.
if(TARGET swarmnet AND SWARMNET_BUILD_EXAMPLES)
  find_package(Python3 3.9 COMPONENTS Interpreter REQUIRED)
  set(doc_blocks ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/run-doc-blocks.py
    --source ${PROJECT_SOURCE_DIR} --build ${CMAKE_BINARY_DIR} --cxx ${CMAKE_CXX_COMPILER}
    "--include=$<TARGET_PROPERTY:swarmnet_swarmnet,INTERFACE_INCLUDE_DIRECTORIES>")
  add_test(NAME docs.examples COMMAND ${doc_blocks}
    --scratch ${CMAKE_CURRENT_BINARY_DIR}/doc-examples)
  add_test(NAME docs.examples-catch-broken COMMAND ${doc_blocks}
    --scratch ${CMAKE_CURRENT_BINARY_DIR}/doc-examples-broken --expect-every-block-fails
    ${CMAKE_CURRENT_SOURCE_DIR}/docs/broken/broken.md)
  set_tests_properties(docs.examples docs.examples-catch-broken PROPERTIES LABELS docs
    TIMEOUT 1200)
endif()

# The module layering (docs/ARCHITECTURE.md): no module includes a header of a
# module above or beside it; and the check itself catches a fixture that does.
add_test(NAME architecture.layering
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/architecture/layering.cmake)
add_test(NAME architecture.layering-catches-violation
  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/architecture/violation
    -P ${CMAKE_CURRENT_SOURCE_DIR}/architecture/layering.cmake)
set_tests_properties(architecture.layering-catches-violation PROPERTIES
  PASS_REGULAR_EXPRESSION "routing/src/reaches-into-wifi.cc")
set_tests_properties(architecture.layering architecture.layering-catches-violation PROPERTIES
  LABELS architecture)

# Start order: without timing data of its own (a clean clone, as CI has), ctest
# -j starts tests in descending COST, then in the order they were added, which
# leaves these long cases (tens of seconds each, a minute and more under the
# sanitizers) for the end and the other core idle behind them. The figures are
# rough seconds under ASan (browser: release; docs/PERFORMANCE.md, "Build and
# test time"); only the order matters. Once a build directory has run ctest,
# its measured times take over.
set(swarmnet_test_costs
  browser.replay-swarm1000=95 docs.examples=90 sweep.kill-random=90 cli.swarmnet-merge=20
  sweep.kill-resume=18 sweep.worker-pool=25 cli.swarmnet-commands=15 pcap.tshark-decodes-dsr=14
  install.out-of-tree-script=13 browser.replay-fig2=12 browser.replay-relays=8
  cli.swarm-scenario=8 bad-input.sweep.product-too-large=6 mpi.sweep=6 mpi.swarmnet-sweep=5)
foreach(entry IN LISTS swarmnet_test_costs)
  string(REPLACE "=" ";" entry "${entry}")
  list(GET entry 0 name)
  list(GET entry 1 cost)
  if(TEST ${name})
    set_tests_properties(${name} PROPERTIES COST ${cost})
  endif()
endforeach()
