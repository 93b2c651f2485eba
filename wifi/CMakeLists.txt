# wifi: 802.11 frames, PHY (modes, durations, error models, reception),
# propagation and obstruction loss, the wireless channel, the DCF MAC.
swarmnet_module(wifi DEPS swarmnet::core)
# Headers under src/ are the module's own (not installed).
target_include_directories(swarmnet_wifi PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
