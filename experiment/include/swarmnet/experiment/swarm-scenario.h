// Everything one closed-loop swarm run needs, as plain data: the world
// (area, obstacles, threats and their orbits, target and its scheduled
// changes), the vehicles, the controller, the knowledge exchange, the radio
// stack, the traffic and the run control. The C++ scripts fill it directly,
// scenario files (TOML) are parsed into it, and RunSwarmScenario
// (swarm-simulation.h) builds and runs the simulation from it.
//
// Units: metres, seconds, m/s, rad/s, dBm, bit/s unless a name says otherwise.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "swarmnet/control/gradient-step.h"
#include "swarmnet/control/potential-field.h"
#include "swarmnet/core/fault/fault-rule.h"
#include "swarmnet/core/geometry/rect.h"
#include "swarmnet/core/geometry/vec2.h"
#include "swarmnet/routing/dsr/dsr-config.h"
#include "swarmnet/swarm/frame-overhead.h"
#include "swarmnet/swarm/knowledge-exchange.h"
#include "swarmnet/swarm/relay-service.h"
#include "swarmnet/wifi/channel/wireless-channel.h"
#include "swarmnet/wifi/phy/wifi-mode.h"
#include "swarmnet/wifi/phy/wifi-phy.h"

namespace swarmnet {

struct ObstacleSpec {
  // A circle (radius > 0) or, when `vertices` is non-empty, a polygon.
  Vec2 center{};
  double radius = 0;
  std::vector<Vec2> vertices{};
};

// A threat circling `center` (paper Sec. IV: "move along an unpredictable
// trajectory with an unknown speed"): angular speed redrawn uniformly in
// [omega_min, omega_max] every `speed_change_interval` s (0: constant omega).
struct ThreatSpec {
  Vec2 center{};
  double radius = 1;     // orbit radius
  double omega = 0.2;    // initial angular speed (rad/s, sign = direction)
  double phase = 0;      // initial angle (rad)
  double omega_min = 0;  // used when speed_change_interval > 0
  double omega_max = 0;
  double speed_change_interval = 0;
};

// The target T: a disc (radius 0: a point).
struct TargetSpec {
  Vec2 center{30, 30};
  double radius = 2;
};

// The server's target update (paper Fig. 5): at `time` the target becomes
// `target`, and the server tells the vehicles in `notify` that it can reach.
struct TargetChangeSpec {
  double time = 0;
  TargetSpec target{};
  std::vector<uint32_t> notify{};  // vehicle indices
};

struct FlowSpec {
  uint32_t id = 1;            // numbered as in the paper (1..3)
  uint32_t src = 0, dst = 0;  // vehicle indices
  uint32_t payload_bytes = 512;
  double rate_bps = 200e3;  // offered UDP payload bit rate
  double start = 0.5;
  double stop = -1;  // < 0: until the end
};

// One [[faults]] rule (docs/models/fault-injection.md): a FaultRule with
// node indices (vehicles 0..n-1, the server n; -1: any) and times in
// seconds (end < 0: until the end of the run).
struct FaultSpec {
  FaultKind kind = FaultKind::kDrop;
  int node = -1, tx = -1, rx = -1;
  double start = 0, end = -1;
  double probability = 1;
  uint32_t bits = 1;
  double ber = 0;
  bool above_fcs = false;

