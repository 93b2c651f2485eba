// Builds one closed-loop simulation from a SwarmScenario (world, vehicles on
// ControlledMobility, 802.11 + IPv4 + DSR + UDP, the potential-field
// controller and its knowledge exchange, the flows, the server), runs it,
// and returns everything that was measured, ready for printing, CSV files
// or the results database.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "swarmnet/experiment/results/run-record.h"
#include "swarmnet/experiment/swarm-scenario.h"

namespace swarmnet {

struct SwarmResult {
  struct Flow {
    uint32_t id, src, dst;
    uint64_t tx_packets, rx_packets, rx_bytes;
    double mean_delay_s;
  };
  struct FlowSnapshot {
    uint32_t flow_id, snapshot;
    double t_start_s, t_end_s;
    uint64_t rx_bytes;
    double throughput_bps;
  };
  struct TrajectoryPoint {
    uint32_t node, snapshot;
    double t_s, x, y;
    bool alive;
  };
  struct VehicleEvent {
    uint32_t node;
    double t_s;
    std::string kind;  // destroyed | reached_target | target_updated
  };
  struct NodeStat {
    uint32_t node;
    std::string layer, name;  // layer: phy | mac | dsr | control
    double value;
  };
  struct WorldItem {
    std::string kind;  // obstacle | threat_orbit | target | target_old | start | server
    int id;
    double x, y, radius;
    std::string geometry;  // WKT for polygons, empty otherwise
  };
  // Per vehicle per snapshot, at the slot's start (before that slot's
  // sensing and exchange): the items of its Algorithm 2 knowledge base other
  // than its own position, and the age (now - observed) of its vehicle and
  // threat items, max and mean; NaN when it holds none.
  struct KnowledgeSnapshot {
    uint32_t node, snapshot;
    int known;
    double max_age_s, mean_age_s;
  };
  // Each threat's position at each snapshot's start.
  struct ThreatPoint {
    uint32_t threat, snapshot;
    double t_s, x, y;
  };
  std::vector<Flow> flows;
  std::vector<FlowSnapshot> flow_snapshots;
  std::vector<KnowledgeSnapshot> knowledge_snapshots;
  std::vector<ThreatPoint> threat_snapshots;
  std::vector<TrajectoryPoint> trajectories;
  std::vector<VehicleEvent> vehicle_events;
  std::vector<NodeStat> node_stats;
  std::vector<WorldItem> world;
  // Each [[faults]] rule, in scenario order, with what it did.
  struct Fault {
    FaultSpec spec;
    FaultCounts counts;
  };
  std::vector<Fault> faults;
  // With connectivity.enabled: one row per snapshot (and per flow, link,
  // articulation point), as the results tables of schema version 3.
  std::vector<results::ConnectivityRow> connectivity;
  std::vector<results::LinkSnapshotRow> link_snapshots;
  std::vector<results::ArticulationPointRow> articulation_points;
  std::vector<results::RouteSnapshotRow> route_snapshots;
  // Aerial relays (empty unless relays.mode != none): what the center and
  // the vehicles did, and each AV node (ids after the server).
  std::vector<RelayEvent> relay_events;
  struct RelayNode {
    uint32_t node;
    double altitude_m, flight_distance_m;
    double airtime_s;  // time its PHY spent transmitting
    uint64_t frames;   // PPDUs it transmitted
  };
  std::vector<RelayNode> relay_nodes;
  uint32_t vehicles_alive = 0, vehicles_arrived = 0;
  double sim_time_s = 0;
  uint64_t events = 0;
  double wall_time_s = 0;
};

// Called once per snapshot with (snapshot index, simulated time): progress
// bars hook here.
using SwarmProgress = std::function<void(uint32_t, double)>;

class SwarmController;
class Simulation;
class ConnectivityMonitor;
class WirelessChannel;

// The built simulation, for scripts and tests that want to connect trace
// sources (controller, DSR, MAC) before running:
//
//   SwarmSimulation s(PaperScenario(2));
//   s.Controller().destroyed.Connect([](uint32_t v) { ... });
//   SwarmResult r = s.Run();
class SwarmSimulation {
 public:
  // Throws std::invalid_argument if scenario.Validate() fails.
  explicit SwarmSimulation(const SwarmScenario& scenario);
  ~SwarmSimulation();
  SwarmSimulation(const SwarmSimulation&) = delete;
  SwarmSimulation& operator=(const SwarmSimulation&) = delete;

  Simulation& Sim();
  SwarmController& Controller();
  // The link-graph monitor (connectivity.enabled), null otherwise: connect
  // to its `measured` trace for each snapshot's graph.
  ConnectivityMonitor* Connectivity();
  // The aerial relays and command center (relays.mode != none), null
  // otherwise: connect to its `planned` trace for each placement's input.
  RelayService* Relays();
  // The one wireless channel every node shares: connect to its `delivery`
  // trace, read its counters, InspectLink.
  WirelessChannel& Channel();
  // Runs to the end (time limit or mission over) and collects. Once.
  SwarmResult Run(const SwarmProgress& progress = {});

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// SwarmSimulation(scenario).Run(progress).
SwarmResult RunSwarmScenario(const SwarmScenario& scenario, const SwarmProgress& progress = {});

}  // namespace swarmnet
