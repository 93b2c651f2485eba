#include "swarmnet/wifi/helper/wifi-helper.h"

#include <stdexcept>

#include "swarmnet/core/mobility-model.h"
#include "swarmnet/core/simulation.h"
#include "swarmnet/wifi/mac/aarf-rate-manager.h"
#include "swarmnet/wifi/mac/arf-rate-manager.h"
#include "swarmnet/wifi/mac/constant-rate-manager.h"

namespace swarmnet {

WirelessChannel& WifiChannelHelper::Create(Simulation& sim) const {
  PropagationChain chain = BuildPropagationChain(*this, sim.Config().seed, sim.Config().run);
  return sim.Make<WirelessChannel>(sim, std::move(chain.loss), ConstantSpeedPropagationDelay(),
                                   channel);
}

WifiNetDevice& WifiHelper::Install(WirelessChannel& channel, Node& node) const {
  WifiPhyConfig pc = phy;
  pc.standard = standard;
  const WifiMode* mode = FindMode(standard, rate_mbps);
  if (mode == nullptr) {
    throw std::invalid_argument("WifiHelper: rate_mbps " + std::to_string(rate_mbps) +
                                " is not a rate of " + std::string(StandardName(standard)) +
                                " (allowed: " + AllowedRatesText(standard) + ")");
  }
  std::unique_ptr<RateManager> rates;
  switch (rate_control) {
    case RateControl::kConstant:
      rates = std::make_unique<ConstantRateManager>(*mode);
      break;
    case RateControl::kArf:
      rates = std::make_unique<ArfRateManager>(standard);
      break;
    case RateControl::kAarf:
      rates = std::make_unique<AarfRateManager>(standard);
      break;
  }
  if (rates == nullptr) {
    throw std::invalid_argument("WifiHelper: rate_control must be one of " +
                                EnumChoiceList<RateControl>());
  }
  Simulation& sim = node.Sim();
  auto p = std::make_unique<WifiPhy>(sim, pc, node.Id());
  channel.Attach(*p, node.Get<MobilityModel>(), antenna_height_m);
  auto m = std::make_unique<DcfMac>(sim, *p, std::move(rates),
                                    Mac48Address::FromNodeIndex(node.Id()), mac);
  auto dev = std::make_unique<WifiNetDevice>(std::move(p), std::move(m));
  WifiNetDevice& ref = *dev;
  node.AddDevice(std::move(dev));
  channel.SetNetDevice(channel.DeviceCount() - 1, &ref);
  return ref;
}

std::vector<WifiNetDevice*> WifiHelper::Install(WirelessChannel& channel,
                                                const NodeContainer& nodes) const {
  std::vector<WifiNetDevice*> out;
  for (Node* n : nodes) out.push_back(&Install(channel, *n));
  return out;
}

}  // namespace swarmnet
