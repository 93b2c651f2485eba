#include "swarmnet/experiment/node-stats.h"

#include <string_view>

#include "swarmnet/core/counter-fields.h"
#include "swarmnet/routing/dsr/dsr-counters.h"
#include "swarmnet/swarm/knowledge-exchange.h"
#include "swarmnet/swarm/relay-service.h"
#include "swarmnet/swarm/swarm-controller.h"
#include "swarmnet/wifi/channel/wireless-channel.h"
#include "swarmnet/wifi/mac/dcf-mac.h"
#include "swarmnet/wifi/phy/wifi-phy.h"

namespace swarmnet {

namespace {
template <DescribedCounters C>
void AppendNames(const C& c, std::vector<std::string>* out) {
  ForEachCounter(c, [&](std::string_view name, uint64_t) { out->emplace_back(name); });
}
}  // namespace

std::vector<NodeStatLayer> NodeStatLayers() {
  std::vector<NodeStatLayer> layers;
  layers.push_back(
      {"phy", "WifiPhy::Counters", "every node (vehicles, then the server, then the AVs)", {}});
  AppendNames(WifiPhy::Counters{}, &layers.back().names);
  layers.push_back({"mac", "DcfMac::Counters", "every node", {}});
  AppendNames(DcfMac::Counters{}, &layers.back().names);
  layers.push_back({"dsr", "DsrCounters", "every node", {}});
  AppendNames(DsrCounters{}, &layers.back().names);
  layers.push_back({"control",
                    "SwarmController::Counters, KnowledgeExchange::Counters",
                    "the server's node (totals over the swarm)",
                    {}});
  AppendNames(SwarmController::Counters{}, &layers.back().names);
  AppendNames(KnowledgeExchange::Counters{}, &layers.back().names);
  layers.push_back({"channel",
                    "WirelessChannel::Counters",
                    "the server's node (the one channel all nodes share)",
                    {}});
  AppendNames(WirelessChannel::Counters{}, &layers.back().names);
  layers.push_back({"relay",
                    "RelayService::Counters",
                    "the server's node, when relays.mode is not none (totals over the swarm)",
                    {}});
  AppendNames(RelayService::Counters{}, &layers.back().names);
  return layers;
}

std::string NodeStatsMarkdown() {
  std::string out = "| layer | from | nodes | names |\n|---|---|---|---|\n";
  for (const NodeStatLayer& l : NodeStatLayers()) {
    out += "| `" + l.layer + "` | `" + l.source + "` | " + l.nodes + " | ";
    for (size_t i = 0; i < l.names.size(); ++i) out += (i ? ", `" : "`") + l.names[i] + "`";
    out += " |\n";
  }
  return out;
}

}  // namespace swarmnet
