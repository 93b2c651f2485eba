#include "swarmnet/experiment/swarm-scenario.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>

#include "swarmnet/control/gradient-step.h"
#include "swarmnet/control/potential-field.h"
#include "swarmnet/core/geometry/obstacle-set.h"
#include "swarmnet/core/geometry/obstacle.h"
#include "swarmnet/core/geometry/segment.h"
#include "swarmnet/wifi/phy/wifi-mode.h"
#include "swarmnet/wifi/phy/wifi-phy.h"
#include "swarmnet/wifi/propagation/log-distance-loss.h"

namespace swarmnet {

namespace {

[[noreturn]] void Bad(const std::string& field, const std::string& what) {
  throw std::invalid_argument(field + ": " + what);
}
void Positive(double v, const std::string& field) {
  if (!(v > 0) || !std::isfinite(v))
    Bad(field, "must be a finite number > 0, got " + std::to_string(v));
}
void NonNegative(double v, const std::string& field) {
  if (!(v >= 0) || !std::isfinite(v))
    Bad(field, "must be a finite number >= 0, got " + std::to_string(v));
}
std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}
// Times become int64 nanoseconds (Time, about +-9.2e9 s); every time of the
// scenario stays below this so that sums of them (a start plus jitter, a
// slot plus the window) cannot leave that range either.
constexpr double kMaxSeconds = 1e9;
void AtMostMaxSeconds(double v, const std::string& field) {
  if (!(v <= kMaxSeconds)) Bad(field, "must be at most 1e9 s, got " + Num(v));
}
void Finite(double v, const std::string& field) {
  if (!std::isfinite(v)) Bad(field, "must be a finite number, got " + Num(v));
}
bool Inside(const Rect& r, Vec2 p) {
  return p.x >= r.min.x && p.x <= r.max.x && p.y >= r.min.y && p.y <= r.max.y;
}
std::string Str(Vec2 p) { return "(" + std::to_string(p.x) + ", " + std::to_string(p.y) + ")"; }

// The controller's models refuse what they cannot work with in their
// constructors; asking them here, under the scenario key the values came
// from, keeps each rule in one place and turns it into an input error before
// anything is built.
template <class Build>
void ModelAccepts(const std::string& field, Build build) {
  try {
    build();
  } catch (const std::invalid_argument& e) {
    Bad(field, e.what());
  }
}

void RateOfStandard(double mbps, WifiStandard standard, const std::string& field) {
  if (FindMode(standard, mbps) == nullptr) {
    char rate[32];
    std::snprintf(rate, sizeof rate, "%g", mbps);
    Bad(field, std::string(rate) + " Mbit/s is not a rate of " +
                   std::string(StandardName(standard)) +
                   "; allowed: " + AllowedRatesText(standard));
  }
}

}  // namespace

FaultRule FaultSpec::ToRule() const {
  auto id = [](int v) { return v < 0 ? kAnyNode : static_cast<uint32_t>(v); };
  FaultRule r;
  r.kind = kind;
  r.node = id(node);
  r.tx = id(tx);
  r.rx = id(rx);
  r.start = Seconds(start);
  r.end = end < 0 ? Time::Max() : Seconds(end);
  r.probability = probability;
  r.bits = bits;
  r.ber = ber;
  r.above_fcs = above_fcs;
  return r;
}

