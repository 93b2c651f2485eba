// Installs the potential-field controller on vehicle nodes, ns-3 style:
//
//   SwarmController& ctl = sim.Make<SwarmController>(sim, world, config,
//       std::make_unique<InbandExchange>(InbandExchangeConfig{}));
//   ControllerHelper{}.Install(ctl, vehicles);   // after mobility, wifi, internet stack
//   ctl.Start();
//
// Each node needs a ControlledMobility installed as its MobilityModel
// (InstallMobility / MobilityHelper::InstallControlled), a network device as
// device 0, and the internet stack (the inband exchange binds a UDP socket).
#pragma once

#include <cstdint>
#include <vector>

#include "swarmnet/core/node-container.h"
#include "swarmnet/swarm/swarm-controller.h"

namespace swarmnet {

struct ControllerHelper {
  // Returns the vehicle ids, in node order. Throws std::logic_error naming
  // the node if it lacks a ControlledMobility or a network device.
  std::vector<uint32_t> Install(SwarmController& controller, const NodeContainer& nodes) const;
};

}  // namespace swarmnet
