#include "swarmnet/experiment/connectivity/connectivity-monitor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>

#include "swarmnet/core/geometry/spatial-grid.h"

namespace swarmnet {

ConnectivityMonitor::ConnectivityMonitor(Simulation& sim, const WifiLinkBudget& budget,
                                         ConnectivityMonitorConfig config)
    : sim_(sim), budget_(budget), config_(config) {
  if (!(config_.link_threshold > 0 && config_.link_threshold <= 1)) {
    throw std::invalid_argument("connectivity.link_threshold: must be in (0, 1]");
  }
  if (config_.frame_bytes < 14) {
    throw std::invalid_argument("connectivity.frame_bytes: must be >= 14 (an ACK-size MPDU)");
  }
}

void ConnectivityMonitor::Add(uint32_t node_id, const NetDevice& device,
                              const MobilityModel& mobility) {
  for (const Member& m : members_) {
    if (m.id == node_id) {
      throw std::invalid_argument("ConnectivityMonitor: node " + std::to_string(node_id) +
                                  " added twice");
    }
  }
  members_.push_back({node_id, &device, &mobility});
  range_m_ = -1;
}

double ConnectivityMonitor::SearchRangeM() const {
  if (range_m_ < 0) {
    std::vector<const NetDevice*> devices;
    for (const Member& m : members_) devices.push_back(m.device);
    range_m_ = WifiLinkBudget::MaxLinkRangeM(devices);
  }
  return range_m_;
}

ConnectivitySnapshot ConnectivityMonitor::Measure(uint32_t snapshot) {
  const Time now = sim_.Now();
  ConnectivitySnapshot s;
  s.snapshot = snapshot;
  s.t_s = now.Seconds();
  // Vertices in ascending node id, whatever order they were added in.
  std::vector<const Member*> active;
  for (const Member& m : members_) {
    if (!active_ || active_(m.id)) active.push_back(&m);
  }
  std::sort(active.begin(), active.end(),
            [](const Member* x, const Member* y) { return x->id < y->id; });
  const auto n = static_cast<uint32_t>(active.size());
  std::vector<Vec2> pos(n);
  const double range = SearchRangeM();
  SpatialGrid grid(range > 0 ? range : 1.0);
  for (uint32_t i = 0; i < n; ++i) {
    s.node_ids.push_back(active[i]->id);
    pos[i] = active[i]->mobility->Position(now);
    grid.Update(i, pos[i]);
  }
  UndirectedGraph g{n, {}};
  std::vector<size_t> edge_row;  // edge index -> index in s.links
  std::vector<uint32_t> near;
  for (uint32_t i = 0; i < n; ++i) {
    near.clear();
    grid.VisitCandidates(pos[i], range, [&](uint32_t j) {
      if (j > i && DistanceSquared(pos[i], pos[j]) <= range * range) near.push_back(j);
    });
    std::sort(near.begin(), near.end());  // cell order is a hash order: fix it
    for (uint32_t j : near) {
      const WifiLinkBudget::Report ab =
          budget_.Inspect(*active[i]->device, *active[j]->device, config_.frame_bytes);
      const WifiLinkBudget::Report ba =
          budget_.Inspect(*active[j]->device, *active[i]->device, config_.frame_bytes);
      const bool linked =
          ab.success >= config_.link_threshold && ba.success >= config_.link_threshold;
      if (!linked && !(config_.record_links && (ab.success > 0 || ba.success > 0))) continue;
      LinkRow row{s.node_ids[i], s.node_ids[j],   ab.success,        ba.success, ab.snr_db,
                  ba.snr_db,     ab.path_loss_db, ab.obstruction_db, linked,     false};
      if (linked) {
        g.edges.push_back({i, j, std::min(ab.success, ba.success)});
        edge_row.push_back(s.links.size());
      }
      s.links.push_back(row);
    }
  }
  s.metrics = AnalyseGraph(g, config_.max_eigen_nodes);
  // Bridges come sorted by (a, b) vertex index; vertices are in node-id order.
  if (!s.metrics.bridges.empty()) {
    std::unordered_map<uint64_t, size_t> row_of;
    for (size_t e = 0; e < g.edges.size(); ++e) {
      row_of[(uint64_t{g.edges[e].a} << 32) | g.edges[e].b] = edge_row[e];
    }
    for (const GraphEdge& b : s.metrics.bridges) {
      s.links[row_of.at((uint64_t{b.a} << 32) | b.b)].bridge = true;
    }
  }
  for (uint32_t v : s.metrics.articulation_points) s.articulation_nodes.push_back(s.node_ids[v]);
  measured(s);
  return s;
}

}  // namespace swarmnet
