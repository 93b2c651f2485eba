// What one simulation run is (RunSpec: the identity a sweep schedules and
// resumes by) and everything it produces (RunRecord: one row of `runs` plus
// its child-table rows, see docs/RESULTS.md). Records travel from worker
// processes or MPI ranks to the one process that owns the database as JSON.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace swarmnet::results {

using ParamList = std::vector<std::pair<std::string, std::string>>;

struct RunSpec {
  std::string scenario;
  uint64_t seed = 1;
  uint64_t run = 1;
  ParamList params;  // the overrides this run applies to the scenario
  // A digest of the resolved scenario this spec runs (its TOML after every
  // override; ContentDigest), or empty. Part of the key, so editing the base
  // file makes its runs new runs instead of keeping old results as done.
  std::string content;

  // Stable identity for resume: scenario, params sorted by name (then value),
  // seed and run, as "scenario|name=value,...|seed=S|run=R" with '%', '|',
  // ',' and '=' inside names and values percent-encoded, so distinct specs
  // never share a key and the order the params were given in does not matter;
  // then "|content=D" when `content` is set.
  std::string Key() const;
};

// Schema version 3: the link graph per snapshot (docs/models/connectivity.md).
struct LinkSnapshotRow {
  int snapshot = 0, a = 0, b = 0;  // node ids, a < b
  double success_ab = 0, success_ba = 0, snr_ab_db = 0, snr_ba_db = 0;
  double path_loss_db = 0, obstruction_db = 0;
  bool linked = false, bridge = false;
};
struct ConnectivityRow {
  int snapshot = 0;
  double t_s = 0;
  int nodes = 0, links = 0, components = 0, largest_component = 0;
  double lambda2 = 0, lambda2_weighted = 0;  // NaN: not computed (NULL)
  int bridges = 0, articulation_points = 0;
};
struct ArticulationPointRow {
  int snapshot = 0, node = 0;
};
struct RouteSnapshotRow {
  int flow_id = 0, snapshot = 0;
  int hops = -1;     // -1: no route (NULL)
  std::string path;  // space-separated node ids src..dst, '' if none
};

struct RunRecord {
  std::string scenario, algorithm;
  std::string status = "ok";  // "ok" | "failed"
  std::string error;          // why it failed; empty when ok
  uint64_t seed = 0, run = 0;
  double sim_time_s = 0, wall_time_s = 0;
  uint64_t events = 0;
  std::string started_at;  // ISO 8601 UTC, "2024-05-01T12:00:00Z"
  std::string swarmnet_version;
  ParamList params;  // every effective parameter

  // NaN in a double field (a mean over no packets) is stored as SQL NULL and
  // JSON null, and read back as NaN.
  struct Flow {
    int flow_id = 0, src_node = 0, dst_node = 0;
    uint64_t tx_packets = 0, rx_packets = 0, rx_bytes = 0;
    double mean_delay_s = 0;
  };
  struct FlowSnapshot {
    int flow_id = 0, snapshot = 0;
    double t_start_s = 0, t_end_s = 0;
    uint64_t rx_bytes = 0;
    double throughput_bps = 0;
  };
  struct TrajectoryPoint {
    int node = 0, snapshot = 0;
    double t_s = 0, x = 0, y = 0;
    bool alive = true;
  };
  struct VehicleEvent {
    int node = 0;
    double t_s = 0;
    std::string kind;
  };
  struct NodeStat {
    int node = 0;
    std::string layer, name;
    double value = 0;
  };
  struct WorldItem {
    std::string kind;
    int id = 0;
    double x = 0, y = 0, radius = 0;
    std::string geometry;
  };
  // One injected fault rule and what it did (table `faults`). -1 in
  // node/tx/rx means any (NULL in the database); end_s < 0: until the end.
  struct Fault {
    int rule = 0;
    std::string kind;
    int node = -1, tx = -1, rx = -1;
    double start_s = 0, end_s = -1;
    double probability = 1;
    int bits = 1;
    double ber = 0;
    bool above_fcs = false;
    uint64_t matched = 0, dropped = 0, corrupted = 0, bits_flipped = 0, downs = 0, ups = 0;
  };
  // What vehicle `node` knew at the start of snapshot `snapshot` (table
  // knowledge_snapshots): items other than its own position; ages over its
  // vehicle and threat items, NaN (NULL) when it holds none.
  struct KnowledgeSnapshot {
    int node = 0, snapshot = 0;
    int known = 0;
    double max_age_s = 0, mean_age_s = 0;
  };
  // Where threat `threat` was at the start of snapshot `snapshot`.
  struct ThreatPoint {
    int threat = 0, snapshot = 0;
    double t_s = 0, x = 0, y = 0;
  };
  std::vector<Flow> flows;
  std::vector<FlowSnapshot> flow_snapshots;
  std::vector<TrajectoryPoint> trajectories;
  std::vector<VehicleEvent> vehicle_events;
  std::vector<NodeStat> node_stats;
  std::vector<WorldItem> world;
  std::vector<Fault> faults;
  std::vector<LinkSnapshotRow> link_snapshots;
  std::vector<ConnectivityRow> connectivity;
  std::vector<ArticulationPointRow> articulation_points;
  std::vector<RouteSnapshotRow> route_snapshots;
  std::vector<KnowledgeSnapshot> knowledge_snapshots;
  std::vector<ThreatPoint> threat_snapshots;
  // Aerial relays (tables relay_events, relay_nodes; empty without relays).
  struct RelayEvent {
    double t_s = 0;
    std::string kind;  // dispatch | recall | request | ack | lost
    int node = 0;
    double x = 0, y = 0;
  };
  struct RelayNode {
    int node = 0;
    double altitude_m = 0, flight_distance_m = 0, airtime_s = 0;
    uint64_t frames = 0;
  };
  std::vector<RelayEvent> relay_events;
  std::vector<RelayNode> relay_nodes;
};

// A record for a run that produced nothing but an error: identity from the
// spec, status "failed".
RunRecord FailedRecord(const RunSpec& spec, std::string error);

// The current time as ISO 8601 UTC, for RunRecord::started_at.
std::string UtcNowIso8601();

std::string ToJson(const RunRecord& record);
// Throws std::runtime_error naming the missing or mistyped field.
RunRecord RunRecordFromJson(std::string_view json);

// The compact binary form the sweep's worker pool sends from a worker to
// the coordinator (detail/worker-processes.h): every field in declaration
// order, numbers in the machine's own byte order, so only for two processes
// of one program (MPI ranks, which may be different builds on different
// machines, send JSON). Decode checks a magic, a format number, every
// length against the bytes left and that nothing trails, and throws
// std::runtime_error otherwise; a round trip keeps every field (NaN too).
std::string EncodeRunRecord(const RunRecord& record);
RunRecord DecodeRunRecord(std::string_view bytes);

// Field-by-field equality with NaN == NaN (what a round trip preserves).
bool SameRecord(const RunRecord& a, const RunRecord& b);

}  // namespace swarmnet::results