void SwarmScenario::Validate() const {
  ValidateSwarmLayout(swarm);
  if (swarm.vehicles > 0 && vehicles.size() != swarm.vehicles) {
    Bad("swarm.vehicles", std::to_string(swarm.vehicles) + " but the scenario has " +
                              std::to_string(vehicles.size()) +
                              " start positions; GenerateSwarmWorld() makes the world");
  }
  if (!(area.Width() > 0) || !(area.Height() > 0))
    Bad("world.area", "width and height must be > 0");
  Positive(detection_range, "world.detection_range");
  Positive(kill_radius, "world.kill_radius");
  if (kill_radius >= detection_range) {
    Bad("world.kill_radius",
        "must be smaller than world.detection_range (a threat must be seen "
        "before it can destroy)");
  }
  std::vector<Obstacle> obs;
  for (size_t i = 0; i < obstacles.size(); ++i) {
    const std::string f = "world.obstacles[" + std::to_string(i) + "]";
    try {
      obs.push_back(obstacles[i].vertices.empty()
                        ? Obstacle::Circle(obstacles[i].center, obstacles[i].radius)
                        : Obstacle::Polygon(obstacles[i].vertices));
    } catch (const std::invalid_argument& e) {
      Bad(f, e.what());
    }
  }
  for (size_t i = 0; i < threats.size(); ++i) {
    const std::string f = "world.threats[" + std::to_string(i) + "]";
    Finite(threats[i].center.x, f + ".center");
    Finite(threats[i].center.y, f + ".center");
    Positive(threats[i].radius, f + ".radius");
    Finite(threats[i].omega, f + ".omega");
    Finite(threats[i].phase, f + ".phase");
    Finite(threats[i].omega_min, f + ".omega_min");
    Finite(threats[i].omega_max, f + ".omega_max");
    AtMostMaxSeconds(threats[i].speed_change_interval, f + ".speed_change_interval");
    if (threats[i].speed_change_interval < 0) Bad(f + ".speed_change_interval", "must be >= 0");
    if (threats[i].speed_change_interval > 0 && !(threats[i].omega_max >= threats[i].omega_min)) {
      Bad(f + ".omega_max", "must be >= omega_min");
    }
  }
  auto check_target = [&](const TargetSpec& t, const std::string& f) {
    if (!Inside(area, t.center)) Bad(f + ".center", Str(t.center) + " is outside the area");
    NonNegative(t.radius, f + ".radius");
  };
  check_target(target, "target");
  for (size_t i = 0; i < target_changes.size(); ++i) {
    const std::string f = "target.changes[" + std::to_string(i) + "]";
    NonNegative(target_changes[i].time, f + ".time");
    AtMostMaxSeconds(target_changes[i].time, f + ".time");
    check_target(target_changes[i].target, f + ".target");
    for (uint32_t v : target_changes[i].notify) {
      if (v >= vehicles.size()) {
        Bad(f + ".notify", "vehicle " + std::to_string(v) + " does not exist (0.." +
                               std::to_string(vehicles.size()) + " - 1)");
      }
    }
  }
  // The lowest-numbered obstacle containing p, or -1; candidates from the
  // R-tree (a generated swarm has N vehicles and 2.25 N obstacles).
  const ObstacleSet index(obs);
  auto containing = [&](Vec2 p) {
    int found = -1;
    index.VisitCorridor(Segment{p, p}, 0, [&](int id) {
      if ((found < 0 || id < found) && index[id].Contains(p)) found = id;
    });
    return found;
  };
  if (vehicles.empty()) Bad("vehicles", "at least one vehicle is needed");
  for (size_t i = 0; i < vehicles.size(); ++i) {
    const std::string f = "vehicles[" + std::to_string(i) + "]";
    if (!Inside(area, vehicles[i])) Bad(f, Str(vehicles[i]) + " is outside the area");
    if (const int k = containing(vehicles[i]); k >= 0) {
      Bad(f, Str(vehicles[i]) + " is inside world.obstacles[" + std::to_string(k) + "]");
    }
  }
  if (!Inside(area, server)) Bad("world.server", Str(server) + " is outside the area");
  // Nothing the vehicles must reach or the server stands on may lie inside an
  // obstacle: the controller never enters one.
  auto outside_obstacles = [&](Vec2 p, const std::string& f) {
    if (const int k = containing(p); k >= 0) {
      Bad(f, Str(p) + " is inside world.obstacles[" + std::to_string(k) + "]");
    }
  };
  outside_obstacles(server, "world.server");
  outside_obstacles(target.center, "target.center");
  for (size_t i = 0; i < target_changes.size(); ++i) {
    outside_obstacles(target_changes[i].target.center,
                      "target.changes[" + std::to_string(i) + "].target.center");
  }
  if (algorithm != 1 && algorithm != 2) Bad("controller.algorithm", "must be 1 or 2");
  Positive(step.gain, "controller.step.gain");
  Positive(step.max_speed, "controller.step.max_speed");
  Positive(knowledge_max_age, "controller.knowledge_max_age");
  NonNegative(weights.link, "controller.weights.link");
  if (!std::isfinite(terms.link.threshold_db)) {
    Bad("controller.terms.link.threshold_db",
        "must be a finite number, got " + std::to_string(terms.link.threshold_db));
  }
  NonNegative(terms.link.margin_db, "controller.terms.link.margin_db");
  if (link_pairs.mode != "flows" && link_pairs.mode != "neighbours" && link_pairs.mode != "list") {
    Bad("controller.terms.link.pairs",
        "must be one of \"flows|neighbours\" or a list of vehicle index pairs, got \"" +
            link_pairs.mode + "\"");
  }
  if (link_pairs.mode != "list" && !link_pairs.list.empty()) {
    Bad("controller.terms.link.pairs", "a list of pairs needs mode \"list\", got \"" +
                                           link_pairs.mode + "\" with " +
                                           std::to_string(link_pairs.list.size()) + " pairs");
  }
  if (link_pairs.mode == "list") {
    const std::string allowed =
        "; allowed: [i, j] with i != j vehicle indices in 0.." +
        (vehicles.empty() ? std::string("(no vehicles)") : std::to_string(vehicles.size() - 1)) +
        ", each pair once (either order)";
    if (link_pairs.list.empty()) {
      Bad("controller.terms.link.pairs",
          "an empty list keeps no link" + allowed + " (or weights.link = 0)");
    }
    std::vector<std::array<uint32_t, 2>> seen;
    for (size_t k = 0; k < link_pairs.list.size(); ++k) {
      const auto [a, b] = link_pairs.list[k];
      const std::string f = "controller.terms.link.pairs[" + std::to_string(k) + "]";
      const std::string pair = "[" + std::to_string(a) + ", " + std::to_string(b) + "]";
      if (a >= vehicles.size() || b >= vehicles.size()) {
        Bad(f, pair + " names a vehicle that does not exist" + allowed);
      }
      if (a == b) Bad(f, pair + " pairs a vehicle with itself" + allowed);
      const std::array<uint32_t, 2> key{std::min(a, b), std::max(a, b)};
      if (std::find(seen.begin(), seen.end(), key) != seen.end()) {
        Bad(f, pair + " is listed twice" + allowed);
      }
      seen.push_back(key);
    }
  }
  if (weights.link > 0 && link_pairs == "flows" && flows.empty()) {
    Bad("controller.terms.link.pairs",
        "\"flows\" keeps each flow's endpoints linked, but the scenario has no flows "
        "(add [[flows]] or use \"neighbours\")");
  }
  NonNegative(weights.connectivity, "controller.weights.connectivity");
  Finite(terms.connectivity.threshold_db, "controller.terms.connectivity.threshold_db");
  Positive(terms.connectivity.width_db, "controller.terms.connectivity.width_db");
  Positive(terms.connectivity.lambda2_min, "controller.terms.connectivity.lambda2_min");
  if (terms.connectivity.max_neighbours < 1 || terms.connectivity.max_neighbours > 64) {
    Bad("controller.terms.connectivity.max_neighbours",
        "must be in 1..64, got " + std::to_string(terms.connectivity.max_neighbours));
  }
  AtMostMaxSeconds(knowledge_max_age, "controller.knowledge_max_age");
  NonNegative(kill_check_interval, "world.kill_check_interval");
  AtMostMaxSeconds(kill_check_interval, "world.kill_check_interval");
  if (ideal_hops_per_slot < 1) Bad("exchange.ideal_hops_per_slot", "must be >= 1");
  if (!(ideal_min_success > 0 && ideal_min_success <= 1)) {
    Bad("exchange.ideal_min_success", "must be in (0, 1]");
  }
  if (!(connectivity.link_threshold > 0 && connectivity.link_threshold <= 1)) {
    Bad("connectivity.link_threshold", "must be in (0, 1]");
  }
  if (connectivity.frame_bytes < 14 || connectivity.frame_bytes > 2346) {
    Bad("connectivity.frame_bytes",
        "must be in [14, 2346] (an ACK-size MPDU to the 802.11 maximum)");
  }
  if (connectivity.max_eigen_nodes < 2 || connectivity.max_eigen_nodes > 20000) {
    Bad("connectivity.max_eigen_nodes", "must be in [2, 20000]");
  }
  Positive(snapshot, "run.snapshot");
  AtMostMaxSeconds(snapshot, "run.snapshot");
  Positive(duration, "run.duration");
  AtMostMaxSeconds(duration, "run.duration");
  if (!(inband_window > 0 && inband_window < snapshot)) {
    Bad("exchange.inband_window", "must be in (0, run.snapshot)");
  }
  Positive(data_rate_mbps, "radio.data_rate_mbps");
  Positive(control_rate_mbps, "radio.control_rate_mbps");
  RateOfStandard(data_rate_mbps, standard, "radio.data_rate_mbps");
  RateOfStandard(control_rate_mbps, standard, "radio.control_rate_mbps");
  ModelAccepts("controller.weights", [&] { (void)PotentialField(weights, PotentialTerms{}); });
  ModelAccepts("controller.terms.neighbour", [&] {
    PotentialTerms t;
    t.neighbour = terms.neighbour;
    (void)PotentialField(PotentialWeights{}, t);
  });
  ModelAccepts("controller.terms.obstacle", [&] {
    PotentialTerms t;
    t.obstacle = terms.obstacle;
    (void)PotentialField(PotentialWeights{}, t);
  });
  ModelAccepts("controller.terms.threat", [&] {
    PotentialTerms t;
    t.threat = terms.threat;
    (void)PotentialField(PotentialWeights{}, t);
  });
  StepConfig st = step;
  st.slot = Seconds(snapshot);
  ModelAccepts("controller.step", [&] { (void)GradientStepper(st, EscapeConfig{}); });
  ModelAccepts("controller.escape", [&] { (void)GradientStepper(st, escape); });
  NonNegative(log_distance_exponent, "radio.log_distance_exponent");
  NonNegative(shadowing_sigma_db, "radio.shadowing_sigma_db");
  NonNegative(obstruction_reuse_m, "radio.obstruction_reuse_m");
  if (!(delivery_floor_dbm >= -200 && delivery_floor_dbm <= 0)) {
    Bad("radio.delivery_floor_dbm",
        "must be between -200 and 0 dBm, got " + Num(delivery_floor_dbm));
  }
  NonNegative(capture_margin_db, "radio.capture_margin_db");
  ModelAccepts("radio.tx_power_dbm", [&] {
    WifiPhyConfig phy;
    phy.standard = standard;
    phy.tx_power_dbm = tx_power_dbm;
    phy.Validate();
  });
  ModelAccepts("radio.reference_loss_db", [&] {
    (void)LogDistanceLoss({.exponent = log_distance_exponent,
                           .reference_distance_m = 1,
                           .reference_loss_db = reference_loss_db});
  });
  try {
    dsr.Validate();
  } catch (const std::invalid_argument& e) {
    Bad("dsr", e.what());
  }
  for (size_t i = 0; i < flows.size(); ++i) {
    const std::string f = "flows[" + std::to_string(i) + "]";
    if (flows[i].src >= vehicles.size() || flows[i].dst >= vehicles.size()) {
      Bad(f, "src and dst must name vehicles 0.." + std::to_string(vehicles.size() - 1));
    }
    if (flows[i].src == flows[i].dst) Bad(f, "src and dst must differ");
    if (flows[i].payload_bytes < 1 || flows[i].payload_bytes > 1400) {
      Bad(f + ".payload_bytes", "must be 1..1400");
    }
    Positive(flows[i].rate_bps, f + ".rate_bps");
    NonNegative(flows[i].start, f + ".start");
    AtMostMaxSeconds(flows[i].start, f + ".start");
    Finite(flows[i].stop, f + ".stop");
    AtMostMaxSeconds(flows[i].stop, f + ".stop");
    // The CBR source sends one packet per interval and starts at a random
    // offset within the first one (SwarmSimulation); the whole first
    // interval must fit before the flow stops, and must be >= 1 ns.
    const double interval = flows[i].payload_bytes * 8.0 / flows[i].rate_bps;
    if (!(interval >= 1e-9)) {
      Bad(f + ".rate_bps", "one packet every payload_bytes * 8 / rate_bps = " + Num(interval) +
                               " s; must be >= 1 ns");
    }
    const double stop = flows[i].stop < 0 ? duration : flows[i].stop;
    if (!(flows[i].start + interval < stop)) {
      Bad(f + ".start",
          "start + one packet interval (" + Num(interval) + " s) must be before " +
              (flows[i].stop < 0 ? "run.duration (stop < 0: until the end)" : std::string("stop")) +
              "; got start " + Num(flows[i].start) + ", stop " + Num(stop));
    }
    for (size_t j = 0; j < i; ++j) {
      if (flows[j].id == flows[i].id) Bad(f + ".id", "flow ids must be unique");
    }
  }
  if (relays.mode != RelayMode::kNone) {
    if (relays.count < 1 || relays.count > 64) Bad("relays.count", "must be 1..64");
    Positive(relays.altitude, "relays.altitude");
    Positive(relays.max_speed, "relays.max_speed");
    Positive(relays.r1, "relays.r1");
    Positive(relays.r2, "relays.r2");
    NonNegative(relays.r_ground, "relays.r_ground");
    if (relays.port == 0) Bad("relays.port", "must be 1..65535");
    if (exchange == ExchangeMode::kInband && relays.port == control_port) {
      Bad("relays.port",
          "must differ from exchange.control_port (" + std::to_string(control_port) + ")");
    }
    if (!(relays.loss_threshold > 0 && relays.loss_threshold <= 1)) {
      Bad("relays.loss_threshold", "must be in (0, 1]");
    }
    if (relays.discovery_threshold < 1) Bad("relays.discovery_threshold", "must be >= 1");
    if (relays.criteria.bits == 0 || (relays.criteria.bits & ~RelayCriteria::kAll) != 0) {
      Bad("relays.criteria",
          "must name at least one criterion, each of loss, discovery, articulation, snr_margin");
    }
    if (!std::isfinite(relays.link_snr_db)) Bad("relays.link_snr_db", "must be a finite number");
    NonNegative(relays.snr_margin_db, "relays.snr_margin_db");
    Positive(relays.retry_timeout, "relays.retry_timeout");
    AtMostMaxSeconds(relays.retry_timeout, "relays.retry_timeout");
    if (relays.max_retries > 16) Bad("relays.max_retries", "must be 0..16 (the backoff doubles)");
    Positive(relays.renew_interval, "relays.renew_interval");
    AtMostMaxSeconds(relays.renew_interval, "relays.renew_interval");
    Positive(relays.hold_time, "relays.hold_time");
    AtMostMaxSeconds(relays.hold_time, "relays.hold_time");
  }
  for (size_t i = 0; i < faults.size(); ++i) {
    const std::string f = "faults[" + std::to_string(i) + "]";
    const FaultSpec& fs = faults[i];
    // Nodes are the vehicles 0..n-1 and the server n.
    const int last = static_cast<int>(vehicles.size());
    for (const auto& [key, v] : {std::pair{"node", fs.node}, {"tx", fs.tx}, {"rx", fs.rx}}) {
      if (v < -1 || v > last) {
        Bad(f + "." + key, std::to_string(v) + " is not a node; allowed: -1 (any), vehicles 0.." +
                               std::to_string(last - 1) + " or the server " + std::to_string(last));
      }
    }
    if (!std::isfinite(fs.start) || fs.start < 0) Bad(f + ".start", "must be a finite number >= 0");
    AtMostMaxSeconds(fs.start, f + ".start");
    if (fs.end >= 0) AtMostMaxSeconds(fs.end, f + ".end");
    if (!std::isfinite(fs.end)) Bad(f + ".end", "must be finite (< 0: until the end)");
    if (fs.end >= 0 && !(fs.end > fs.start)) {
      Bad(f + ".end", "must be after start (the window is [start, end)), or < 0 for the end");
    }
    try {
      fs.ToRule().Validate();
    } catch (const std::invalid_argument& e) {
      // "field: what" from FaultRule::Validate, under this rule's key.
      throw std::invalid_argument(f + "." + e.what());
    }
  }
}

}  // namespace swarmnet
