#include "swarmnet/swarm/controller-helper.h"

#include <stdexcept>
#include <string>

#include "swarmnet/core/mobility-model.h"
#include "swarmnet/core/net-device.h"
#include "swarmnet/core/node.h"
#include "swarmnet/mobility/controlled-mobility.h"

namespace swarmnet {

std::vector<uint32_t> ControllerHelper::Install(SwarmController& controller,
                                                const NodeContainer& nodes) const {
  std::vector<uint32_t> ids;
  for (Node* n : nodes) {
    auto* mobility = dynamic_cast<ControlledMobility*>(n->Find<MobilityModel>());
    if (mobility == nullptr) {
      throw std::logic_error("ControllerHelper: node " + std::to_string(n->Id()) +
                             " has no ControlledMobility (install it as its MobilityModel)");
    }
    if (n->DeviceCount() == 0) {
      throw std::logic_error("ControllerHelper: node " + std::to_string(n->Id()) +
                             " has no network device (install wifi first)");
    }
    ids.push_back(controller.AddVehicle(*n, *mobility, n->GetDevice(0)));
  }
  return ids;
}

}  // namespace swarmnet
