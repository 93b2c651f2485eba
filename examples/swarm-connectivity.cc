// The link graph of one of the paper's swarms, snapshot by snapshot: how
// many pieces the network is in, its algebraic connectivity lambda2, and
// which vehicles and links are single points of failure (articulation
// points, bridges), with the DSR route each flow holds.
// docs/models/connectivity.md.
//
//   swarm-connectivity --figure=3 --duration=40 --threshold=0.9
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "swarmnet/core/command-line.h"
#include "swarmnet/experiment/connectivity/connectivity-monitor.h"
#include "swarmnet/experiment/swarm-simulation.h"

using namespace swarmnet;

int main(int argc, char** argv) {
  int64_t figure = 3;
  double duration = 40, threshold = 0.9;
  CommandLine cmd("the link graph of a paper scenario on every snapshot");
  cmd.Add("figure", "paper scenario: 2, 3, 4 or 5", figure);
  cmd.Add("duration", "time limit (s)", duration);
  cmd.Add("threshold", "frame success rate a link needs both ways, in (0, 1]", threshold);
  cmd.Parse(argc, argv);
  if (figure < 2 || figure > 5) {
    std::fprintf(stderr, "swarm-connectivity: error: --figure must be 2, 3, 4 or 5\n");
    return 2;
  }
  SwarmScenario s = PaperScenario(static_cast<int>(figure));
  s.duration = duration;
  s.connectivity.enabled = true;
  s.connectivity.link_threshold = threshold;
  try {
    s.Validate();
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "swarm-connectivity: error: %s\n", e.what());
    return 2;
  }
  SwarmSimulation sim(s);
  std::printf("%4s %6s %5s %5s %7s %9s %7s  %s\n", "snap", "t_s", "links", "comps", "lambda2",
              "lambda2_w", "bridges", "cut nodes");
  sim.Connectivity()->measured.Connect([](const ConnectivitySnapshot& snap) {
    const GraphMetrics& m = snap.metrics;
    std::string cut;
    for (uint32_t v : snap.articulation_nodes) cut += (cut.empty() ? "" : " ") + std::to_string(v);
    std::printf("%4u %6.1f %5u %5u %7.3f %9.3f %7zu  %s\n", snap.snapshot, snap.t_s, m.links,
                m.components, m.lambda2, m.lambda2_weighted, m.bridges.size(),
                cut.empty() ? "-" : cut.c_str());
  });
  const SwarmResult r = sim.Run();
  uint32_t split = 0;
  for (const auto& c : r.connectivity) split += c.components > 1 ? 1 : 0;
  std::printf("snapshots %zu, split into more than one component in %u\n", r.connectivity.size(),
              split);
  return 0;
}
