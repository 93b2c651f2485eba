#include "swarmnet/experiment/results/run-record.h"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace swarmnet::results {
namespace {

using nlohmann::json;

void AppendEscaped(std::string& out, std::string_view text) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  for (const char c : text) {
    if (c == '%' || c == '|' || c == ',' || c == '=') {
      const auto byte = static_cast<unsigned char>(c);
      out += '%';
      out += kHex[byte >> 4];
      out += kHex[byte & 0xF];
    } else {
      out += c;
    }
  }
}

// JSON has no NaN; nlohmann writes it as null, so null reads back as NaN.
json Real(double v) { return std::isnan(v) ? json(nullptr) : json(v); }

double GetReal(const json& j, const char* key) {
  const json& v = j.at(key);
  if (v.is_null()) return std::numeric_limits<double>::quiet_NaN();
  return v.get<double>();
}

bool SameReal(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

}  // namespace

std::string RunSpec::Key() const {
  ParamList sorted = params;
  std::sort(sorted.begin(), sorted.end());
  std::string out;
  AppendEscaped(out, scenario);
  out += '|';
  for (size_t i = 0; i < sorted.size(); ++i) {
    if (i > 0) out += ',';
    AppendEscaped(out, sorted[i].first);
    out += '=';
    AppendEscaped(out, sorted[i].second);
  }
  out += "|seed=" + std::to_string(seed) + "|run=" + std::to_string(run);
  if (!content.empty()) out += "|content=" + content;
  return out;
}

RunRecord FailedRecord(const RunSpec& spec, std::string error) {
  RunRecord r;
  r.scenario = spec.scenario;
  r.seed = spec.seed;
  r.run = spec.run;
  r.params = spec.params;
  r.status = "failed";
  r.error = std::move(error);
  r.started_at = UtcNowIso8601();
  return r;
}

std::string UtcNowIso8601() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return buf;
}

