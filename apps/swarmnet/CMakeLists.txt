# The `swarmnet` command: main.cc and one <name>-command.cc per subcommand
# (see command.h and the table in main.cc). Everything behind the commands is
# the swarmnet::experiment library; this program only parses and prints.
find_package(nlohmann_json 3 REQUIRED)
file(GLOB swarmnet_app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
# The replay viewer (viewer/): its HTML, CSS and JavaScript are real files in
# the repository, embedded into the program at build time as byte arrays
# (cmake/embed-files.cmake); `swarmnet replay` inlines them into the page.
set(swarmnet_viewer_dir ${PROJECT_SOURCE_DIR}/viewer)
# The scripts in the order they are concatenated (one concern each).
set(swarmnet_viewer_js decode geometry draw relays charts controls main)
list(TRANSFORM swarmnet_viewer_js PREPEND ${swarmnet_viewer_dir}/src/)
list(TRANSFORM swarmnet_viewer_js APPEND .js)
list(JOIN swarmnet_viewer_js "|" swarmnet_viewer_js_joined)
set(swarmnet_viewer_cc ${CMAKE_CURRENT_BINARY_DIR}/viewer-assets.cc)
add_custom_command(OUTPUT ${swarmnet_viewer_cc}
  COMMAND ${CMAKE_COMMAND} -DOUT=${swarmnet_viewer_cc} -DNAMESPACE=swarmnet::cli::assets
          "-DFILES=kViewerHtml=${swarmnet_viewer_dir}/index.html,kViewerCss=${swarmnet_viewer_dir}/viewer.css,kSweepHtml=${swarmnet_viewer_dir}/sweep.html,kViewerJs=${swarmnet_viewer_js_joined}"
          -P ${PROJECT_SOURCE_DIR}/cmake/embed-files.cmake
  DEPENDS ${swarmnet_viewer_dir}/index.html ${swarmnet_viewer_dir}/viewer.css
          ${swarmnet_viewer_dir}/sweep.html ${swarmnet_viewer_js}
          ${PROJECT_SOURCE_DIR}/cmake/embed-files.cmake
  COMMENT "Embedding the replay viewer (viewer/)" VERBATIM)
add_executable(swarmnet ${swarmnet_app_sources} ${swarmnet_viewer_cc})
target_link_libraries(swarmnet PRIVATE swarmnet::experiment CLI11::CLI11
  nlohmann_json::nlohmann_json)
swarmnet_warnings(swarmnet)
install(TARGETS swarmnet RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