  FaultRule ToRule() const;
};

// The link-graph measurement (docs/models/connectivity.md). Off by
// default: a run records exactly what it did before.
struct ConnectivitySpec {
  bool enabled = false;
  double link_threshold = 0.9;  // (0, 1]
  // The smallest in-band knowledge broadcast (one item): 104 bytes.
  uint32_t frame_bytes = static_cast<uint32_t>(KnowledgeFrameBytes(1));
  bool record_links = false;
  uint32_t max_eigen_nodes = 1500;
};

// The parametric swarm world (docs/models/swarm-scenario.md): the paper's
// Fig. 2 setting grown at constant density. vehicles > 0 makes
// GenerateSwarmWorld() own the area, the server, the target, the
// obstacles, the threats, the start positions and the flows, drawn from
// run.seed (not run.run: replications share one world).
struct SwarmLayoutSpec {
  uint32_t vehicles = 0;           // 0: the world is given by the other keys
  double area_per_vehicle = 400;   // m^2 (the paper: 40 m x 40 m for 4)
  double obstacles_per_group = 9;  // per 4 vehicles
  double threats_per_group = 1;    // per 4 vehicles
  uint32_t flows_per_group = 3;    // 0..3: two inside the group, one to the next group
  double flow_rate_bps = 100e3;    // offered payload bit rate of each flow
};

// Aerial relays and event-triggered requests (docs/models/aerial-relays.md).
// AV nodes are numbered after the server: n+1 .. n+count.
struct RelaySpec {
  RelayMode mode = RelayMode::kNone;  // none | always | event
  // annealing | chain-cover (docs/models/aerial-relays.md)
  RelayPlannerKind planner = RelayPlannerKind::kAnnealing;
  uint32_t count = 2;    // AVs available at the center
  double altitude = 20;  // m, flight altitude
  double max_speed = 5;  // m/s
  double r1 = 25;        // m, AV-ground coverage radius (horizontal)
  double r2 = 40;        // m, longest AV-AV / AV-center hop
  // m, ground vehicles this close form one cluster (annealing); 0: singletons
  double r_ground = 0;
  uint16_t port = 5100;              // UDP port of requests and acks
  double loss_threshold = 0.3;       // failed share of unicast frames in a slot
  uint32_t discovery_threshold = 3;  // Route Requests originated in a slot
  // event: which criteria a vehicle requests on (default: loss, discovery)
  RelayCriteria criteria{};
  double link_snr_db = 10;     // dB, a predicted link (articulation, snr_margin) needs this
  double snr_margin_db = 3;    // dB, snr_margin: a flow's link is failing below this margin
  double retry_timeout = 0.5;  // s, first retransmission of a request; doubles
  uint32_t max_retries = 4;
  double renew_interval = 5;  // s, renewal while the criterion holds after an ack
  double hold_time = 10;      // s, AVs stay while a request is younger than this

  friend bool operator==(const RelaySpec&, const RelaySpec&) = default;
};

// Whose links the communication-aware term keeps: mode "flows" (each flow's
// other endpoint), "neighbours" (every vehicle it knows) or "list" (the
// vehicle index pairs in `list`, each kept both ways). Assigning a mode name
// or a list of pairs sets both members; `pairs == "flows"` compares the mode.
struct LinkPairs {
  std::string mode = "flows";
  std::vector<std::array<uint32_t, 2>> list{};  // mode "list" only

  LinkPairs() = default;
  LinkPairs(const char* m) : mode(m) {}                  // NOLINT(google-explicit-constructor)
  LinkPairs(std::string m) : mode(std::move(m)) {}       // NOLINT(google-explicit-constructor)
  LinkPairs(std::vector<std::array<uint32_t, 2>> pairs)  // NOLINT(google-explicit-constructor)
      : mode("list"), list(std::move(pairs)) {}
  bool operator==(const LinkPairs&) const = default;
  friend bool operator==(const LinkPairs& p, const char* m) { return p.mode == m; }
};

struct SwarmScenario {
  std::string name = "custom";
  SwarmLayoutSpec swarm{};
  // --- world ---
  Rect area{{0, 0}, {40, 40}};
  std::vector<ObstacleSpec> obstacles{};
  std::vector<ThreatSpec> threats{};
  TargetSpec target{};
  std::vector<TargetChangeSpec> target_changes{};
  std::vector<Vec2> vehicles{};              // start positions
  Vec2 server{20, 20};                       // the command center's node position
  double detection_range = 3.0;              // R_d
  double kill_radius = 0.70710678118654752;  // R_e = sqrt(2)/2

  // --- controller ---
  int algorithm = 1;  // 1: local sensing only, 2: collaborative (paper Algs. 1, 2)
  PotentialWeights weights{};
  PotentialTerms terms{};
  // Whose links the communication-aware term (weights.link > 0) keeps
  // (controller.terms.link.pairs): "flows", "neighbours" or an explicit list.
  LinkPairs link_pairs{};
  StepConfig step{};  // step.slot is the control slot (= snapshot length below)
  EscapeConfig escape{};
  double knowledge_max_age = 3;  // s, vehicle and threat items expire after this
  double kill_check_interval =
      0.1;  // s, kill rule also checked this often within a slot (0: slot starts only)

