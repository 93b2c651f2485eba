// The connectivity term with the radio's own prediction and in the closed
// loop (issue #15): its gradient against central differences with
// PropagationLinkPredictor (the PHY's distance law and Fresnel obstruction,
// piecewise smooth) among fig3's obstacles; weight 0 leaves a whole run
// unchanged; fig3 with Algorithm 2 in band and the term on finishes, the
// term changes where the vehicles go, and the measured lambda2 is on average
// not lower than without it.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "swarmnet/control/connectivity-term.h"
#include "swarmnet/experiment/results/results-db.h"
#include "swarmnet/experiment/scenario/scenario-run.h"
#include "swarmnet/experiment/swarm-simulation.h"
#include "swarmnet/wifi/propagation/propagation-link-predictor.h"

namespace swarmnet {
namespace {

TEST(ConnectivityTermRadio, GradientMatchesFiniteDifferencesAmongObstacles) {
  LinkPredictorConfig lp;
  lp.chain.law = PathLossLaw::kLogDistance;
  lp.chain.log_distance_exponent = 3;
  lp.gradient_step_m = 1e-4;
  const PropagationLinkPredictor pr(lp);
  const SwarmScenario fig3 = PaperScenario(3);
  std::vector<Obstacle> obstacles;
  for (const ObstacleSpec& o : fig3.obstacles)
    obstacles.push_back(Obstacle::Circle(o.center, o.radius));
  std::vector<const Obstacle*> known;
  for (const Obstacle& o : obstacles) known.push_back(&o);
  // SNR over the 40 m world is 20..50 dB unobstructed: weights ramp over
  // 25..45 dB so that most edges are on the ramp.
  const ConnectivityTerm t{.threshold_db = 25, .width_db = 20, .lambda2_min = 3};
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> coord(0, 40);
  int checked = 0, compared = 0;
  for (int trial = 0; trial < 400 && compared < 30; ++trial) {
    std::vector<Vec2> others(4);
    for (Vec2& q : others) q = {coord(rng), coord(rng)};
    const Vec2 p{coord(rng), coord(rng)};
    bool inside = false;
    for (const Obstacle* o : known) inside = inside || o->SignedDistance(p) < 0.5;
    if (inside) continue;
    const KnownGraph g = t.Neighbourhood(p, others, known, pr);
    if (g.others.empty() || t.Value(p, g, known, pr) == 0) continue;
    const Vec2 grad = t.Gradient(p, g, known, pr);
    const double h = 1e-3;
    const Vec2 dx{h, 0}, dy{0, h};
    const Vec2 fd{(t.Value(p + dx, g, known, pr) - t.Value(p - dx, g, known, pr)) / (2 * h),
                  (t.Value(p + dy, g, known, pr) - t.Value(p - dy, g, known, pr)) / (2 * h)};
    ++compared;
    // The obstruction loss has kinks (an obstacle entering the Fresnel
    // zone); a few points sit near one. Count the agreeing ones.
    if (Norm(grad - fd) <= 1e-3 * std::max(1.0, Norm(grad))) ++checked;
  }
  EXPECT_GE(compared, 20);
  EXPECT_GE(checked, compared * 9 / 10) << checked << " of " << compared;
}

SwarmScenario Fig3Inband(double connectivity_weight, uint32_t run) {
  SwarmScenario s = PaperScenario(3);
  s.algorithm = 2;
  s.exchange = ExchangeMode::kInband;
  s.connectivity.enabled = true;
  s.run = run;
  s.weights.connectivity = connectivity_weight;
  return s;
}

TEST(ConnectivityTermClosedLoop, WeightZeroChangesNothing) {
  SwarmScenario a = Fig3Inband(0, 1);
  a.duration = 15;
  SwarmScenario b = a;
  b.terms.connectivity.lambda2_min = 2.5;  // parameters of a term that is off
  b.terms.connectivity.width_db = 3;
  const SwarmResult ra = RunSwarmScenario(a);
  const SwarmResult rb = RunSwarmScenario(b);
  results::RunRecord x = scenario::ToRunRecord(a, ra, "x");
  results::RunRecord y = scenario::ToRunRecord(b, rb, "x");
  y.wall_time_s = x.wall_time_s;
  EXPECT_EQ(x.params, y.params);  // the term's keys are not even listed
  EXPECT_TRUE(results::SameRecord(x, y));
}

double MeanLambda2(const SwarmResult& r) {
  double sum = 0;
  for (const auto& c : r.connectivity) sum += c.lambda2;
  return r.connectivity.empty() ? 0 : sum / static_cast<double>(r.connectivity.size());
}

// fig3 with Algorithm 2 in band (each vehicle's known graph is what it
// received), the term on with lambda_k = 1000 and lambda2_min = 1 (the
// setting docs/models/controller.md reads), over run numbers 1..3: each run
// ends with the mission done before the time limit, the term changes the
// trajectories, and the measured lambda2 (table connectivity, the PHY link
// graph) is on average over the runs not lower than with the term off. At
// the commit that added this, the per-run means were 1.104 -> 1.299,
// 1.106 -> 1.252, 1.096 -> 1.251; only the average is asserted.
TEST(ConnectivityTermClosedLoop, Fig3InbandFinishesAndKeepsLambda2Up) {
  double off_sum = 0, on_sum = 0;
  for (uint32_t run = 1; run <= 3; ++run) {
    const SwarmScenario off = Fig3Inband(0, run);
    SwarmScenario on = Fig3Inband(1000, run);
    on.terms.connectivity.lambda2_min = 1;
    on.Validate();
    const SwarmResult a = RunSwarmScenario(off);
    const SwarmResult b = RunSwarmScenario(on);
    ASSERT_FALSE(b.connectivity.empty());
    EXPECT_LT(b.sim_time_s, on.duration) << "run " << run;  // every vehicle in (or lost)
    int arrived = 0;
    for (const auto& e : b.vehicle_events) arrived += e.kind == "reached_target" ? 1 : 0;
    EXPECT_GE(arrived, 1) << "run " << run;
    bool moved_differently = a.trajectories.size() != b.trajectories.size();
    for (size_t i = 0; !moved_differently && i < a.trajectories.size(); ++i) {
      moved_differently =
          a.trajectories[i].x != b.trajectories[i].x || a.trajectories[i].y != b.trajectories[i].y;
    }
    EXPECT_TRUE(moved_differently) << "run " << run;
    off_sum += MeanLambda2(a);
    on_sum += MeanLambda2(b);
  }
  EXPECT_GE(on_sum, off_sum) << "mean lambda2 over 3 runs: off " << off_sum / 3 << ", on "
                             << on_sum / 3;
}

}  // namespace
}  // namespace swarmnet
