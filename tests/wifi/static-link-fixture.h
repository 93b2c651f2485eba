// Shared fixture of the channel tests that look at one link between static
// nodes (obstacle changes, airborne ends, bounded losses): nodes at fixed
// positions on one channel built by WifiChannelHelper over `world`, 802.11b
// devices, every received power at node 1 recorded, and a broadcast from
// node 0 on request.
#pragma once

#include <memory>
#include <vector>

#include "swarmnet/core/geometry/obstacle-set.h"
#include "swarmnet/core/mobility-model.h"
#include "swarmnet/core/simulation.h"
#include "swarmnet/wifi/helper/wifi-helper.h"

namespace swarmnet::test {

struct StaticLinkFixture {
  // `world` must outlive the fixture; nodes i at positions[i].
  explicit StaticLinkFixture(ObstacleSet& world,
                             const std::vector<Vec2>& positions = {{0, 0}, {30, 0}},
                             WirelessChannelConfig config = {})
      : sim({.seed = 1, .run = 1}), nodes(NodeContainer::Create(sim, positions.size())) {
    for (size_t i = 0; i < positions.size(); ++i) {
      nodes[i].Install<MobilityModel>(std::make_unique<ConstantPositionMobility>(positions[i]));
    }
    WifiChannelHelper helper;
    helper.obstacles = &world;
    helper.channel = config;
    channel = &helper.Create(sim);
    dev = WifiHelper{}.Install(*channel, nodes);
    dev[1]->Phy().rx_begin.Connect(
        [this](const Packet&, const RxInfo& info) { rx_dbm.push_back(info.rx_power_dbm); });
  }
  // A 100-byte broadcast from node 0 at time t.
  void SendAt(Time t) {
    sim.ScheduleAt(t,
                   [this] { dev[0]->Send(sim.NewPacket(100), Mac48Address::Broadcast(), 0x0800); });
  }
  double TxPowerDbm() const { return dev[0]->Phy().Config().tx_power_dbm; }
  double FrequencyHz() const { return dev[0]->Phy().FrequencyHz(); }

  Simulation sim;
  NodeContainer nodes;
  WirelessChannel* channel = nullptr;
  std::vector<WifiNetDevice*> dev;
  std::vector<double> rx_dbm;  // at node 1, in order of reception
};

}  // namespace swarmnet::test
