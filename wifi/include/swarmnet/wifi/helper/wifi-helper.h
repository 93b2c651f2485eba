// Script-level helpers in the ns-3 manner: make a channel, put an 802.11
// device on every node of a container.
//
//   WirelessChannel& channel = WifiChannelHelper{}.Create(sim);
//   auto devices = WifiHelper{.standard = WifiStandard::k80211b, .rate_mbps = 2}
//                      .Install(channel, nodes);
//
// Nodes need a MobilityModel installed first (the channel asks it where the
// node is).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "swarmnet/core/geometry/obstacle-set.h"
#include "swarmnet/core/node-container.h"
#include "swarmnet/wifi/channel/wireless-channel.h"
#include "swarmnet/wifi/device/wifi-net-device.h"
#include "swarmnet/wifi/mac/rate-manager.h"
#include "swarmnet/wifi/propagation/propagation-chain.h"

namespace swarmnet {

// The propagation fields (law, log-distance parameters, shadowing, obstacles,
// obstruction) are PropagationChainConfig's.
struct WifiChannelHelper : PropagationChainConfig {
  WirelessChannelConfig channel;

  // Builds the loss chain (BuildPropagationChain: law, then shadowing, then
  // obstruction) and the channel, owned by `sim`. `obstacles` must outlive
  // the simulation.
  WirelessChannel& Create(Simulation& sim) const;
};

struct WifiHelper {
  WifiStandard standard = WifiStandard::k80211b;
  double rate_mbps = 11;                              // data rate for constant rate control
  RateControl rate_control = RateControl::kConstant;  // kConstant uses rate_mbps
  WifiPhyConfig phy;                                  // its `standard` is replaced by the one above
  DcfMacConfig mac;
  double antenna_height_m = 1.5;

  // Creates one device per node; throws std::invalid_argument naming a bad
  // rate (with the allowed ones).
  std::vector<WifiNetDevice*> Install(WirelessChannel& channel, const NodeContainer& nodes) const;
  WifiNetDevice& Install(WirelessChannel& channel, Node& node) const;
};

}  // namespace swarmnet
