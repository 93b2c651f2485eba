# swarm: the controller bound to a node's network stack -- SwarmController
# (Algorithms 1 and 2 on the simulation clock), the knowledge exchanges (ideal
# link budget or in-band UDP broadcasts) and ControllerHelper. It knows no
# radio: links are judged through core's LinkBudget interface.
swarmnet_module(swarm DEPS swarmnet::control swarmnet::mobility swarmnet::routing)
