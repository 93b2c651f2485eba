// The link graph of one of the paper's swarms, snapshot by snapshot: how
// many pieces the network is in, its algebraic connectivity lambda2, and
// which vehicles and links are single points of failure (articulation
// points, bridges), with the DSR route each flow holds.
// docs/models/connectivity.md. With --inband the vehicles run Algorithm 2
// and exchange their knowledge over the simulated network, and the
// communication-aware terms can steer them (docs/models/controller.md):
// --link-weight (flow partners' predicted SNR) and --connectivity-weight
// (lambda2 of the known graph kept above --lambda2-min).
//
//   swarm-connectivity --figure=3 --duration=40 --threshold=0.9
//   swarm-connectivity --figure=3 --inband --connectivity-weight=1000 --lambda2-min=1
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
  bool inband = false;
  double link_weight = 0, connectivity_weight = 0, lambda2_min = 0.5;
  CommandLine cmd("the link graph of a paper scenario on every snapshot");
  cmd.Add("figure", "paper scenario: 2, 3, 4 or 5", figure);
  cmd.Add("duration", "time limit (s)", duration);
  cmd.Add("threshold", "frame success rate a link needs both ways, in (0, 1]", threshold);
  cmd.Add("inband", "Algorithm 2 with the knowledge exchanged in band", inband);
  cmd.Add("link-weight", "communication-aware term over the flows' partners (0: off)", link_weight);
  cmd.Add("connectivity-weight", "lambda2 maintenance of the known graph (0: off)",
          connectivity_weight);
  cmd.Add("lambda2-min", "the connectivity term is zero above this lambda2", lambda2_min);
  cmd.Parse(argc, argv);
  if (figure < 2 || figure > 5) {
    std::fprintf(stderr, "swarm-connectivity: error: --figure must be 2, 3, 4 or 5\n");
    return 2;
  }
  SwarmScenario s = PaperScenario(static_cast<int>(figure));
  s.duration = duration;
  s.connectivity.enabled = true;
  s.connectivity.link_threshold = threshold;
  if (inband) {
    s.algorithm = 2;
    s.exchange = ExchangeMode::kInband;
  }
  s.weights.link = link_weight;
  s.link_pairs = "flows";
  s.weights.connectivity = connectivity_weight;
  s.terms.connectivity.lambda2_min = lambda2_min;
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
  double lambda2_sum = 0;
  for (const auto& c : r.connectivity) {
    split += c.components > 1 ? 1 : 0;
    lambda2_sum += c.lambda2;
  }
  std::printf(
      "snapshots %zu, split into more than one component in %u, mean lambda2 %.3f\n",
      r.connectivity.size(), split,
      r.connectivity.empty() ? 0.0 : lambda2_sum / static_cast<double>(r.connectivity.size()));
  return 0;
}
