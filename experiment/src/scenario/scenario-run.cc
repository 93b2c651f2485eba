#include "swarmnet/experiment/scenario/scenario-run.h"

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "swarmnet/experiment/scenario/scenario-file.h"
#include "swarmnet/experiment/version.h"

namespace swarmnet::scenario {

std::string ContentDigest(const SwarmScenario& scenario) {
  uint64_t h = 14695981039346656037ull;  // FNV-1a offset basis
  for (const unsigned char c : ToToml(scenario)) {
    h ^= c;
    h *= 1099511628211ull;  // FNV prime
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

results::RunRecord ToRunRecord(const SwarmScenario& s, const SwarmResult& r,
                               const std::string& label) {
  results::RunRecord rec;
  rec.scenario = label;
  rec.algorithm = AlgorithmName(s);
  rec.seed = s.seed;
  rec.run = s.run;
  rec.sim_time_s = r.sim_time_s;
  rec.wall_time_s = r.wall_time_s;
  rec.events = r.events;
  rec.swarmnet_version = SwarmnetVersion();
  rec.params = EffectiveParams(s);
  auto i = [](uint32_t v) { return static_cast<int>(v); };
  for (const auto& f : r.flows) {
    rec.flows.push_back(
        {i(f.id), i(f.src), i(f.dst), f.tx_packets, f.rx_packets, f.rx_bytes, f.mean_delay_s});
  }
  for (const auto& f : r.flow_snapshots) {
    rec.flow_snapshots.push_back(
        {i(f.flow_id), i(f.snapshot), f.t_start_s, f.t_end_s, f.rx_bytes, f.throughput_bps});
  }
  for (const auto& t : r.trajectories) {
    rec.trajectories.push_back({i(t.node), i(t.snapshot), t.t_s, t.x, t.y, t.alive});
  }
  for (const auto& k : r.knowledge_snapshots) {
    rec.knowledge_snapshots.push_back(
        {i(k.node), i(k.snapshot), k.known, k.max_age_s, k.mean_age_s});
  }
  for (const auto& t : r.threat_snapshots) {
    rec.threat_snapshots.push_back({i(t.threat), i(t.snapshot), t.t_s, t.x, t.y});
  }
  for (const auto& e : r.vehicle_events) rec.vehicle_events.push_back({i(e.node), e.t_s, e.kind});
  for (const auto& n : r.node_stats)
    rec.node_stats.push_back({i(n.node), n.layer, n.name, n.value});
  for (const auto& w : r.world) rec.world.push_back({w.kind, w.id, w.x, w.y, w.radius, w.geometry});
  for (size_t k = 0; k < r.faults.size(); ++k) {
    const FaultSpec& f = r.faults[k].spec;
    const FaultCounts& c = r.faults[k].counts;
    rec.faults.push_back({static_cast<int>(k), std::string(EnumToString(f.kind)), f.node, f.tx,
                          f.rx, f.start, f.end, f.probability, static_cast<int>(f.bits), f.ber,
                          f.above_fcs, c.matched, c.dropped, c.corrupted, c.bits_flipped, c.downs,
                          c.ups});
  }
  rec.connectivity = r.connectivity;
  rec.link_snapshots = r.link_snapshots;
  rec.articulation_points = r.articulation_points;
  rec.route_snapshots = r.route_snapshots;
  for (const auto& e : r.relay_events)
    rec.relay_events.push_back({e.t_s, e.kind, i(e.node), e.x, e.y});
  for (const auto& a : r.relay_nodes) {
    rec.relay_nodes.push_back(
        {i(a.node), a.altitude_m, a.flight_distance_m, a.airtime_s, a.frames});
  }
  return rec;
}

SwarmScenario ScenarioForSpec(const results::RunSpec& spec) {
  std::vector<std::string> sets;
  for (const auto& [name, value] : spec.params) sets.push_back(name + "=" + value);
  sets.push_back("run.seed=" + std::to_string(spec.seed));
  sets.push_back("run.run=" + std::to_string(spec.run));
  return LoadScenario(spec.scenario, sets);
}

results::RunRecord RunSpecScenario(const results::RunSpec& spec) {
  const SwarmScenario s = ScenarioForSpec(spec);
  const SwarmResult r = RunSwarmScenario(s);
  results::RunRecord rec = ToRunRecord(s, r, spec.scenario);
  rec.started_at = "";  // GuardedRun fills it
  return rec;
}

}  // namespace swarmnet::scenario
