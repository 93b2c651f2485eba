// swarm-run: one run of the `swarm` built-in without the results database,
// for callgrind instruction counts and profiles (docs/PERFORMANCE.md):
//   valgrind --tool=callgrind build/bench/bench/swarm-run --vehicles=40 --duration=3
// (`swarmnet run` links the plot command, whose Boost.Math initialiser does
// not run under valgrind's long-double emulation.) Prints the events, the
// channel's counters and the flows' deliveries, which are deterministic.
#include <sys/resource.h>

#include <cstdint>
#include <cstdio>
#include <exception>

#include "swarmnet/core/command-line.h"
#include "swarmnet/experiment/swarm-scenario.h"
#include "swarmnet/experiment/swarm-simulation.h"

using namespace swarmnet;

int main(int argc, char** argv) {
  int64_t vehicles = 40, seed = 1;
  double duration = 3, reuse = 0, floor_dbm = SwarmScenario{}.delivery_floor_dbm;
  CommandLine cmd("one run of the swarm scenario, no database");
  cmd.Add("vehicles", "swarm.vehicles", vehicles);
  cmd.Add("duration", "simulated seconds", duration);
  cmd.Add("seed", "run.seed", seed);
  cmd.Add("obstruction-reuse", "radio.obstruction_reuse_m (0 = exact)", reuse);
  cmd.Add("delivery-floor", "radio.delivery_floor_dbm", floor_dbm);
  cmd.Parse(argc, argv);
  SwarmScenario s =
      SwarmWorldScenario(static_cast<uint32_t>(vehicles), static_cast<uint64_t>(seed));
  s.duration = duration;
  s.obstruction_reuse_m = reuse;
  s.delivery_floor_dbm = floor_dbm;
  try {
    s.Validate();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "swarm-run: %s\n", e.what());
    return 2;
  }
  const SwarmResult r = RunSwarmScenario(s);
  uint64_t rx = 0;
  for (const auto& f : r.flows) rx += f.rx_packets;
  std::printf("vehicles %lld, simulated %.3f s, events %llu, flow packets received %llu\n",
              static_cast<long long>(vehicles), r.sim_time_s,
              static_cast<unsigned long long>(r.events), static_cast<unsigned long long>(rx));
  for (const auto& st : r.node_stats) {
    if (st.layer == "channel") std::printf("channel %s %.0f\n", st.name.c_str(), st.value);
  }
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  std::printf("wall %.2f s, peak rss %ld KB\n", r.wall_time_s, u.ru_maxrss);
  return 0;
}
