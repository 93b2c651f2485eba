# sim-core: clock, events, randomness, packets, nodes, geometry, tracing.
# Depends on nothing else of swarmnet's.
swarmnet_module(core DEPS Boost::headers PRIVATE_DEPS CLI11::CLI11)

# The pending-event set behind Simulation (docs/PERFORMANCE.md, "Event queue:
# the hold model"): SWARMNET_EVENT_QUEUE, defined in the top CMakeLists.txt.
if(SWARMNET_EVENT_QUEUE STREQUAL "calendar")
  target_compile_definitions(swarmnet_core PUBLIC SWARMNET_EVENT_QUEUE_CALENDAR)
elseif(SWARMNET_EVENT_QUEUE STREQUAL "array-calendar")
  target_compile_definitions(swarmnet_core PUBLIC SWARMNET_EVENT_QUEUE_ARRAY_CALENDAR)
elseif(NOT SWARMNET_EVENT_QUEUE STREQUAL "heap")
  message(FATAL_ERROR "SWARMNET_EVENT_QUEUE is '${SWARMNET_EVENT_QUEUE}'; allowed values: heap, calendar, array-calendar")
endif()
