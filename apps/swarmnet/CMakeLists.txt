# The `swarmnet` command: main.cc and one <name>-command.cc per subcommand
# (see command.h and the table in main.cc). Everything behind the commands is
# the swarmnet::experiment library; this program only parses and prints.
find_package(nlohmann_json 3 REQUIRED)
file(GLOB swarmnet_app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(swarmnet ${swarmnet_app_sources})
target_link_libraries(swarmnet PRIVATE swarmnet::experiment CLI11::CLI11
  nlohmann_json::nlohmann_json)
swarmnet_warnings(swarmnet)
install(TARGETS swarmnet RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
