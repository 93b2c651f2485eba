# Example scripts: each is an ordinary program linking swarmnet::swarmnet,
# exactly as a user's own script would outside the tree.
function(swarmnet_example name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE swarmnet::swarmnet)
  swarmnet_warnings(${name})
endfunction()

file(GLOB example_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
foreach(src ${example_sources})
  get_filename_component(name ${src} NAME_WE)
  swarmnet_example(${name})
endforeach()
