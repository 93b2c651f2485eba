# control: the potential-field controller's algorithms -- potential terms,
# gradient step, the world a vehicle senses, its knowledge and the knowledge
# message format. Pure computation on sim-core's geometry and clock: no
# network stack (the binding to a node's stack is the swarm module).
swarmnet_module(control DEPS swarmnet::core Eigen3::Eigen PRIVATE_DEPS Boost::headers)