  // --- knowledge exchange (Algorithm 2) ---
  ExchangeMode exchange = ExchangeMode::kIdeal;
  int ideal_hops_per_slot = 1;  // ideal: how far an item spreads per slot
  double ideal_min_success =
      0.9;  // ideal: link counts if a control frame decodes with this probability
  uint16_t control_port = 5000;  // inband: UDP port of the broadcasts
  double inband_window = 0.1;    // inband: the exchange happens in [slot, slot + window)

  // --- radio stack ---
  WifiStandard standard = WifiStandard::k80211b;
  double data_rate_mbps = 11;
  double control_rate_mbps = 1;  // broadcast frames, and the ideal exchange's link test
  double tx_power_dbm = 16.0206;
  double log_distance_exponent = 3;
  double reference_loss_db = 46.6777;
  bool obstruction = true;  // Fresnel-zone loss from the obstacles
  double shadowing_sigma_db = 0;
  // > 0: reuse a link's obstruction loss while both ends stay within this
  // distance [m] (WirelessChannelConfig::obstruction_reuse_m, an
  // approximation for large swarms); 0: exact on every packet.
  double obstruction_reuse_m = 0;
  // Signals weaker than this [dBm] are not delivered at all, not even as
  // interference (WirelessChannelConfig::delivery_floor_dbm). It also sets
  // the channel's candidate range. -120 is ~26 dB under the 802.11b noise
  // floor; ns-3's YansWifiChannel drops below RxSensitivity, -101 dBm.
  double delivery_floor_dbm = WirelessChannelConfig{}.delivery_floor_dbm;
  bool rts_cts = false;
  // The PHY's collision model (WifiPhyConfig; docs/models/wifi-phy.md).
  InterferenceModel interference = WifiPhyConfig{}.interference;
  CaptureModel capture = WifiPhyConfig{}.capture;
  double capture_margin_db = WifiPhyConfig{}.capture_margin_db;
  DsrConfig dsr{};

  // --- traffic and run control ---
  std::vector<FlowSpec> flows{};
  double snapshot = 1;         // s, throughput and trajectory sampling (= control slot)
  double duration = 60;        // s, time limit
  bool stop_when_done = true;  // end when no vehicle is alive or all alive are in the target
  uint64_t seed = 1;
  uint64_t run = 1;
  // --- fault injection ---
  std::vector<FaultSpec> faults{};
  // --- measurement ---
  ConnectivitySpec connectivity{};
  // --- aerial relays ---
  RelaySpec relays{};
  // Output only, not a parameter: write DIR/swarmnet-<node>-0.pcap if set.
  std::string pcap_dir{};

  // Throws std::invalid_argument naming the field and what is allowed
  // (impossible geometry included: a vehicle inside an obstacle or outside
  // the area, a target outside the area, a flow naming a missing vehicle).
  void Validate() const;
};

// The paper's Section IV settings (Figs. 2-5; docs/REPRODUCTION.md says
// what the paper fixes and what swarmnet chose). figure in {2, 3, 4, 5}:
// 2 = Algorithm 1; 3 = larger obstacles; 4 = Algorithm 2; 5 = target change.
SwarmScenario PaperScenario(int figure);

// The `swarm` built-in: Algorithm 2 with in-band exchange, DSR and 802.11b
// at 2 Mbit/s as in PaperScenario(4), its world generated for `vehicles`
// vehicles from `seed`.
SwarmScenario SwarmWorldScenario(uint32_t vehicles, uint64_t seed = 1);

// If scenario.swarm.vehicles > 0, replaces area, server, target (and its
// changes), obstacles, threats, vehicles and flows with the generated world
// (deterministic in scenario.swarm and scenario.seed); else does nothing.
// Throws std::invalid_argument for swarm.* values outside their ranges.
void GenerateSwarmWorld(SwarmScenario& scenario);
// The swarm.* ranges (SwarmScenario::Validate asks this first).
void ValidateSwarmLayout(const SwarmLayoutSpec& swarm);

}  // namespace swarmnet
