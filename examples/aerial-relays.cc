// aerial-relays: the paper's Fig. 3 (deep shadowing by ten obstacles) with
// aerial relays (issue #15, docs/models/aerial-relays.md). AVs wait at the
// command center; with --mode=event a ground vehicle whose unicast frames
// fail (or whose Route Requests go unanswered) sends a distress request over
// DSR to the center, which dispatches AVs and recalls them once no request
// has been renewed for --hold-time seconds. --mode=always flies them from
// the start, --mode=none is the paper's run.
//
//   aerial-relays --mode=event --count=2
//   aerial-relays --mode=none --duration=40
//
// Prints each flow's delivery, the AVs' flight distance and airtime, and
// the center's events.
#include <cstdio>
#include <string>

#include "swarmnet/core/command-line.h"
#include "swarmnet/experiment/swarm-simulation.h"

using namespace swarmnet;

int main(int argc, char** argv) {
  std::string mode = "event";
  uint64_t count = 2, seed = 1, run = 1;
  double duration = 80, hold_time = 10, altitude = 20;
  CommandLine cmd("Fig. 3 with aerial relays: none, always-on or event-triggered");
  cmd.AddChoice("mode", "relay mode", mode, EnumChoices<RelayMode>());
  cmd.Add("count", "AVs at the command center (1..64)", count);
  cmd.Add("altitude", "flight altitude (m)", altitude);
  cmd.Add("hold-time", "event: AVs stay while a request is younger than this (s)", hold_time);
  cmd.Add("duration", "time limit (s)", duration);
  cmd.Add("seed", "global random seed", seed);
  cmd.Add("run", "run (replication) number", run);
  cmd.Parse(argc, argv);

  SwarmScenario sc = PaperScenario(3);
  sc.relays.mode = *ParseEnum<RelayMode>(mode);
  sc.relays.count = static_cast<uint32_t>(count);
  sc.relays.altitude = altitude;
  sc.relays.hold_time = hold_time;
  sc.duration = duration;
  sc.seed = seed;
  sc.run = run;
  SwarmResult r;
  try {
    r = RunSwarmScenario(sc);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "aerial-relays: error: %s\n", e.what());
    return 2;
  }
  std::printf("relays.mode = %s, %zu AVs, %.1f s simulated\n", mode.c_str(), r.relay_nodes.size(),
              r.sim_time_s);
  for (const auto& f : r.flows) {
    std::printf("flow %u (%u -> %u): %llu of %llu packets delivered\n", f.id, f.src, f.dst,
                static_cast<unsigned long long>(f.rx_packets),
                static_cast<unsigned long long>(f.tx_packets));
  }
  for (const auto& a : r.relay_nodes) {
    std::printf("AV node %u: flew %.1f m, %llu frames, %.3f s on air\n", a.node,
                a.flight_distance_m, static_cast<unsigned long long>(a.frames), a.airtime_s);
  }
  for (const auto& e : r.relay_events) {
    if (e.kind == "request") continue;  // counted below
    std::printf("%7.2f s  %-8s node %u at (%.1f, %.1f)\n", e.t_s, e.kind.c_str(), e.node, e.x, e.y);
  }
  for (const auto& s : r.node_stats) {
    if (s.layer == "relay") std::printf("%s = %.0f\n", s.name.c_str(), s.value);
  }
  return 0;
}
