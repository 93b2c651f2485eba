// What the replay viewer reads that the simulator records for it (results
// schema 3, docs/RESULTS.md): each threat's position per snapshot and each
// vehicle's knowledge per snapshot.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "swarmnet/experiment/scenario/scenario-file.h"
#include "swarmnet/experiment/scenario/scenario-run.h"
#include "swarmnet/experiment/swarm-simulation.h"

namespace swarmnet::scenario {
namespace {

// threat_snapshots equal the orbit theta(t) = phase + omega t of a
// fixed-speed threat (circular-orbit-mobility.h) at every snapshot's time;
// with random speed changes (fig2's threats) they stay on the circle and
// turn no faster than the largest drawable speed.
TEST(ReplayTables, ThreatSnapshotsFollowTheOrbit) {
  const SwarmScenario changing = LoadScenario("fig2", {"run.duration=12"});
  ASSERT_FALSE(changing.threats.empty());
  SwarmScenario fixed = changing;
  for (ThreatSpec& t : fixed.threats) t.speed_change_interval = 0;
  for (const SwarmScenario* s : {static_cast<const SwarmScenario*>(&fixed), &changing}) {
    const SwarmResult r = RunSwarmScenario(*s);
    size_t snapshots = 0;
    for (const auto& p : r.trajectories) snapshots = std::max<size_t>(snapshots, p.snapshot + 1);
    ASSERT_GE(snapshots, 10u);
    ASSERT_EQ(r.threat_snapshots.size(), s->threats.size() * snapshots);
    for (size_t i = 0; i < r.threat_snapshots.size(); ++i) {
      const auto& p = r.threat_snapshots[i];
      const ThreatSpec& t = s->threats.at(p.threat);
      EXPECT_DOUBLE_EQ(p.t_s, p.snapshot * s->snapshot);
      if (t.speed_change_interval == 0) {
        const double a = t.phase + t.omega * p.t_s;
        EXPECT_NEAR(p.x, t.center.x + t.radius * std::cos(a), 1e-9) << "threat " << p.threat;
        EXPECT_NEAR(p.y, t.center.y + t.radius * std::sin(a), 1e-9) << "threat " << p.threat;
        continue;
      }
      EXPECT_NEAR(std::hypot(p.x - t.center.x, p.y - t.center.y), t.radius, 1e-9);
      if (i >= s->threats.size()) {
        const auto& q = r.threat_snapshots[i - s->threats.size()];  // same threat, one earlier
        ASSERT_EQ(q.threat, p.threat);
        double turn = std::atan2(p.y - t.center.y, p.x - t.center.x) -
                      std::atan2(q.y - t.center.y, q.x - t.center.x);
        turn = std::abs(std::atan2(std::sin(turn), std::cos(turn)));
        const double fastest =
            std::max({std::abs(t.omega), std::abs(t.omega_min), std::abs(t.omega_max)});
        EXPECT_LE(turn, fastest * (p.t_s - q.t_s) + 1e-9) << "threat " << p.threat;
      }
    }
  }
}

// One knowledge row per vehicle per snapshot. Under Algorithm 1 a vehicle
// knows only what it senses itself, so its moving items are at most one
// slot old; under Algorithm 2 it also holds other vehicles' positions heard
// in the exchange, so it knows more than under Algorithm 1 at some point.
TEST(ReplayTables, KnowledgeSnapshotsPerVehicleAndSnapshot) {
  int most[2] = {0, 0};
  for (int algorithm : {1, 2}) {
    const SwarmScenario s = LoadScenario(
        "fig4", {"run.duration=8", "controller.algorithm=" + std::to_string(algorithm)});
    const SwarmResult r = RunSwarmScenario(s);
    ASSERT_EQ(r.knowledge_snapshots.size(), r.trajectories.size());
    for (size_t i = 0; i < r.knowledge_snapshots.size(); ++i) {
      const auto& k = r.knowledge_snapshots[i];
      EXPECT_EQ(k.node, r.trajectories[i].node);
      EXPECT_EQ(k.snapshot, r.trajectories[i].snapshot);
      EXPECT_GE(k.known, 0);
      if (!std::isnan(k.max_age_s)) {
        EXPECT_GE(k.max_age_s, k.mean_age_s);
        EXPECT_GE(k.mean_age_s, 0);
        EXPECT_LE(k.max_age_s, s.knowledge_max_age + s.snapshot) << "expired items are dropped";
      }
      most[algorithm - 1] = std::max(most[algorithm - 1], k.known);
    }
    const results::RunRecord rec = ToRunRecord(s, r, "fig4");
    EXPECT_EQ(rec.knowledge_snapshots.size(), r.knowledge_snapshots.size());
    EXPECT_EQ(rec.threat_snapshots.size(), r.threat_snapshots.size());
  }
  EXPECT_GT(most[1], most[0]) << "Algorithm 2 shares what vehicles know";
}

}  // namespace
}  // namespace swarmnet::scenario
