# Programs installed into the prefix's bin/.
add_subdirectory(swarmnet)
