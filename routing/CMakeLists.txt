# routing: IPv4, ARP, UDP, DSR, traffic applications and flow statistics.
swarmnet_module(routing DEPS swarmnet::core)