std::string ToJson(const RunRecord& r) {
  json j;
  j["scenario"] = r.scenario;
  j["algorithm"] = r.algorithm;
  j["status"] = r.status;
  j["error"] = r.error;
  j["seed"] = r.seed;
  j["run"] = r.run;
  j["sim_time_s"] = Real(r.sim_time_s);
  j["wall_time_s"] = Real(r.wall_time_s);
  j["events"] = r.events;
  j["started_at"] = r.started_at;
  j["swarmnet_version"] = r.swarmnet_version;
  json params = json::array();
  for (const auto& [name, value] : r.params) params.push_back({name, value});
  j["params"] = std::move(params);

  json& flows = j["flows"] = json::array();
  for (const auto& f : r.flows)
    flows.push_back({{"flow_id", f.flow_id},
                     {"src_node", f.src_node},
                     {"dst_node", f.dst_node},
                     {"tx_packets", f.tx_packets},
                     {"rx_packets", f.rx_packets},
                     {"rx_bytes", f.rx_bytes},
                     {"mean_delay_s", Real(f.mean_delay_s)}});
  json& snaps = j["flow_snapshots"] = json::array();
  for (const auto& s : r.flow_snapshots)
    snaps.push_back({{"flow_id", s.flow_id},
                     {"snapshot", s.snapshot},
                     {"t_start_s", Real(s.t_start_s)},
                     {"t_end_s", Real(s.t_end_s)},
                     {"rx_bytes", s.rx_bytes},
                     {"throughput_bps", Real(s.throughput_bps)}});
  json& traj = j["trajectories"] = json::array();
  for (const auto& p : r.trajectories)
    traj.push_back({{"node", p.node},
                    {"snapshot", p.snapshot},
                    {"t_s", Real(p.t_s)},
                    {"x", Real(p.x)},
                    {"y", Real(p.y)},
                    {"alive", p.alive}});
  json& events = j["vehicle_events"] = json::array();
  for (const auto& e : r.vehicle_events)
    events.push_back({{"node", e.node}, {"t_s", Real(e.t_s)}, {"kind", e.kind}});
  json& stats = j["node_stats"] = json::array();
  for (const auto& s : r.node_stats)
    stats.push_back(
        {{"node", s.node}, {"layer", s.layer}, {"name", s.name}, {"value", Real(s.value)}});
  if (!r.relay_events.empty() || !r.relay_nodes.empty()) {  // absent without relays
    json& re = j["relay_events"] = json::array();
    for (const auto& e : r.relay_events)
      re.push_back({{"t_s", Real(e.t_s)},
                    {"kind", e.kind},
                    {"node", e.node},
                    {"x", Real(e.x)},
                    {"y", Real(e.y)}});
    json& rn = j["relay_nodes"] = json::array();
    for (const auto& a : r.relay_nodes)
      rn.push_back({{"node", a.node},
                    {"altitude_m", Real(a.altitude_m)},
                    {"flight_distance_m", Real(a.flight_distance_m)},
                    {"airtime_s", Real(a.airtime_s)},
                    {"frames", a.frames}});
  }
  if (!r.faults.empty()) {  // absent when none, so records without faults read as before
    json& faults = j["faults"] = json::array();
    for (const auto& f : r.faults)
      faults.push_back({{"rule", f.rule},
                        {"kind", f.kind},
                        {"node", f.node},
                        {"tx", f.tx},
                        {"rx", f.rx},
                        {"start_s", Real(f.start_s)},
                        {"end_s", Real(f.end_s)},
                        {"probability", Real(f.probability)},
                        {"bits", f.bits},
                        {"ber", Real(f.ber)},
                        {"above_fcs", f.above_fcs},
                        {"matched", f.matched},
                        {"dropped", f.dropped},
                        {"corrupted", f.corrupted},
                        {"bits_flipped", f.bits_flipped},
                        {"downs", f.downs},
                        {"ups", f.ups}});
  }
  // Schema version 3 rows: absent when none (connectivity off), so older
  // records read as before.
  if (!r.connectivity.empty()) {
    json& conn = j["connectivity"] = json::array();
    for (const auto& c : r.connectivity)
      conn.push_back({c.snapshot, Real(c.t_s), c.nodes, c.links, c.components, c.largest_component,
                      Real(c.lambda2), Real(c.lambda2_weighted), c.bridges, c.articulation_points});
  }
  if (!r.link_snapshots.empty()) {
    json& links = j["link_snapshots"] = json::array();
    for (const auto& l : r.link_snapshots)
      links.push_back({l.snapshot, l.a, l.b, Real(l.success_ab), Real(l.success_ba),
                       Real(l.snr_ab_db), Real(l.snr_ba_db), Real(l.path_loss_db),
                       Real(l.obstruction_db), l.linked, l.bridge});
  }
  if (!r.articulation_points.empty()) {
    json& points = j["articulation_points"] = json::array();
    for (const auto& a : r.articulation_points) points.push_back({a.snapshot, a.node});
  }
  if (!r.route_snapshots.empty()) {
    json& routes = j["route_snapshots"] = json::array();
    for (const auto& rt : r.route_snapshots)
      routes.push_back({rt.flow_id, rt.snapshot, rt.hops, rt.path});
  }
  // Absent when empty, like faults: a record written before version 3 reads.
  if (!r.knowledge_snapshots.empty()) {
    json& know = j["knowledge_snapshots"] = json::array();
    for (const auto& k : r.knowledge_snapshots)
      know.push_back({{"node", k.node},
                      {"snapshot", k.snapshot},
                      {"known", k.known},
                      {"max_age_s", Real(k.max_age_s)},
                      {"mean_age_s", Real(k.mean_age_s)}});
  }
  if (!r.threat_snapshots.empty()) {
    json& threats = j["threat_snapshots"] = json::array();
    for (const auto& t : r.threat_snapshots)
      threats.push_back({{"threat", t.threat},
                         {"snapshot", t.snapshot},
                         {"t_s", Real(t.t_s)},
                         {"x", Real(t.x)},
                         {"y", Real(t.y)}});
  }
  json& world = j["world"] = json::array();
  for (const auto& w : r.world)
    world.push_back({{"kind", w.kind},
                     {"id", w.id},
                     {"x", Real(w.x)},
                     {"y", Real(w.y)},
                     {"radius", Real(w.radius)},
                     {"geometry", w.geometry}});
  // Invalid UTF-8 in an error message (from a foreign exception) must not
  // lose the record.
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

RunRecord RunRecordFromJson(std::string_view text) {
  try {
    const json j = json::parse(text);
    RunRecord r;
    r.scenario = j.at("scenario").get<std::string>();
    r.algorithm = j.at("algorithm").get<std::string>();
    r.status = j.at("status").get<std::string>();
    r.error = j.at("error").get<std::string>();
    r.seed = j.at("seed").get<uint64_t>();
    r.run = j.at("run").get<uint64_t>();
    r.sim_time_s = GetReal(j, "sim_time_s");
    r.wall_time_s = GetReal(j, "wall_time_s");
    r.events = j.at("events").get<uint64_t>();
    r.started_at = j.at("started_at").get<std::string>();
    r.swarmnet_version = j.at("swarmnet_version").get<std::string>();
    for (const json& p : j.at("params"))
      r.params.emplace_back(p.at(0).get<std::string>(), p.at(1).get<std::string>());
    for (const json& f : j.at("flows"))
      r.flows.push_back({f.at("flow_id").get<int>(), f.at("src_node").get<int>(),
                         f.at("dst_node").get<int>(), f.at("tx_packets").get<uint64_t>(),
                         f.at("rx_packets").get<uint64_t>(), f.at("rx_bytes").get<uint64_t>(),
                         GetReal(f, "mean_delay_s")});
    for (const json& s : j.at("flow_snapshots"))
      r.flow_snapshots.push_back({s.at("flow_id").get<int>(), s.at("snapshot").get<int>(),
                                  GetReal(s, "t_start_s"), GetReal(s, "t_end_s"),
                                  s.at("rx_bytes").get<uint64_t>(), GetReal(s, "throughput_bps")});
    for (const json& p : j.at("trajectories"))
      r.trajectories.push_back({p.at("node").get<int>(), p.at("snapshot").get<int>(),
                                GetReal(p, "t_s"), GetReal(p, "x"), GetReal(p, "y"),
                                p.at("alive").get<bool>()});
    for (const json& e : j.at("vehicle_events"))
      r.vehicle_events.push_back(
          {e.at("node").get<int>(), GetReal(e, "t_s"), e.at("kind").get<std::string>()});
    for (const json& s : j.at("node_stats"))
      r.node_stats.push_back({s.at("node").get<int>(), s.at("layer").get<std::string>(),
                              s.at("name").get<std::string>(), GetReal(s, "value")});
    for (const json& w : j.at("world"))
      r.world.push_back({w.at("kind").get<std::string>(), w.at("id").get<int>(), GetReal(w, "x"),
                         GetReal(w, "y"), GetReal(w, "radius"),
                         w.at("geometry").get<std::string>()});
    if (j.contains("faults")) {
      for (const json& f : j.at("faults"))
        r.faults.push_back({f.at("rule").get<int>(), f.at("kind").get<std::string>(),
                            f.at("node").get<int>(), f.at("tx").get<int>(), f.at("rx").get<int>(),
                            GetReal(f, "start_s"), GetReal(f, "end_s"), GetReal(f, "probability"),
                            f.at("bits").get<int>(), GetReal(f, "ber"),
                            f.at("above_fcs").get<bool>(), f.at("matched").get<uint64_t>(),
                            f.at("dropped").get<uint64_t>(), f.at("corrupted").get<uint64_t>(),
                            f.at("bits_flipped").get<uint64_t>(), f.at("downs").get<uint64_t>(),
                            f.at("ups").get<uint64_t>()});
    }
    // Compact rows (arrays in column order): these tables can be long.
    auto real_at = [](const json& row, size_t k) {
      return row.at(k).is_null() ? std::numeric_limits<double>::quiet_NaN()
                                 : row.at(k).get<double>();
    };
    if (j.contains("connectivity")) {
      for (const json& c : j.at("connectivity"))
        r.connectivity.push_back({c.at(0).get<int>(), real_at(c, 1), c.at(2).get<int>(),
                                  c.at(3).get<int>(), c.at(4).get<int>(), c.at(5).get<int>(),
                                  real_at(c, 6), real_at(c, 7), c.at(8).get<int>(),
                                  c.at(9).get<int>()});
    }
    if (j.contains("link_snapshots")) {
      for (const json& l : j.at("link_snapshots"))
        r.link_snapshots.push_back({l.at(0).get<int>(), l.at(1).get<int>(), l.at(2).get<int>(),
                                    real_at(l, 3), real_at(l, 4), real_at(l, 5), real_at(l, 6),
                                    real_at(l, 7), real_at(l, 8), l.at(9).get<bool>(),
                                    l.at(10).get<bool>()});
    }
    if (j.contains("articulation_points")) {
      for (const json& a : j.at("articulation_points"))
        r.articulation_points.push_back({a.at(0).get<int>(), a.at(1).get<int>()});
    }
    if (j.contains("route_snapshots")) {
      for (const json& rt : j.at("route_snapshots"))
        r.route_snapshots.push_back({rt.at(0).get<int>(), rt.at(1).get<int>(), rt.at(2).get<int>(),
                                     rt.at(3).get<std::string>()});
    }
    if (j.contains("knowledge_snapshots")) {
      for (const json& k : j.at("knowledge_snapshots"))
        r.knowledge_snapshots.push_back({k.at("node").get<int>(), k.at("snapshot").get<int>(),
                                         k.at("known").get<int>(), GetReal(k, "max_age_s"),
                                         GetReal(k, "mean_age_s")});
    }
    if (j.contains("threat_snapshots")) {
      for (const json& t : j.at("threat_snapshots"))
        r.threat_snapshots.push_back({t.at("threat").get<int>(), t.at("snapshot").get<int>(),
                                      GetReal(t, "t_s"), GetReal(t, "x"), GetReal(t, "y")});
    }
    if (j.contains("relay_events")) {
      for (const json& e : j.at("relay_events"))
        r.relay_events.push_back({GetReal(e, "t_s"), e.at("kind").get<std::string>(),
                                  e.at("node").get<int>(), GetReal(e, "x"), GetReal(e, "y")});
      for (const json& a : j.at("relay_nodes"))
        r.relay_nodes.push_back({a.at("node").get<int>(), GetReal(a, "altitude_m"),
                                 GetReal(a, "flight_distance_m"), GetReal(a, "airtime_s"),
                                 a.at("frames").get<uint64_t>()});
    }
    return r;
  } catch (const json::exception& e) {
    throw std::runtime_error(std::string("malformed run record JSON: ") + e.what());
  }
}

bool SameRecord(const RunRecord& a, const RunRecord& b) {
  auto same_flow = [](const RunRecord::Flow& x, const RunRecord::Flow& y) {
    return x.flow_id == y.flow_id && x.src_node == y.src_node && x.dst_node == y.dst_node &&
           x.tx_packets == y.tx_packets && x.rx_packets == y.rx_packets &&
           x.rx_bytes == y.rx_bytes && SameReal(x.mean_delay_s, y.mean_delay_s);
  };
  auto same_snap = [](const RunRecord::FlowSnapshot& x, const RunRecord::FlowSnapshot& y) {
    return x.flow_id == y.flow_id && x.snapshot == y.snapshot &&
           SameReal(x.t_start_s, y.t_start_s) && SameReal(x.t_end_s, y.t_end_s) &&
           x.rx_bytes == y.rx_bytes && SameReal(x.throughput_bps, y.throughput_bps);
  };
  auto same_point = [](const RunRecord::TrajectoryPoint& x, const RunRecord::TrajectoryPoint& y) {
    return x.node == y.node && x.snapshot == y.snapshot && SameReal(x.t_s, y.t_s) &&
           SameReal(x.x, y.x) && SameReal(x.y, y.y) && x.alive == y.alive;
  };
  auto same_event = [](const RunRecord::VehicleEvent& x, const RunRecord::VehicleEvent& y) {
    return x.node == y.node && SameReal(x.t_s, y.t_s) && x.kind == y.kind;
  };
  auto same_stat = [](const RunRecord::NodeStat& x, const RunRecord::NodeStat& y) {
    return x.node == y.node && x.layer == y.layer && x.name == y.name && SameReal(x.value, y.value);
  };
  auto same_item = [](const RunRecord::WorldItem& x, const RunRecord::WorldItem& y) {
    return x.kind == y.kind && x.id == y.id && SameReal(x.x, y.x) && SameReal(x.y, y.y) &&
           SameReal(x.radius, y.radius) && x.geometry == y.geometry;
  };
  auto same_fault = [](const RunRecord::Fault& x, const RunRecord::Fault& y) {
    return x.rule == y.rule && x.kind == y.kind && x.node == y.node && x.tx == y.tx &&
           x.rx == y.rx && SameReal(x.start_s, y.start_s) && SameReal(x.end_s, y.end_s) &&
           SameReal(x.probability, y.probability) && x.bits == y.bits && SameReal(x.ber, y.ber) &&
           x.above_fcs == y.above_fcs && x.matched == y.matched && x.dropped == y.dropped &&
           x.corrupted == y.corrupted && x.bits_flipped == y.bits_flipped && x.downs == y.downs &&
           x.ups == y.ups;
  };
  auto same_conn = [](const ConnectivityRow& x, const ConnectivityRow& y) {
    return x.snapshot == y.snapshot && SameReal(x.t_s, y.t_s) && x.nodes == y.nodes &&
           x.links == y.links && x.components == y.components &&
           x.largest_component == y.largest_component && SameReal(x.lambda2, y.lambda2) &&
           SameReal(x.lambda2_weighted, y.lambda2_weighted) && x.bridges == y.bridges &&
           x.articulation_points == y.articulation_points;
  };
  auto same_link = [](const LinkSnapshotRow& x, const LinkSnapshotRow& y) {
    return x.snapshot == y.snapshot && x.a == y.a && x.b == y.b &&
           SameReal(x.success_ab, y.success_ab) && SameReal(x.success_ba, y.success_ba) &&
           SameReal(x.snr_ab_db, y.snr_ab_db) && SameReal(x.snr_ba_db, y.snr_ba_db) &&
           SameReal(x.path_loss_db, y.path_loss_db) &&
           SameReal(x.obstruction_db, y.obstruction_db) && x.linked == y.linked &&
           x.bridge == y.bridge;
  };
  auto same_cut = [](const ArticulationPointRow& x, const ArticulationPointRow& y) {
    return x.snapshot == y.snapshot && x.node == y.node;
  };
  auto same_route = [](const RouteSnapshotRow& x, const RouteSnapshotRow& y) {
    return x.flow_id == y.flow_id && x.snapshot == y.snapshot && x.hops == y.hops &&
           x.path == y.path;
  };
  auto same_know = [](const RunRecord::KnowledgeSnapshot& x,
                      const RunRecord::KnowledgeSnapshot& y) {
    return x.node == y.node && x.snapshot == y.snapshot && x.known == y.known &&
           SameReal(x.max_age_s, y.max_age_s) && SameReal(x.mean_age_s, y.mean_age_s);
  };
  auto same_threat = [](const RunRecord::ThreatPoint& x, const RunRecord::ThreatPoint& y) {
    return x.threat == y.threat && x.snapshot == y.snapshot && SameReal(x.t_s, y.t_s) &&
           SameReal(x.x, y.x) && SameReal(x.y, y.y);
  };
  const bool same_graph =
      std::equal(a.connectivity.begin(), a.connectivity.end(), b.connectivity.begin(),
                 b.connectivity.end(), same_conn) &&
      std::equal(a.link_snapshots.begin(), a.link_snapshots.end(), b.link_snapshots.begin(),
                 b.link_snapshots.end(), same_link) &&
      std::equal(a.articulation_points.begin(), a.articulation_points.end(),
                 b.articulation_points.begin(), b.articulation_points.end(), same_cut) &&
      std::equal(a.route_snapshots.begin(), a.route_snapshots.end(), b.route_snapshots.begin(),
                 b.route_snapshots.end(), same_route);
  auto same_relay_event = [](const RunRecord::RelayEvent& x, const RunRecord::RelayEvent& y) {
    return SameReal(x.t_s, y.t_s) && x.kind == y.kind && x.node == y.node && SameReal(x.x, y.x) &&
           SameReal(x.y, y.y);
  };
  auto same_relay_node = [](const RunRecord::RelayNode& x, const RunRecord::RelayNode& y) {
    return x.node == y.node && SameReal(x.altitude_m, y.altitude_m) &&
           SameReal(x.flight_distance_m, y.flight_distance_m) &&
           SameReal(x.airtime_s, y.airtime_s) && x.frames == y.frames;
  };
  return same_graph && a.scenario == b.scenario && a.algorithm == b.algorithm &&
         a.status == b.status && a.error == b.error && a.seed == b.seed && a.run == b.run &&
         SameReal(a.sim_time_s, b.sim_time_s) && SameReal(a.wall_time_s, b.wall_time_s) &&
         a.events == b.events && a.started_at == b.started_at &&
         a.swarmnet_version == b.swarmnet_version && a.params == b.params &&
         std::equal(a.flows.begin(), a.flows.end(), b.flows.begin(), b.flows.end(), same_flow) &&
         std::equal(a.flow_snapshots.begin(), a.flow_snapshots.end(), b.flow_snapshots.begin(),
                    b.flow_snapshots.end(), same_snap) &&
         std::equal(a.trajectories.begin(), a.trajectories.end(), b.trajectories.begin(),
                    b.trajectories.end(), same_point) &&
         std::equal(a.vehicle_events.begin(), a.vehicle_events.end(), b.vehicle_events.begin(),
                    b.vehicle_events.end(), same_event) &&
         std::equal(a.node_stats.begin(), a.node_stats.end(), b.node_stats.begin(),
                    b.node_stats.end(), same_stat) &&
         std::equal(a.world.begin(), a.world.end(), b.world.begin(), b.world.end(), same_item) &&
         std::equal(a.faults.begin(), a.faults.end(), b.faults.begin(), b.faults.end(),
                    same_fault) &&
         std::equal(a.knowledge_snapshots.begin(), a.knowledge_snapshots.end(),
                    b.knowledge_snapshots.begin(), b.knowledge_snapshots.end(), same_know) &&
         std::equal(a.threat_snapshots.begin(), a.threat_snapshots.end(),
                    b.threat_snapshots.begin(), b.threat_snapshots.end(), same_threat) &&
         std::equal(a.relay_events.begin(), a.relay_events.end(), b.relay_events.begin(),
                    b.relay_events.end(), same_relay_event) &&
         std::equal(a.relay_nodes.begin(), a.relay_nodes.end(), b.relay_nodes.begin(),
                    b.relay_nodes.end(), same_relay_node);
}

}  // namespace swarmnet::results
