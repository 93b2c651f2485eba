// What a run's node_stats rows are called. Each layer's names come from its
// counters struct's own field table (core/counter-fields.h), the same table
// SwarmSimulation walks to write the rows, so the database, this list and
// the table in docs/RESULTS.md (checked by a test) cannot drift apart.
#pragma once

#include <string>
#include <vector>

namespace swarmnet {

struct NodeStatLayer {
  std::string layer;               // node_stats.layer
  std::string source;              // the counters struct it comes from
  std::string nodes;               // which nodes have rows
  std::vector<std::string> names;  // node_stats.name, in table order
};

// phy, mac, dsr, control, relay -- in the order SwarmSimulation writes them.
std::vector<NodeStatLayer> NodeStatLayers();

// The list as the Markdown table docs/RESULTS.md carries.
std::string NodeStatsMarkdown();

}  // namespace swarmnet
