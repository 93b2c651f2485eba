# cmake -DROOT=<source tree> -P layering.cmake
#
# The layering rule of docs/ARCHITECTURE.md, checked on every #include: a
# module's sources and headers may include swarmnet headers only of itself
# and of the modules below it. Fails naming each file, line and include that
# reaches up or sideways.
#
#   core        <- wifi, routing, mobility, control (each on core alone)
#   routing, mobility, control <- swarm (no radio: LinkBudget) <- experiment
#   (with wifi) <- apps
cmake_minimum_required(VERSION 3.20)
set(allowed_core core)
set(allowed_wifi core wifi)
set(allowed_routing core routing)
set(allowed_mobility core mobility)
set(allowed_control core control)
set(allowed_swarm core routing mobility control swarm)
set(allowed_experiment core wifi routing mobility control swarm experiment)
# folder -> module name (the name in "swarmnet/<name>/...")
set(folders sim-core wifi routing mobility control swarm experiment)
set(names core wifi routing mobility control swarm experiment)

if(NOT ROOT)
  message(FATAL_ERROR "usage: cmake -DROOT=<swarmnet source tree> -P layering.cmake")
endif()
set(violations "")
set(checked 0)
foreach(folder name IN ZIP_LISTS folders names)
  file(GLOB_RECURSE files ${ROOT}/${folder}/*.h ${ROOT}/${folder}/*.cc)
  foreach(f ${files})
    math(EXPR checked "${checked} + 1")
    file(STRINGS ${f} lines REGEX "^[ \t]*#[ \t]*include[ \t]*[\"<]swarmnet/")
    foreach(line ${lines})
      string(REGEX REPLACE ".*[\"<]swarmnet/([a-z-]+)/.*" "\\1" target "${line}")
      if(NOT target IN_LIST allowed_${name})
        file(RELATIVE_PATH rel ${ROOT} ${f})
        string(APPEND violations "\n  ${rel}: ${line}  (${name} may include: ${allowed_${name}})")
      endif()
    endforeach()
  endforeach()
endforeach()
if(violations)
  message(FATAL_ERROR "layering: includes that reach up or sideways:${violations}")
endif()
message(STATUS "layering: ${checked} files, every include points down")
