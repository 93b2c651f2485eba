// The link graph of a set of wifi nodes, measured from the PHY: a link a-b
// exists when a control-size frame at the control rate decodes with at least
// `link_threshold` probability both ways (no interference); its weight is the
// lower of the two success rates. Measure() builds the graph at the current
// simulated time and analyses it (graph-analysis.h); it only reads state, so
// attaching a monitor changes no result of the run.
// docs/models/connectivity.md.
//
//   ConnectivityMonitor mon(budget, {.link_threshold = 0.9});
//   for (uint32_t i = 0; i < n; ++i) mon.Add(i, *devices[i], mobility[i]);
//   mon.measured.Connect([](const ConnectivitySnapshot& s) { ... });
//   ... each snapshot: mon.Measure(k);
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "swarmnet/core/mobility-model.h"
#include "swarmnet/core/net-device.h"
#include "swarmnet/core/simulation.h"
#include "swarmnet/core/traced-callback.h"
#include "swarmnet/experiment/connectivity/graph-analysis.h"
#include "swarmnet/swarm/frame-overhead.h"
#include "swarmnet/wifi/channel/wifi-link-budget.h"

namespace swarmnet {

struct ConnectivityMonitorConfig {
  double link_threshold = 0.9;  // in (0, 1]: success rate both ways for a link
  // MPDU size of the test frame, FCS included; default: the smallest in-band
  // knowledge broadcast (one item, the sender's own state).
  uint32_t frame_bytes = static_cast<uint32_t>(KnowledgeFrameBytes(1));
  bool record_links = false;      // keep a LinkRow per pair with success > 0 either way
  size_t max_eigen_nodes = 1500;  // lambda2 is NaN (not computed) above this many nodes
};

struct LinkRow {
  uint32_t a = 0, b = 0;  // node ids, a < b
  double success_ab = 0, success_ba = 0, snr_ab_db = 0, snr_ba_db = 0;
  double path_loss_db = 0, obstruction_db = 0;  // a -> b
  bool linked = false, bridge = false;
};

struct ConnectivitySnapshot {
  uint32_t snapshot = 0;
  double t_s = 0;
  std::vector<uint32_t> node_ids;            // graph vertex i is node node_ids[i]
  GraphMetrics metrics;                      // vertex indices; the fields below use node ids
  std::vector<uint32_t> articulation_nodes;  // node ids, ascending
  std::vector<LinkRow> links;                // every link, and with record_links every pair > 0
};

class ConnectivityMonitor {
 public:
  // `budget` (its mode is the control rate) must outlive the monitor.
  // Throws std::invalid_argument for a bad config.
  ConnectivityMonitor(Simulation& sim, const WifiLinkBudget& budget,
                      ConnectivityMonitorConfig config = {});

  // Adds a node (device and mobility must outlive the monitor). Node ids
  // must be distinct.
  void Add(uint32_t node_id, const NetDevice& device, const MobilityModel& mobility);
  // Only nodes for which `active(node_id)` is true are vertices (default:
  // all); the swarm leaves destroyed vehicles out.
  void SetActive(std::function<bool(uint32_t)> active) { active_ = std::move(active); }

  // Builds and analyses the graph now; fires `measured` and returns it.
  ConnectivitySnapshot Measure(uint32_t snapshot);

  const ConnectivityMonitorConfig& Config() const { return config_; }
  // Pairs farther apart than this have no chance of a frame (spatial search radius).
  double SearchRangeM() const;

  TracedCallback<const ConnectivitySnapshot&> measured;

 private:
  struct Member {
    uint32_t id;
    const NetDevice* device;
    const MobilityModel* mobility;
  };
  Simulation& sim_;
  const WifiLinkBudget& budget_;
  ConnectivityMonitorConfig config_;
  std::vector<Member> members_;
  std::function<bool(uint32_t)> active_;
  mutable double range_m_ = -1;  // computed once the members are known
};

}  // namespace swarmnet
