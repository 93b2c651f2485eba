// The key tables below are the single description of the scenario format:
// parsing, --set, EffectiveParams, ToToml and DocumentedKeys all walk them,
// so a key cannot be settable without being listed, printed and documented.
#include "swarmnet/experiment/scenario/scenario-file.h"

#include <toml++/toml.h>

#include "scenario/read-text-file.h"
#include "scenario/toml-type-name.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <system_error>
#include <type_traits>
#include <variant>

namespace swarmnet::scenario {
namespace {

static_assert(std::is_same_v<size_t, uint64_t>,
              "size_t fields are bound as uint64_t (LP64 platforms)");

constexpr double kInf = std::numeric_limits<double>::infinity();

using Ref =
    std::variant<double*, int*, uint8_t*, uint16_t*, uint32_t*, uint64_t*, bool*, std::string*,
                 Time*, Vec2*, std::vector<Vec2>*, std::vector<uint32_t>*, ExchangeMode*,
                 WifiStandard*, FaultKind*, InterferenceModel*, CaptureModel*, StepMethod*,
                 RelayMode*, RelayPlannerKind*, RelayCriteria*, LinkPairs*>;

// Allowed interval of a number (closed unless *_open).
struct Range {
  double lo = -kInf, hi = kInf;
  bool lo_open = false, hi_open = false;
};
constexpr Range kAny{};
constexpr Range kNonNegative{0, kInf, false, false};
constexpr Range kPositive{0, kInf, true, false};
constexpr Range kUnit{0, 1, false, false};
// Times in seconds: at most 1e9 s (SwarmScenario::Validate; Time is int64 ns).
constexpr Range kSecondsNonNegative{0, 1e9, false, false};
constexpr Range kSecondsPositive{0, 1e9, true, false};
constexpr Range kSecondsAny{-kInf, 1e9, false, false};

template <class T>
struct Field {
  const char* key;
  Ref (*ref)(T&);
  Range range = kAny;
  const char* help = "";
  const char* choices = nullptr;  // strings: "a|b|c"
};

// --- the keys ----------------------------------------------------------
#define SN_REF(T, expr) [](T& s) -> Ref { return &(expr); }

const std::vector<Field<SwarmScenario>>& ScenarioFields() {
  using S = SwarmScenario;
  static const std::vector<Field<S>> fields = {
      {"name", SN_REF(S, s.name), kAny, "scenario name (runs.scenario)"},
      {"swarm.vehicles",
       SN_REF(S, s.swarm.vehicles),
       {0, 100000},
       "generated swarm world with this many vehicles (docs/models/swarm-scenario.md); 0: "
       "the world is given by the other keys"},
      {"swarm.area_per_vehicle",
       SN_REF(S, s.swarm.area_per_vehicle),
       {100, 1e6},
       "swarm: area per vehicle [m^2] (the paper: 400); the area is a square"},
      {"swarm.obstacles_per_group",
       SN_REF(S, s.swarm.obstacles_per_group),
       {0, 20},
       "swarm: obstacles per 4 vehicles (the paper: 9)"},
      {"swarm.threats_per_group",
       SN_REF(S, s.swarm.threats_per_group),
       {0, 20},
       "swarm: threats per 4 vehicles"},
      {"swarm.flows_per_group",
       SN_REF(S, s.swarm.flows_per_group),
       {0, 3},
       "swarm: flows per group of 4 (two inside the group, one to the next group)"},
      {"swarm.flow_rate_bps",
       SN_REF(S, s.swarm.flow_rate_bps),
       {0, 11e6, true, false},
       "swarm: offered payload bit rate of each flow [bit/s]"},
      {"world.server", SN_REF(S, s.server), kAny, "command-center node position [m]"},
      {"world.detection_range", SN_REF(S, s.detection_range), kPositive, "sensing range R_d [m]"},
      {"world.kill_radius", SN_REF(S, s.kill_radius), kPositive,
       "threat kill radius R_e [m]; also where the threat term measures from"},
      {"world.kill_check_interval", SN_REF(S, s.kill_check_interval), kSecondsNonNegative,
       "kill rule also checked this often within a slot [s] (0: slot starts only)"},
      {"world.area.min", SN_REF(S, s.area.min), kAny, "lower-left corner of the area [m]"},
      {"world.area.max", SN_REF(S, s.area.max), kAny, "upper-right corner of the area [m]"},
      {"target.center", SN_REF(S, s.target.center), kAny, "target centre [m]"},
      {"target.radius", SN_REF(S, s.target.radius), kNonNegative, "target radius [m] (0: a point)"},
      {"vehicles.starts", SN_REF(S, s.vehicles), kAny,
       "start positions [[x, y], ...] [m], one per vehicle"},
      {"controller.algorithm",
       SN_REF(S, s.algorithm),
       {1, 2},
       "1: local sensing only (Alg. 1), 2: collaborative (Alg. 2)"},
      {"controller.knowledge_max_age", SN_REF(S, s.knowledge_max_age), kSecondsPositive,
       "known vehicle and threat items expire after this [s]"},
      {"controller.weights.goal", SN_REF(S, s.weights.goal), kNonNegative, "lambda_g"},
      {"controller.weights.neighbour", SN_REF(S, s.weights.neighbour), kNonNegative, "lambda_n"},
      {"controller.weights.obstacle", SN_REF(S, s.weights.obstacle), kNonNegative, "lambda_o"},
      {"controller.weights.threat", SN_REF(S, s.weights.threat), kNonNegative, "lambda_m"},
      {"controller.weights.link", SN_REF(S, s.weights.link), kNonNegative,
       "lambda_c: communication-aware term (0: off)"},
      {"controller.weights.connectivity", SN_REF(S, s.weights.connectivity), kNonNegative,
       "lambda_k: lambda2 maintenance of the known graph (0: off; the "
       "controller.terms.connectivity.* keys are printed only when > 0)"},
      {"controller.terms.neighbour.alpha", SN_REF(S, s.terms.neighbour.alpha), kPositive,
       "neighbour profile strength"},
      {"controller.terms.neighbour.d0", SN_REF(S, s.terms.neighbour.d0), kPositive,
       "preferred spacing [m]"},
      {"controller.terms.neighbour.d1", SN_REF(S, s.terms.neighbour.d1), kPositive,
       "interaction cut-off [m] (> d0)"},
      {"controller.terms.neighbour.min_distance", SN_REF(S, s.terms.neighbour.min_distance),
       kPositive, "tangent continuation below this [m]"},
      {"controller.terms.obstacle.eta", SN_REF(S, s.terms.obstacle.eta), kPositive, "Khatib gain"},
      {"controller.terms.obstacle.rho0", SN_REF(S, s.terms.obstacle.rho0), kPositive,
       "influence distance [m]"},
      {"controller.terms.obstacle.min_distance", SN_REF(S, s.terms.obstacle.min_distance),
       kPositive, "tangent continuation below this [m]"},
      {"controller.terms.threat.eta", SN_REF(S, s.terms.threat.eta), kPositive, "Khatib gain"},
      {"controller.terms.threat.rho0", SN_REF(S, s.terms.threat.rho0), kPositive,
       "influence distance beyond the kill radius [m]"},
      {"controller.terms.threat.min_distance", SN_REF(S, s.terms.threat.min_distance), kPositive,
       "tangent continuation below this [m]"},
      {"controller.terms.link.threshold_db", SN_REF(S, s.terms.link.threshold_db), kAny,
       "SNR a kept link needs [dB]"},
      {"controller.terms.link.margin_db", SN_REF(S, s.terms.link.margin_db), kNonNegative,
       "the link term is zero while predicted SNR >= threshold + margin [dB]"},
      {"controller.terms.link.pairs", SN_REF(S, s.link_pairs), kAny,
       "links the term keeps: each flow's endpoints, every known neighbour, or the listed "
       "vehicle index pairs [[i, j], ...]",
       "flows|neighbours"},
      {"controller.terms.connectivity.threshold_db", SN_REF(S, s.terms.connectivity.threshold_db),
       kAny, "edge weight 0 at or below this predicted SNR [dB]"},
      {"controller.terms.connectivity.width_db", SN_REF(S, s.terms.connectivity.width_db),
       kPositive, "edge weight rises (C^1 smoothstep) to 1 at threshold_db + width_db [dB]"},
      {"controller.terms.connectivity.lambda2_min", SN_REF(S, s.terms.connectivity.lambda2_min),
       kPositive, "the term max(0, lambda2_min - lambda2)^2 is zero above this lambda2"},
      {"controller.terms.connectivity.max_neighbours",
       SN_REF(S, s.terms.connectivity.max_neighbours),
       {1, 64},
       "the known graph keeps at most this many neighbours (nearest of the vehicle's component)"},
      {"controller.step.method", SN_REF(S, s.step.method), kAny,
       "how a slot's move is chosen: gradient (explicit step) or proximal (implicit step, "
       "smooth along obstacle contours; docs/models/contour-following.md)"},
      {"controller.step.proximal_iterations",
       SN_REF(S, s.step.proximal_iterations),
       {1, 10000},
       "proximal: projected-gradient iterations per slot at most"},
      {"controller.step.proximal_tolerance", SN_REF(S, s.step.proximal_tolerance), kPositive,
       "proximal: iterations stop once one moves less than this [m]"},
      {"controller.step.gain", SN_REF(S, s.step.gain), kPositive,
       "alpha of p* = p - alpha grad J [m^2]"},
      {"controller.step.max_speed", SN_REF(S, s.step.max_speed), kPositive, "v_max [m/s]"},
      {"controller.step.min_clearance", SN_REF(S, s.step.min_clearance), kNonNegative,
       "kept from obstacle boundaries [m]"},
      {"controller.step.bisection_iterations",
       SN_REF(S, s.step.bisection_iterations),
       {1, 200},
       "guard precision"},
      {"controller.step.armijo_c",
       SN_REF(S, s.step.armijo_c),
       {0, 1, true, true},
       "sufficient-decrease constant"},
      {"controller.step.backtracking_iterations",
       SN_REF(S, s.step.backtracking_iterations),
       {0, 200},
       "halvings before the vehicle stays put"},
      {"controller.escape.enabled", SN_REF(S, s.escape.enabled), kAny,
       "simulated-annealing escape from local minima"},
      {"controller.escape.window_slots",
       SN_REF(S, s.escape.window_slots),
       {1, 1e6},
       "stuck test looks this many slots back"},
      {"controller.escape.min_progress", SN_REF(S, s.escape.min_progress), kNonNegative,
       "stuck: moved less than this over the window [m]"},
      {"controller.escape.goal_tolerance", SN_REF(S, s.escape.goal_tolerance), kNonNegative,
       "no escape within this distance of the target [m]"},
      {"controller.escape.escape_slots",
       SN_REF(S, s.escape.escape_slots),
       {1, 1e6},
       "annealing slots per stuck episode"},
      {"controller.escape.t0", SN_REF(S, s.escape.t0), kPositive, "initial temperature T0"},
      {"controller.escape.proposals",
       SN_REF(S, s.escape.proposals),
       {1, 1e6},
       "Metropolis proposals per annealing slot"},
      {"exchange.mode", SN_REF(S, s.exchange), kAny,
       "Algorithm 2 knowledge exchange: ideal (abstract) or inband (UDP broadcasts)"},
      {"exchange.ideal_hops_per_slot",
       SN_REF(S, s.ideal_hops_per_slot),
       {1, 1e6},
       "ideal: hops an item spreads per slot"},
      {"exchange.ideal_min_success",
       SN_REF(S, s.ideal_min_success),
       {0, 1, true, false},
       "ideal: a link counts if a control frame decodes with this probability"},
      {"exchange.control_port",
       SN_REF(S, s.control_port),
       {1, 65535},
       "inband: UDP port of the broadcasts"},
      {"exchange.inband_window", SN_REF(S, s.inband_window), kPositive,
       "inband: exchange happens in [slot, slot + window) [s]"},
      {"radio.standard", SN_REF(S, s.standard), kAny, "802.11 PHY"},
      {"radio.data_rate_mbps", SN_REF(S, s.data_rate_mbps), kPositive,
       "unicast data rate [Mbit/s], one of the standard's rates"},
      {"radio.control_rate_mbps", SN_REF(S, s.control_rate_mbps), kPositive,
       "rate of broadcast frames (knowledge broadcasts, Route Requests) and of the ideal "
       "exchange's link test [Mbit/s]"},
      {"radio.tx_power_dbm", SN_REF(S, s.tx_power_dbm), {-50, 50}, "transmit power [dBm]"},
      {"radio.log_distance_exponent", SN_REF(S, s.log_distance_exponent), kNonNegative,
       "path-loss exponent n"},
      {"radio.reference_loss_db", SN_REF(S, s.reference_loss_db), kNonNegative,
       "log-distance loss at 1 m [dB]"},
      {"radio.obstruction", SN_REF(S, s.obstruction), kAny,
       "Fresnel-zone diffraction loss from the obstacles"},
      {"radio.shadowing_sigma_db", SN_REF(S, s.shadowing_sigma_db), kNonNegative,
       "log-normal shadowing standard deviation [dB]"},
      {"radio.obstruction_reuse_m", SN_REF(S, s.obstruction_reuse_m), kNonNegative,
       "keep a link's obstruction loss while both ends stay this close [m]; an approximation "
       "for large swarms, 0 = exact on every packet (printed only when > 0)"},
      {"radio.delivery_floor_dbm",
       SN_REF(S, s.delivery_floor_dbm),
       {-200, 0},
       "signals weaker than this are not delivered, not even as interference [dBm]; sets the "
       "channel's candidate range (printed only when not -120)"},
      {"radio.rts_cts", SN_REF(S, s.rts_cts), kAny, "RTS/CTS before unicast data"},
      {"radio.interference", SN_REF(S, s.interference), kAny,
       "how interference enters the SINR (docs/models/wifi-phy.md)"},
      {"radio.capture", SN_REF(S, s.capture), kAny,
       "what a second frame does to a reception in progress"},
      {"radio.capture_margin_db", SN_REF(S, s.capture_margin_db), kNonNegative,
       "capture margin of capture = margin and simple [dB]"},
      {"dsr.discovery_hop_limit", SN_REF(S, s.dsr.discovery_hop_limit), {1, 255}, "hops"},
      {"dsr.broadcast_jitter", SN_REF(S, s.dsr.broadcast_jitter), kNonNegative, "[s]"},
      {"dsr.route_cache_timeout", SN_REF(S, s.dsr.route_cache_timeout), kPositive, "[s]"},
      {"dsr.send_buffer_timeout", SN_REF(S, s.dsr.send_buffer_timeout), kPositive, "[s]"},
      {"dsr.request_table_size", SN_REF(S, s.dsr.request_table_size), {1, 1e9}, "nodes"},
      {"dsr.request_table_ids", SN_REF(S, s.dsr.request_table_ids), {1, 1e9}, "identifiers"},
      {"dsr.max_request_rexmt", SN_REF(S, s.dsr.max_request_rexmt), kNonNegative,
       "retransmissions"},
      {"dsr.max_request_period", SN_REF(S, s.dsr.max_request_period), kPositive, "[s]"},
      {"dsr.request_period", SN_REF(S, s.dsr.request_period), kPositive, "[s]"},
      {"dsr.nonprop_request_timeout", SN_REF(S, s.dsr.nonprop_request_timeout), kPositive, "[s]"},
      {"dsr.grat_reply_holdoff", SN_REF(S, s.dsr.grat_reply_holdoff), kNonNegative, "[s]"},
      {"dsr.max_salvage_count", SN_REF(S, s.dsr.max_salvage_count), {0, 15}, "salvages"},
      {"dsr.send_buffer_capacity", SN_REF(S, s.dsr.send_buffer_capacity), {1, 1e9}, "packets"},
      {"dsr.route_cache_capacity", SN_REF(S, s.dsr.route_cache_capacity), {1, 1e9}, "routes"},
      {"dsr.promiscuous_listening", SN_REF(S, s.dsr.promiscuous_listening), kAny,
       "learn routes from overheard packets"},
      {"dsr.gratuitous_replies", SN_REF(S, s.dsr.gratuitous_replies), kAny,
       "automatic route shortening"},
      {"dsr.cached_reply_unit", SN_REF(S, s.dsr.cached_reply_unit), kNonNegative,
       "H of RFC 4728 8.2.4 [s]"},
      {"dsr.gratuitous_errors", SN_REF(S, s.dsr.gratuitous_errors), kAny,
       "piggyback the last Route Error on the next Route Request"},
      {"relays.mode", SN_REF(S, s.relays.mode), kAny,
       "aerial relays: none, always (placed from the start) or event (on distress requests)"},
      {"relays.count", SN_REF(S, s.relays.count), {1, 64}, "AVs at the command center"},
      {"relays.altitude", SN_REF(S, s.relays.altitude), kPositive,
       "flight altitude [m]; links with an AV end are 3D and line of sight"},
      {"relays.max_speed", SN_REF(S, s.relays.max_speed), kPositive, "AV top speed [m/s]"},
      {"relays.r1", SN_REF(S, s.relays.r1), kPositive,
       "an AV covers ground vehicles within this horizontal distance [m]"},
      {"relays.r2", SN_REF(S, s.relays.r2), kPositive, "longest AV-AV / AV-center hop [m]"},
      {"relays.planner", SN_REF(S, s.relays.planner), kAny,
       "placement: annealing (fewest AVs, deterministic annealing) or chain-cover (greedy)"},
      {"relays.r_ground", SN_REF(S, s.relays.r_ground), kNonNegative,
       "annealing: ground vehicles within this distance form one cluster (already talk) [m]; "
       "0: every vehicle must be within r1 of an AV"},
      {"relays.port", SN_REF(S, s.relays.port), {1, 65535}, "UDP port of requests and acks"},
      {"relays.loss_threshold",
       SN_REF(S, s.relays.loss_threshold),
       {0, 1, true, false},
       "event: request when this share of a vehicle's unicast frames failed in a slot"},
      {"relays.discovery_threshold",
       SN_REF(S, s.relays.discovery_threshold),
       {1, 1e6},
       "event: request when DSR originated this many Route Requests in a slot"},
      {"relays.criteria", SN_REF(S, s.relays.criteria), kAny,
       "event: the criteria a vehicle requests on (each sets its reason bit): loss, discovery, "
       "articulation (it is a cut vertex or bridge end of its known neighbourhood's predicted "
       "link graph), snr_margin (a flow it sources or sinks has a predicted link to its partner "
       "below relays.snr_margin_db)"},
      {"relays.link_snr_db", SN_REF(S, s.relays.link_snr_db), kAny,
       "event, articulation and snr_margin: a predicted link needs this SNR both ways [dB]"},
      {"relays.snr_margin_db", SN_REF(S, s.relays.snr_margin_db), kNonNegative,
       "event, snr_margin: request when a flow's predicted link is less than this above "
       "relays.link_snr_db [dB]"},
      {"relays.retry_timeout", SN_REF(S, s.relays.retry_timeout), kSecondsPositive,
       "event: first retransmission of an unacked request [s]; doubles each time"},
      {"relays.max_retries",
       SN_REF(S, s.relays.max_retries),
       {0, 16},
       "event: retransmissions before a request counts as lost"},
      {"relays.renew_interval", SN_REF(S, s.relays.renew_interval), kSecondsPositive,
       "event: renew an acked request this often while the criterion holds [s]"},
      {"relays.hold_time", SN_REF(S, s.relays.hold_time), kSecondsPositive,
       "event: AVs stay while a request is younger than this [s]"},
      {"run.snapshot", SN_REF(S, s.snapshot), kSecondsPositive,
       "snapshot = control slot length [s] (also sets the controller's slot)"},
      {"run.duration", SN_REF(S, s.duration), kSecondsPositive, "time limit [s]"},
      {"run.stop_when_done", SN_REF(S, s.stop_when_done), kAny,
       "end when no vehicle is alive or all alive are in the target"},
      {"run.seed", SN_REF(S, s.seed), kNonNegative, "simulation seed"},
      {"run.run", SN_REF(S, s.run), kNonNegative, "run number (substream)"},
      {"connectivity.enabled", SN_REF(S, s.connectivity.enabled), kAny,
       "measure the PHY link graph every snapshot (tables connectivity, route_snapshots, "
       "articulation_points, link_snapshots)"},
      {"connectivity.link_threshold",
       SN_REF(S, s.connectivity.link_threshold),
       {0, 1, true, false},
       "a link needs this frame success rate both ways"},
      {"connectivity.frame_bytes",
       SN_REF(S, s.connectivity.frame_bytes),
       {14, 2346},
       "MPDU size of the test frame at the control rate [bytes]"},
      {"connectivity.record_links", SN_REF(S, s.connectivity.record_links), kAny,
       "also record every pair with success > 0 either way in link_snapshots (else links only)"},
      {"connectivity.max_eigen_nodes",
       SN_REF(S, s.connectivity.max_eigen_nodes),
       {2, 20000},
       "lambda2 is computed (dense, O(n^3)) up to this many nodes, NULL above"},
  };
  return fields;
}

const std::vector<Field<ObstacleSpec>>& ObstacleFields() {
  using O = ObstacleSpec;
  static const std::vector<Field<O>> fields = {
      {"center", SN_REF(O, s.center), kAny, "circle centre [m]"},
      {"radius", SN_REF(O, s.radius), kNonNegative, "circle radius [m] (used if no vertices)"},
      {"vertices", SN_REF(O, s.vertices), kAny, "polygon [[x, y], ...] [m]; empty: a circle"},
  };
  return fields;
}

const std::vector<Field<ThreatSpec>>& ThreatFields() {
  using T = ThreatSpec;
  static const std::vector<Field<T>> fields = {
      {"center", SN_REF(T, s.center), kAny, "orbit centre [m]"},
      {"radius", SN_REF(T, s.radius), kPositive, "orbit radius [m]"},
      {"omega", SN_REF(T, s.omega), kAny, "initial angular speed [rad/s], sign = direction"},
      {"phase", SN_REF(T, s.phase), kAny, "initial angle [rad]"},
      {"omega_min", SN_REF(T, s.omega_min), kAny, "redrawn speed lower bound [rad/s]"},
      {"omega_max", SN_REF(T, s.omega_max), kAny, "redrawn speed upper bound [rad/s]"},
      {"speed_change_interval", SN_REF(T, s.speed_change_interval), kSecondsNonNegative,
       "redraw omega this often [s]; 0: constant"},
  };
  return fields;
}

const std::vector<Field<TargetChangeSpec>>& TargetChangeFields() {
  using C = TargetChangeSpec;
  static const std::vector<Field<C>> fields = {
      {"time", SN_REF(C, s.time), kSecondsNonNegative, "when the server changes the target [s]"},
      {"center", SN_REF(C, s.target.center), kAny, "new target centre [m]"},
      {"radius", SN_REF(C, s.target.radius), kNonNegative, "new target radius [m]"},
      {"notify", SN_REF(C, s.notify), kAny, "vehicle indices the server tells"},
  };
  return fields;
}

const std::vector<Field<FlowSpec>>& FlowFields() {
  using F = FlowSpec;
  static const std::vector<Field<F>> fields = {
      {"id", SN_REF(F, s.id), {1, 1e9}, "flow number"},
      {"src", SN_REF(F, s.src), kNonNegative, "source vehicle index"},
      {"dst", SN_REF(F, s.dst), kNonNegative, "destination vehicle index"},
      {"payload_bytes", SN_REF(F, s.payload_bytes), {1, 1400}, "UDP payload [bytes]"},
      {"rate_bps", SN_REF(F, s.rate_bps), kPositive, "offered payload bit rate [bit/s]"},
      {"start", SN_REF(F, s.start), kSecondsNonNegative, "start time [s]"},
      {"stop", SN_REF(F, s.stop), kSecondsAny, "stop time [s]; < 0: until the end"},
  };
  return fields;
}
const std::vector<Field<FaultSpec>>& FaultFields() {
  using F = FaultSpec;
  constexpr Range kNode{-1, 1e6, false, false};
  static const std::vector<Field<F>> fields = {
      {"kind", SN_REF(F, s.kind), kAny,
       "drop | corrupt | blackout (links) or node-down (docs/models/fault-injection.md)"},
      {"node", SN_REF(F, s.node), kNode,
       "node-down: the node; link kinds: every link of this node (-1: not set)"},
      {"tx", SN_REF(F, s.tx), kNode, "link kinds: transmitting node (-1: any)"},
      {"rx", SN_REF(F, s.rx), kNode, "link kinds: receiving node (-1: any)"},
      {"start", SN_REF(F, s.start), kNonNegative, "window start [s]"},
      {"end", SN_REF(F, s.end), kAny, "window end, exclusive [s]; < 0: until the end"},
      {"probability", SN_REF(F, s.probability), kUnit,
       "drop, corrupt: chance per matching reception"},
      {"bits", SN_REF(F, s.bits), {1, 1e6}, "corrupt: bits flipped per frame (when ber = 0)"},
      {"ber", SN_REF(F, s.ber), kUnit, "corrupt: > 0: each bit flips with this probability"},
      {"above_fcs", SN_REF(F, s.above_fcs), kAny,
       "corrupt: damage the frame body and fix the FCS (network-layer checksums catch it)"},
  };
  return fields;
}
#undef SN_REF

// The lists of tables, as [[key]] arrays.
constexpr const char* kListKeys[] = {"world.obstacles", "world.threats", "target.changes", "flows",
                                     "faults"};

// --- messages ----------------------------------------------------------

struct Source {
  std::string name;  // file, or "--set"
  bool is_set = false;
};

std::string Where(const Source& src, const toml::node* node) {
  if (src.is_set || node == nullptr || !node->source().begin) return src.name;
  return src.name + ":" + std::to_string(node->source().begin.line);
}

[[noreturn]] void Fail(const Source& src, const toml::node* node, const std::string& key,
                       const std::string& what) {
  throw ScenarioError(Where(src, node) + ": " + key + ": " + what);
}

std::string FormatDouble(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// A number for the params table and other plain text: the shortest decimal
// that reads back as the same double, in fixed notation where that takes at
// most 17 characters ("400000", not "4e+05"), so that the text compares
// equal in SQL to the number a user writes (`WHERE value = 400000`: params
// values are TEXT, and SQLite compares a number with them as text).
std::string FormatPlainDouble(double v) {
  char buf[400];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed);
  if (r.ec == std::errc() && r.ptr - buf <= 17) return std::string(buf, r.ptr);
  return FormatDouble(v);
}

// A duration as the exact decimal of its nanoseconds ("30", "0.03", "2.5"):
// Time::Seconds() multiplies by 1e-9, and 3e10 * 1e-9 prints as
// 30.000000000000004, which breaks `WHERE value = 30` in the params table.
// The decimal parses back to the same nanoseconds.
std::string FormatSeconds(Time t) {
  const int64_t ns = t.NanoSeconds();
  const uint64_t a = ns < 0 ? 0 - static_cast<uint64_t>(ns) : static_cast<uint64_t>(ns);
  std::string out = (ns < 0 ? "-" : "") + std::to_string(a / 1'000'000'000);
  if (uint64_t frac = a % 1'000'000'000; frac != 0) {
    std::string digits = std::to_string(frac);
    digits.insert(0, 9 - digits.size(), '0');
    digits.erase(digits.find_last_not_of('0') + 1);
    out += "." + digits;
  }
  return out;
}

// Integers print as integers; TOML integers are int64, so that is the top.
std::string FormatBound(double v, bool integer) {
  if (!integer) return FormatDouble(v);
  if (v >= 9.2e18) return "9223372036854775807";
  return std::to_string(static_cast<int64_t>(v));
}

std::string DescribeRange(const Range& r, bool integer) {
  const std::string kind = integer ? "an integer" : "a number";
  const bool lo = std::isfinite(r.lo), hi = std::isfinite(r.hi);
  if (lo && hi && !r.lo_open && !r.hi_open) {
    return kind + " in " + FormatBound(r.lo, integer) + ".." + FormatBound(r.hi, integer);
  }
  std::string out = kind;
  if (lo) out += (r.lo_open ? " > " : " >= ") + FormatBound(r.lo, integer);
  if (lo && hi) out += " and";
  if (hi) out += (r.hi_open ? " < " : " <= ") + FormatBound(r.hi, integer);
  return out;
}

bool InRange(double v, const Range& r) {
  if (r.lo_open ? !(v > r.lo) : !(v >= r.lo)) return false;
  if (r.hi_open ? !(v < r.hi) : !(v <= r.hi)) return false;
  return true;
}

std::string CriterionChoices() {
  std::string names;
  for (const std::string& c : EnumChoices<RelayCriterion>())
    names += (names.empty() ? "" : "|") + c;
  return names;
}

// What a key takes, for messages and docs.
template <class T>
std::string Allowed(const Field<T>& f) {
  T probe{};
  return std::visit(
      [&](auto* p) -> std::string {
        using V = std::remove_pointer_t<decltype(p)>;
        if constexpr (std::is_same_v<V, double>) {
          return DescribeRange(f.range, false);
        } else if constexpr (std::is_same_v<V, Time>) {
          return DescribeRange(f.range, false) + " (seconds)";
        } else if constexpr (std::is_same_v<V, bool>) {
          return "true or false";
        } else if constexpr (std::is_same_v<V, std::string>) {
          if (f.choices == nullptr) return "a string";
          return "one of \"" + std::string(f.choices) + "\"";
        } else if constexpr (NamedEnum<V>) {
          std::string names;
          for (const std::string& c : EnumChoices<V>()) names += (names.empty() ? "" : "|") + c;
          return "one of \"" + names + "\"";
        } else if constexpr (std::is_same_v<V, Vec2>) {
          return "[x, y] (two numbers)";
        } else if constexpr (std::is_same_v<V, std::vector<Vec2>>) {
          return "an array of [x, y] points";
        } else if constexpr (std::is_same_v<V, std::vector<uint32_t>>) {
          return "an array of integers >= 0";
        } else if constexpr (std::is_same_v<V, RelayCriteria>) {
          return "a non-empty array of distinct names from \"" + CriterionChoices() +
                 "\" (or one string of them, comma-separated)";
        } else if constexpr (std::is_same_v<V, LinkPairs>) {
          return "one of \"" + std::string(f.choices) +
                 "\", or an array of [i, j] vehicle index pairs";
        } else {
          Range r = f.range;
          r.lo = std::max(r.lo, static_cast<double>(std::numeric_limits<V>::min()));
          r.hi = std::min(r.hi, static_cast<double>(std::numeric_limits<V>::max()));
          return DescribeRange(r, true);
        }
      },
      f.ref(probe));
}

// --- reading values ----------------------------------------------------

std::optional<double> Number(const toml::node& n) {
  if (const auto* i = n.as_integer()) return static_cast<double>(i->get());
  if (const auto* d = n.as_floating_point()) return d->get();
  return std::nullopt;
}

std::optional<Vec2> Point(const toml::node& n) {
  const auto* a = n.as_array();
  if (a == nullptr || a->size() != 2) return std::nullopt;
  const auto x = Number(*a->get(0)), y = Number(*a->get(1));
  if (!x || !y || !std::isfinite(*x) || !std::isfinite(*y)) return std::nullopt;
  return Vec2{*x, *y};
}

template <class T>
void SetField(T& target, const Field<T>& f, const toml::node& n, const Source& src,
              const std::string& key) {
  auto wrong = [&](const std::string& allowed) {
    Fail(src, &n, key, std::string("got ") + TomlTypeName(n) + "; allowed: " + allowed);
  };
  std::visit(
      [&](auto* p) {
        using V = std::remove_pointer_t<decltype(p)>;
        if constexpr (std::is_same_v<V, double> || std::is_same_v<V, Time>) {
          const auto v = Number(n);
          if (!v) wrong(Allowed(f));
          if (!std::isfinite(*v) || !InRange(*v, f.range)) {
            Fail(src, &n, key, FormatDouble(*v) + " is out of range; allowed: " + Allowed(f));
          }
          if constexpr (std::is_same_v<V, double>) {
            *p = *v;
          } else {
            if (std::abs(*v) > 9.2e9) {
              Fail(src, &n, key, FormatDouble(*v) + " s is too long; allowed: at most 9.2e9 s");
            }
            *p = Seconds(*v);
          }
        } else if constexpr (std::is_same_v<V, bool>) {
          const auto* b = n.as_boolean();
          if (b == nullptr) wrong("true or false");
          *p = b->get();
        } else if constexpr (std::is_same_v<V, std::string>) {
          const auto* s = n.as_string();
          if (s == nullptr) wrong(Allowed(f));
          const std::string v = s->get();
          if (f.choices != nullptr) {
            std::set<std::string> ok;
            std::stringstream ss(f.choices);
            for (std::string c; std::getline(ss, c, '|');) ok.insert(c);
            if (!ok.count(v)) Fail(src, &n, key, "\"" + v + "\" is not allowed; " + Allowed(f));
          }
          *p = v;
        } else if constexpr (NamedEnum<V>) {
          // The enum's own name table (EnumNames) is the list of choices.
          const auto* s = n.as_string();
          if (s == nullptr) wrong(Allowed(f));
          const auto v = ParseEnum<V>(s->get());
          if (!v) Fail(src, &n, key, "\"" + s->get() + "\" is not allowed; " + Allowed(f));
          *p = *v;
        } else if constexpr (std::is_same_v<V, Vec2>) {
          const auto v = Point(n);
          if (!v) wrong("[x, y] (two finite numbers)");
          *p = *v;
        } else if constexpr (std::is_same_v<V, std::vector<Vec2>>) {
          const auto* a = n.as_array();
          if (a == nullptr) wrong("an array of [x, y] points");
          std::vector<Vec2> out;
          for (size_t i = 0; i < a->size(); ++i) {
            const auto v = Point(*a->get(i));
            if (!v) {
              Fail(src, a->get(i), key + "[" + std::to_string(i) + "]",
                   "not a point; allowed: [x, y] (two finite numbers)");
            }
            out.push_back(*v);
          }
          *p = std::move(out);
        } else if constexpr (std::is_same_v<V, std::vector<uint32_t>>) {
          const auto* a = n.as_array();
          if (a == nullptr) wrong("an array of integers >= 0");
          std::vector<uint32_t> out;
          for (size_t i = 0; i < a->size(); ++i) {
            const auto* v = a->get(i)->as_integer();
            if (v == nullptr || v->get() < 0 || v->get() > 0xffffffffLL) {
              Fail(src, a->get(i), key + "[" + std::to_string(i) + "]",
                   "allowed: an integer in 0..4294967295");
            }
            out.push_back(static_cast<uint32_t>(v->get()));
          }
          *p = std::move(out);
        } else if constexpr (std::is_same_v<V, RelayCriteria>) {
          // An array of names; a string is a comma-separated list of them
          // (--set relays.criteria=articulation, or the params rows' form
          // loss,discovery read back).
          const toml::array* a = n.as_array();
          toml::array one;
          if (a == nullptr && n.is_string()) {
            std::stringstream ss(n.as_string()->get());
            for (std::string name; std::getline(ss, name, ',');) one.push_back(name);
            a = &one;
          }
          if (a == nullptr || a->empty()) wrong(Allowed(f));
          uint16_t bits = 0;
          for (size_t i = 0; i < a->size(); ++i) {
            const auto* name = a->get(i)->as_string();
            // The name's bit, 0 if it names no criterion (looked up in the
            // table directly: through std::optional, GCC 12 at -O2 in a
            // unity build warned that the payload may be uninitialized).
            uint16_t bit = 0;
            if (name != nullptr) {
              for (const auto& e : EnumNames<RelayCriterion>::kTable) {
                if (name->get() == e.name) bit = RelayCriteria::Bit(e.value);
              }
            }
            const std::string where = key + "[" + std::to_string(i) + "]";
            if (bit == 0) {
              Fail(src, a == &one ? &n : a->get(i), where,
                   (name == nullptr ? std::string("not a string")
                                    : "\"" + name->get() + "\" is not a criterion") +
                       "; allowed: one of \"" + CriterionChoices() + "\"");
            }
            if ((bits & bit) != 0) {
              Fail(src, a == &one ? &n : a->get(i), where,
                   "\"" + name->get() + "\" is given twice; allowed: each criterion once");
            }
            bits |= bit;
          }
          p->bits = bits;
        } else if constexpr (std::is_same_v<V, LinkPairs>) {
          // A mode name, or [[i, j], ...]; Validate() checks the indices
          // against the vehicles, self pairs and duplicates.
          if (const auto* str = n.as_string()) {
            const std::string v = str->get();
            if (v != "flows" && v != "neighbours") {
              Fail(src, &n, key, "\"" + v + "\" is not allowed; " + Allowed(f));
            }
            *p = LinkPairs(v);
            return;
          }
          const auto* a = n.as_array();
          if (a == nullptr) wrong(Allowed(f));
          std::vector<std::array<uint32_t, 2>> out;
          for (size_t i = 0; i < a->size(); ++i) {
            const auto* pair = a->get(i)->as_array();
            const toml::value<int64_t>* ends[2] = {nullptr, nullptr};
            if (pair != nullptr && pair->size() == 2) {
              ends[0] = pair->get(0)->as_integer();
              ends[1] = pair->get(1)->as_integer();
            }
            if (ends[0] == nullptr || ends[1] == nullptr || ends[0]->get() < 0 ||
                ends[1]->get() < 0 || ends[0]->get() > 0xffffffffLL ||
                ends[1]->get() > 0xffffffffLL) {
              Fail(src, a->get(i), key + "[" + std::to_string(i) + "]",
                   std::string("got ") + TomlTypeName(*a->get(i)) +
                       "; allowed: [i, j], two vehicle indices (integers >= 0)");
            }
            out.push_back(
                {static_cast<uint32_t>(ends[0]->get()), static_cast<uint32_t>(ends[1]->get())});
          }
          *p = LinkPairs(std::move(out));
        } else {
          const auto* i = n.as_integer();
          if (i == nullptr) wrong(Allowed(f));
          const int64_t v = i->get();
          Range r = f.range;
          r.lo = std::max(r.lo, static_cast<double>(std::numeric_limits<V>::min()));
          r.hi = std::min(r.hi, static_cast<double>(std::numeric_limits<V>::max()));
          // uint64 fields: TOML integers are int64, so the top half is unreachable anyway.
          if (!InRange(static_cast<double>(v), r) || (std::is_unsigned_v<V> && v < 0)) {
            Fail(src, &n, key, std::to_string(v) + " is out of range; allowed: " + Allowed(f));
          }
          *p = static_cast<V>(v);
        }
      },
      f.ref(target));
}

template <class T>
const Field<T>* FindField(const std::vector<Field<T>>& fields, std::string_view key) {
  for (const auto& f : fields) {
    if (key == f.key) return &f;
  }
  return nullptr;
}

// The keys that may follow `prefix` (one component), for "allowed here".
template <class T>
std::string KeysBelow(const std::vector<Field<T>>& fields, const std::string& prefix,
                      bool with_lists) {
  std::vector<std::string> names;
  auto add = [&](std::string_view key) {
    if (!prefix.empty() && (key.substr(0, prefix.size()) != prefix || key.size() <= prefix.size() ||
                            key[prefix.size()] != '.')) {
      return;
    }
    std::string_view rest = prefix.empty() ? key : key.substr(prefix.size() + 1);
    std::string next(rest.substr(0, rest.find('.')));
    if (std::find(names.begin(), names.end(), next) == names.end()) names.push_back(next);
  };
  for (const auto& f : fields) add(f.key);
  if (with_lists) {
    for (const char* l : kListKeys) add(l);
    add("base");
  }
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

bool IsList(std::string_view key) {
  return std::any_of(std::begin(kListKeys), std::end(kListKeys),
                     [&](const char* l) { return key == l; });
}

bool IsTablePrefix(std::string_view key) {
  auto below = [&](std::string_view k) {
    return k.size() > key.size() && k.substr(0, key.size()) == key && k[key.size()] == '.';
  };
  for (const auto& f : ScenarioFields()) {
    if (below(f.key)) return true;
  }
  return std::any_of(std::begin(kListKeys), std::end(kListKeys), below);
}

// Positions of the keys a file set, for mapping Validate()'s messages.
using KeyLines = std::map<std::string, const toml::node*>;

template <class T>
void ApplyItem(T& item, const std::vector<Field<T>>& fields, const toml::table& t,
               const std::string& prefix, const Source& src, KeyLines* lines) {
  for (const auto& [k, node] : t) {
    const std::string name(k.str());
    const auto* f = FindField(fields, name);
    if (f == nullptr) {
      Fail(src, &node, prefix + "." + name,
           "unknown key; allowed here: " + KeysBelow(fields, "", false));
    }
    SetField(item, *f, node, src, prefix + "." + name);
    if (lines) (*lines)[prefix + "." + name] = &node;
  }
}

template <class T>
void ApplyList(std::vector<T>& list, const std::vector<Field<T>>& fields, const toml::node& n,
               const std::string& key, const Source& src, KeyLines* lines) {
  const auto* a = n.as_array();
  if (a == nullptr) {
    Fail(src, &n, key,
         std::string("got ") + TomlTypeName(n) + "; allowed: an array of tables ([[" + key +
             "]] sections or [{...}, ...]) with keys " + KeysBelow(fields, "", false));
  }
  std::vector<T> out;
  for (size_t i = 0; i < a->size(); ++i) {
    const std::string item_key = key + "." + std::to_string(i);
    const auto* t = a->get(i)->as_table();
    if (t == nullptr) Fail(src, a->get(i), item_key, "allowed: a table");
    T item{};
    ApplyItem(item, fields, *t, item_key, src, lines);
    if (lines) (*lines)[item_key] = a->get(i);
    out.push_back(std::move(item));
  }
  list = std::move(out);
}

void ApplyListKey(SwarmScenario& s, const std::string& key, const toml::node& n, const Source& src,
                  KeyLines* lines) {
  if (key == "world.obstacles") return ApplyList(s.obstacles, ObstacleFields(), n, key, src, lines);
  if (key == "world.threats") return ApplyList(s.threats, ThreatFields(), n, key, src, lines);
  if (key == "target.changes") {
    return ApplyList(s.target_changes, TargetChangeFields(), n, key, src, lines);
  }
  if (key == "faults") return ApplyList(s.faults, FaultFields(), n, key, src, lines);
  ApplyList(s.flows, FlowFields(), n, key, src, lines);
}

void ApplyTable(SwarmScenario& s, const toml::table& t, const std::string& prefix,
                const Source& src, KeyLines* lines) {
  for (const auto& [k, node] : t) {
    const std::string key =
        prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (key == "base") continue;  // handled by the caller
    if (lines) (*lines)[key] = &node;
    if (const auto* f = FindField(ScenarioFields(), key)) {
      SetField(s, *f, node, src, key);
    } else if (IsList(key)) {
      ApplyListKey(s, key, node, src, lines);
    } else if (IsTablePrefix(key)) {
      const auto* sub = node.as_table();
      if (sub == nullptr) {
        Fail(src, &node, key,
             std::string("got ") + TomlTypeName(node) + "; allowed: a table with keys " +
                 KeysBelow(ScenarioFields(), key, true));
      }
      ApplyTable(s, *sub, key, src, lines);
    } else {
      Fail(src, &node, key,
           "unknown key; allowed here: " + KeysBelow(ScenarioFields(), prefix, true));
    }
  }
}

// The controller's slot is the snapshot (SwarmScenario: "step.slot is the
// control slot (= snapshot length below)").
void Finalize(SwarmScenario& s) {
  s.step.slot = Seconds(s.snapshot);
  // Out-of-range swarm.* values: Validate() reports them under their key.
  try {
    GenerateSwarmWorld(s);
  } catch (const std::invalid_argument&) {
  }
}

// What GenerateSwarmWorld() owns when swarm.vehicles > 0: neither printed
// nor settable then.
constexpr const char* kGeneratedKeys[] = {
    "world.area",      "world.server",  "target", "vehicles.starts",
    "world.obstacles", "world.threats", "flows"};
bool IsGenerated(std::string_view key) {
  for (std::string_view g : kGeneratedKeys) {
    if (key == g || (key.size() > g.size() && key.substr(0, g.size()) == g && key[g.size()] == '.'))
      return true;
  }
  return false;
}
bool Printed(const SwarmScenario& s, std::string_view key) {
  // The connectivity term's keys appear only when it is on: a scenario
  // without it prints, and digests, exactly as before the term existed.
  if (s.weights.connectivity == 0 && (key == "controller.weights.connectivity" ||
                                      key.rfind("controller.terms.connectivity.", 0) == 0)) {
    return false;
  }
  // Likewise the obstruction-reuse approximation, only when it is on.
  if (s.obstruction_reuse_m == 0 && key == "radio.obstruction_reuse_m") return false;
  // And the delivery floor, only when it is not the channel's default.
  if (s.delivery_floor_dbm == WirelessChannelConfig{}.delivery_floor_dbm &&
      key == "radio.delivery_floor_dbm") {
    return false;
  }
  if (s.swarm.vehicles == 0) return key.rfind("swarm.", 0) != 0;
  return !IsGenerated(key);
}
// The request criteria's keys (issue #15) came after [relays] was printed
// whole: at their defaults ToToml leaves them out, so a relay scenario
// written before them prints and digests as it did. (EffectiveParams, the
// params rows, lists them like every key.)
bool LeftOutOfToml(const SwarmScenario& s, std::string_view key) {
  const RelaySpec d{};
  if (key == "relays.criteria") return s.relays.criteria == d.criteria;
  if (key == "relays.link_snr_db") return s.relays.link_snr_db == d.link_snr_db;
  if (key == "relays.snr_margin_db") return s.relays.snr_margin_db == d.snr_margin_db;
  return false;
}
[[noreturn]] void FailGenerated(const std::string& where, const std::string& key) {
  throw ScenarioError(where + ": " + key +
                      ": is generated when swarm.vehicles > 0 (docs/models/swarm-scenario.md); "
                      "allowed: the swarm.* keys, or swarm.vehicles = 0 and the world by hand");
}

// "key.N.field" into a list item.
template <class T>
bool SetListItem(std::vector<T>& list, const std::vector<Field<T>>& fields,
                 const std::string& list_key, const std::string& key, const toml::node& n,
                 const Source& src) {
  if (key.rfind(list_key + ".", 0) != 0) return false;
  const std::string rest = key.substr(list_key.size() + 1);
  const size_t dot = rest.find('.');
  const std::string index_text = rest.substr(0, dot);
  size_t index = 0;
  const auto r = std::from_chars(index_text.data(), index_text.data() + index_text.size(), index);
  if (r.ec != std::errc() || r.ptr != index_text.data() + index_text.size()) {
    Fail(src, nullptr, key, "expected " + list_key + ".N.KEY with N a list index");
  }
  if (index >= list.size()) {
    Fail(src, nullptr, key,
         "index " + index_text + " is out of range; the scenario has " +
             std::to_string(list.size()) + " (indices from 0)");
  }
  if (dot == std::string::npos) {
    const auto* t = n.as_table();
    if (t == nullptr) Fail(src, &n, key, "allowed: a table {key = value, ...}");
    ApplyItem(list[index], fields, *t, key, src, nullptr);
    return true;
  }
  const std::string field = rest.substr(dot + 1);
  const auto* f = FindField(fields, field);
  if (f == nullptr) {
    Fail(src, nullptr, key, "unknown key; allowed here: " + KeysBelow(fields, "", false));
  }
  SetField(list[index], *f, n, src, key);
  return true;
}

// --- writing -----------------------------------------------------------

std::string Quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {  // TOML forbids both raw
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string FormatPoint(Vec2 p) { return "[" + FormatDouble(p.x) + ", " + FormatDouble(p.y) + "]"; }

// The value as text; TOML syntax if `toml`, else plain (strings unquoted).
std::string FormatRef(const Ref& ref, bool toml) {
  return std::visit(
      [&](auto* p) -> std::string {
        using V = std::remove_pointer_t<decltype(p)>;
        if constexpr (std::is_same_v<V, double>) {
          return toml ? FormatDouble(*p) : FormatPlainDouble(*p);
        } else if constexpr (std::is_same_v<V, Time>) {
          return FormatSeconds(*p);
        } else if constexpr (std::is_same_v<V, bool>) {
          return *p ? "true" : "false";
        } else if constexpr (std::is_same_v<V, std::string>) {
          return toml ? Quote(*p) : *p;
        } else if constexpr (NamedEnum<V>) {
          const std::string v(EnumToString(*p));
          return toml ? Quote(v) : v;
        } else if constexpr (std::is_same_v<V, Vec2>) {
          return FormatPoint(*p);
        } else if constexpr (std::is_same_v<V, std::vector<Vec2>>) {
          std::string out = "[";
          for (size_t i = 0; i < p->size(); ++i) out += (i ? ", " : "") + FormatPoint((*p)[i]);
          return out + "]";
        } else if constexpr (std::is_same_v<V, std::vector<uint32_t>>) {
          std::string out = "[";
          for (size_t i = 0; i < p->size(); ++i) out += (i ? ", " : "") + std::to_string((*p)[i]);
          return out + "]";
        } else if constexpr (std::is_same_v<V, RelayCriteria>) {
          // In the name table's order (the reason bits' order).
          std::string out;
          for (const auto& e : EnumNames<RelayCriterion>::kTable) {
            if (!p->Has(e.value)) continue;
            const std::string name(e.name);
            out += (out.empty() ? "" : (toml ? ", " : ",")) + (toml ? Quote(name) : name);
          }
          return toml ? "[" + out + "]" : out;
        } else if constexpr (std::is_same_v<V, LinkPairs>) {
          if (p->mode != "list") return toml ? Quote(p->mode) : p->mode;
          std::string out = "[";
          for (size_t i = 0; i < p->list.size(); ++i) {
            out += (i ? ", [" : "[") + std::to_string(p->list[i][0]) + ", " +
                   std::to_string(p->list[i][1]) + "]";
          }
          return out + "]";
        } else {
          return std::to_string(
              static_cast<std::conditional_t<std::is_signed_v<V>, int64_t, uint64_t>>(*p));
        }
      },
      ref);
}

template <class T>
void AppendItems(std::vector<std::pair<std::string, std::string>>& out, std::vector<T> list,
                 const std::vector<Field<T>>& fields, const std::string& key) {
  for (size_t i = 0; i < list.size(); ++i) {
    for (const auto& f : fields) {
      out.emplace_back(key + "." + std::to_string(i) + "." + f.key,
                       FormatRef(f.ref(list[i]), false));
    }
  }
}

template <class T>
void AppendTomlItems(std::string& out, std::vector<T> list, const std::vector<Field<T>>& fields,
                     const std::string& key) {
  for (auto& item : list) {
    out += "\n[[" + key + "]]\n";
    for (const auto& f : fields)
      out += std::string(f.key) + " = " + FormatRef(f.ref(item), true) + "\n";
  }
}

template <class T>
void AppendKeyDocs(std::vector<KeyInfo>& out, const std::vector<Field<T>>& fields,
                   const std::string& prefix) {
  for (const auto& f : fields) {
    out.push_back({prefix + f.key, Allowed(f), f.help});
  }
}

// [+-] digits [. digits] [e [+-] digits], digits possibly with '_': what a
// user means as a number (1e400, 18446744073709551615), unlike a word made
// of digits and dashes (a name such as 2024-01, or 1.5.2).
bool LooksLikeNumber(std::string_view v) {
  size_t i = 0;
  auto digits = [&] {
    const size_t from = i;
    while (i < v.size() && ((v[i] >= '0' && v[i] <= '9') || v[i] == '_')) ++i;
    return i > from;
  };
  if (i < v.size() && (v[i] == '+' || v[i] == '-')) ++i;
  bool any = digits();
  if (i < v.size() && v[i] == '.') {
    ++i;
    any = digits() || any;
  }
  if (!any) return false;
  if (i < v.size() && (v[i] == 'e' || v[i] == 'E')) {
    ++i;
    if (i < v.size() && (v[i] == '+' || v[i] == '-')) ++i;
    if (!digits()) return false;
  }
  return i == v.size();
}

std::string Trim(std::string_view s) {
  const size_t b = s.find_first_not_of(" \t");
  if (b == std::string_view::npos) return "";
  const size_t e = s.find_last_not_of(" \t");
  return std::string(s.substr(b, e - b + 1));
}

SwarmScenario Base(const toml::table& t, const Source& src) {
  const toml::node* base = t.get("base");
  if (base == nullptr) return SwarmScenario{};
  const auto* name = base->as_string();
  std::string names;
  for (const auto& b : BuiltinScenarios())
    names += (names.empty() ? "" : ", ") + std::string(b.name);
  if (name == nullptr) Fail(src, base, "base", "allowed: a built-in scenario name: " + names);
  auto s = FindBuiltin(name->get());
  if (!s) Fail(src, base, "base", "\"" + name->get() + "\" is not a built-in; allowed: " + names);
  return *s;
}

}  // namespace

std::vector<BuiltinScenario> BuiltinScenarios() {
  return {
      {"fig2", 2, "paper Fig. 2: Algorithm 1 (local sensing), 4 vehicles, obstacles, threats"},
      {"fig3", 3, "paper Fig. 3: as Fig. 2 with larger obstacles (deeper shadowing)"},
      {"fig4", 4, "paper Fig. 4: Algorithm 2 (collaborative knowledge exchange)"},
      {"fig5", 5, "paper Fig. 5: the server changes the target mid-run"},
      {"swarm", 0,
       "the Fig. 2 world grown at constant density: swarm.vehicles = N (default 40), "
       "Algorithm 2 in-band"},
  };
}

std::optional<SwarmScenario> FindBuiltin(std::string_view name) {
  for (const auto& b : BuiltinScenarios()) {
    if (name == b.name) {
      SwarmScenario s = b.figure == 0 ? SwarmWorldScenario(40) : PaperScenario(b.figure);
      s.name = b.name;
      return s;
    }
  }
  return std::nullopt;
}

void ApplySet(SwarmScenario& s, std::string_view assignment) {
  const Source src{"--set", true};
  const size_t eq = assignment.find('=');
  if (eq == std::string_view::npos) {
    throw ScenarioError("--set: " + std::string(assignment) +
                        ": expected KEY=VALUE (e.g. --set controller.algorithm=2)");
  }
  const std::string key = Trim(assignment.substr(0, eq));
  const std::string value = Trim(assignment.substr(eq + 1));
  if (key.empty()) throw ScenarioError("--set: " + std::string(assignment) + ": empty key");
  // The value in TOML syntax; anything else is a string (a bare word such as
  // 80211a or inband, or a sweep's string value). What starts like an array,
  // table or quoted string, or looks like a number, must be
  // valid TOML (18446744073709551615 is not a string that happens to fail),
  // and one value only: "1\nrun.seed = 5" would otherwise set run.seed unseen.
  toml::table holder;
  try {
    holder = toml::parse("v = " + value);
  } catch (const toml::parse_error& e) {
    const bool structured =
        !value.empty() && std::string_view("[{\"'").find(value[0]) != std::string_view::npos;
    const bool numeric = LooksLikeNumber(value);
    if (structured || numeric) {
      Fail(src, nullptr, key,
           "\"" + value + "\" is not a TOML value (" + std::string(e.description()) +
               "); strings need quotes unless they are one word");
    }
    // As a TOML string, so the text is checked as a file's would be: a name
    // of invalid UTF-8 would print (--show, the params table) as a file
    // that does not read back.
    try {
      holder = toml::parse("v = " + Quote(value));
    } catch (const toml::parse_error& not_text) {
      Fail(src, nullptr, key,
           "not a TOML value, and not text a TOML string can hold (" +
               std::string(not_text.description()) + ")");
    }
  }
  if (holder.size() != 1 || holder.get("v") == nullptr) {
    Fail(src, nullptr, key, "\"" + value + "\" is more than one value; give KEY=VALUE once each");
  }
  const toml::node& n = *holder.get("v");
  if (key == "base")
    Fail(src, nullptr, key, "base cannot be overridden; name the scenario instead");
  if (s.swarm.vehicles > 0 && IsGenerated(key)) FailGenerated(src.name, key);
  if (const auto* f = FindField(ScenarioFields(), key)) {
    SetField(s, *f, n, src, key);
  } else if (IsList(key)) {
    ApplyListKey(s, key, n, src, nullptr);
  } else if (SetListItem(s.obstacles, ObstacleFields(), "world.obstacles", key, n, src) ||
             SetListItem(s.threats, ThreatFields(), "world.threats", key, n, src) ||
             SetListItem(s.target_changes, TargetChangeFields(), "target.changes", key, n, src) ||
             SetListItem(s.flows, FlowFields(), "flows", key, n, src) ||
             SetListItem(s.faults, FaultFields(), "faults", key, n, src)) {
  } else if (IsTablePrefix(key)) {
    const auto* t = n.as_table();
    if (t == nullptr) {
      Fail(src, nullptr, key,
           "is a table; allowed keys below it: " + KeysBelow(ScenarioFields(), key, true));
    }
    ApplyTable(s, *t, key, src, nullptr);
  } else {
    const size_t dot = key.rfind('.');
    const std::string parent = dot == std::string::npos ? "" : key.substr(0, dot);
    Fail(src, nullptr, key,
         "unknown key; allowed" + (parent.empty() ? std::string("") : " under " + parent) + ": " +
             (parent.empty() || IsTablePrefix(parent) ? KeysBelow(ScenarioFields(), parent, true)
                                                      : KeysBelow(ScenarioFields(), "", true)));
  }
  Finalize(s);
}

void ValidateScenario(const SwarmScenario& s, std::string_view source) {
  try {
    s.Validate();
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(std::string(source) + ": " + e.what());
  }
}

namespace {

// Validate() starts its message with the field ("vehicles[2]: ...",
// "target.changes[0].target.center: ..."); point at the line of that key,
// or of the nearest enclosing key the file set.
void ValidateWithLines(const SwarmScenario& s, const Source& src, const KeyLines& lines) {
  try {
    s.Validate();
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    std::string field;  // "vehicles[2]" -> "vehicles.2"
    for (char c : msg.substr(0, msg.find(": "))) {
      if (c == '[') {
        field += '.';
      } else if (c != ']') {
        field += c;
      }
    }
    if (field.rfind("vehicles", 0) == 0) field.insert(8, ".starts");
    // target.changes[i].target.center is the item's own key "center".
    if (field.rfind("target.changes.", 0) == 0) {
      if (const size_t t = field.find(".target."); t != std::string::npos) field.erase(t, 7);
    }
    for (std::string key = field; !key.empty();) {
      if (const auto it = lines.find(key); it != lines.end()) {
        throw ScenarioError(Where(src, it->second) + ": " + msg);
      }
      const size_t dot = key.rfind('.');
      key = dot == std::string::npos ? "" : key.substr(0, dot);
    }
    throw ScenarioError(src.name + ": " + msg);
  }
}

}  // namespace

SwarmScenario ParseScenario(std::string_view text, std::string_view source,
                            const std::vector<std::string>& sets) {
  const Source src{std::string(source), false};
  toml::table t;
  try {
    t = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw ScenarioError(src.name + ":" + std::to_string(e.source().begin.line) + ":" +
                        std::to_string(e.source().begin.column) + ": TOML syntax error: " +
                        std::string(e.description()) + TomlLineText(text, e.source().begin.line));
  }
  SwarmScenario s = Base(t, src);
  if (t.get("base") != nullptr && t.get("name") == nullptr) s.name = std::string(source);
  if (t.get("base") == nullptr && t.get("name") == nullptr) s.name = std::string(source);
  KeyLines lines;
  ApplyTable(s, t, "", src, &lines);
  if (s.swarm.vehicles > 0) {
    for (const auto& [key, node] : lines) {
      if (IsGenerated(key)) FailGenerated(Where(src, node), key);
    }
  }
  Finalize(s);
  for (const auto& a : sets) ApplySet(s, a);
  ValidateWithLines(s, src, lines);
  return s;
}

SwarmScenario LoadScenario(const std::string& name_or_path, const std::vector<std::string>& sets) {
  if (auto s = FindBuiltin(name_or_path)) {
    for (const auto& a : sets) ApplySet(*s, a);
    ValidateScenario(*s, name_or_path);
    return *s;
  }
  std::error_code ec;
  if (!std::filesystem::exists(name_or_path, ec)) {
    std::string names;
    for (const auto& b : BuiltinScenarios())
      names += (names.empty() ? "" : ", ") + std::string(b.name);
    throw ScenarioError(name_or_path + ": no such scenario file, and not a built-in (" + names +
                        ")");
  }
  const ReadTextResult file = ReadTextFile(name_or_path);
  if (!file.text) throw ScenarioError(name_or_path + ": " + file.problem);
  return ParseScenario(*file.text, name_or_path, sets);
}

std::vector<std::pair<std::string, std::string>> EffectiveParams(const SwarmScenario& scenario) {
  SwarmScenario s = scenario;  // the refs need a mutable object
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& f : ScenarioFields()) {
    if (Printed(s, f.key)) out.emplace_back(f.key, FormatRef(f.ref(s), false));
  }
  if (s.swarm.vehicles == 0) {
    AppendItems(out, s.obstacles, ObstacleFields(), "world.obstacles");
    AppendItems(out, s.threats, ThreatFields(), "world.threats");
    AppendItems(out, s.target_changes, TargetChangeFields(), "target.changes");
    AppendItems(out, s.flows, FlowFields(), "flows");
  }
  AppendItems(out, s.faults, FaultFields(), "faults");
  return out;
}

std::string ToToml(const SwarmScenario& scenario) {
  SwarmScenario s = scenario;
  std::string out = "# swarmnet scenario (docs/CLI.md lists every key)\n";
  std::vector<std::string> sections;
  std::map<std::string, std::string> bodies;
  for (const auto& f : ScenarioFields()) {
    const std::string key = f.key;
    if (!Printed(s, key)) continue;
    // [relays] is written only when it differs from the defaults (like
    // [[faults]], absent when empty): a scenario without relays prints, and
    // digests (ContentDigest, the runs' keys), exactly as before relays existed.
    if (key.rfind("relays.", 0) == 0 && s.relays == RelaySpec{}) continue;
    if (LeftOutOfToml(s, key)) continue;
    const size_t dot = key.rfind('.');
    const std::string section = dot == std::string::npos ? "" : key.substr(0, dot);
    const std::string name = dot == std::string::npos ? key : key.substr(dot + 1);
    if (!bodies.count(section)) sections.push_back(section);
    bodies[section] += name + " = " + FormatRef(f.ref(s), true) + "\n";
  }
  for (const auto& section : sections) {
    if (!section.empty()) out += "\n[" + section + "]\n";
    out += bodies[section];
  }
  if (s.swarm.vehicles == 0) {
    AppendTomlItems(out, s.obstacles, ObstacleFields(), "world.obstacles");
    AppendTomlItems(out, s.threats, ThreatFields(), "world.threats");
    AppendTomlItems(out, s.target_changes, TargetChangeFields(), "target.changes");
    AppendTomlItems(out, s.flows, FlowFields(), "flows");
  }
  AppendTomlItems(out, s.faults, FaultFields(), "faults");
  return out;
}

std::string AlgorithmName(const SwarmScenario& s) {
  if (s.algorithm == 1) return "alg1";
  return "alg2-" + std::string(EnumToString(s.exchange));
}

std::vector<KeyInfo> DocumentedKeys() {
  std::vector<KeyInfo> out;
  AppendKeyDocs(out, ScenarioFields(), "");
  AppendKeyDocs(out, ObstacleFields(), "world.obstacles.N.");
  AppendKeyDocs(out, ThreatFields(), "world.threats.N.");
  AppendKeyDocs(out, TargetChangeFields(), "target.changes.N.");
  AppendKeyDocs(out, FlowFields(), "flows.N.");
  AppendKeyDocs(out, FaultFields(), "faults.N.");
  return out;
}

}  // namespace swarmnet::scenario
