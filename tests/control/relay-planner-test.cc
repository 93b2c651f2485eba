// The interim relay planner (ChainCoverPlanner, issue #15): every ground
// position within r1 of an AV, AV hops (from the center) no longer than r2,
// and a truncated plan that stays connected.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "swarmnet/control/relay-planner.h"

namespace swarmnet {
namespace {

// Every AV reachable from the center through hops <= r2.
bool ConnectedToCenter(const std::vector<Vec2>& relays, Vec2 center, double r2) {
  std::vector<Vec2> reached{center};
  std::vector<bool> in(relays.size(), false);
  for (bool grew = true; grew;) {
    grew = false;
    for (size_t i = 0; i < relays.size(); ++i) {
      if (in[i]) continue;
      for (Vec2 r : reached) {
        if (Distance(r, relays[i]) <= r2 + 1e-9) {
          in[i] = true;
          reached.push_back(relays[i]);
          grew = true;
          break;
        }
      }
    }
  }
  return std::all_of(in.begin(), in.end(), [](bool b) { return b; });
}

TEST(ChainCoverPlanner, OneClusterNearTheCenterTakesOneRelay) {
  const RelayPlan p =
      ChainCoverPlanner{}.Plan({{10, 10}, {12, 10}, {10, 13}}, {0, 0}, {.r1 = 5, .r2 = 40});
  ASSERT_EQ(p.relays.size(), 1u);
  EXPECT_EQ(p.uncovered, 0u);
  EXPECT_NEAR(p.relays[0].x, 32.0 / 3, 1e-12);  // the centroid
  EXPECT_NEAR(p.relays[0].y, 11, 1e-12);
}

TEST(ChainCoverPlanner, AFarClusterGetsAChainFromTheCenter) {
  const RelayPlanConfig c{.r1 = 5, .r2 = 10, .max_relays = 10};
  const RelayPlan p = ChainCoverPlanner{}.Plan({{35, 0}}, {0, 0}, c);
  // 35 m in hops of <= 10 m: 3 chain AVs then the cover AV.
  ASSERT_EQ(p.relays.size(), 4u);
  EXPECT_TRUE(ConnectedToCenter(p.relays, {0, 0}, c.r2));
  EXPECT_EQ(p.uncovered, 0u);
  EXPECT_DOUBLE_EQ(p.relays.back().x, 35);
}

TEST(ChainCoverPlanner, TwoClustersAreCoveredAndConnected) {
  const RelayPlanConfig c{.r1 = 4, .r2 = 15, .max_relays = 10};
  const std::vector<Vec2> ground{{5, 5}, {6, 5}, {30, 30}, {31, 29}};
  const RelayPlan p = ChainCoverPlanner{}.Plan(ground, {0, 0}, c);
  EXPECT_EQ(p.uncovered, 0u);
  EXPECT_TRUE(ConnectedToCenter(p.relays, {0, 0}, c.r2));
  for (Vec2 g : ground) {
    EXPECT_TRUE(std::any_of(p.relays.begin(), p.relays.end(),
                            [&](Vec2 r) { return Distance(g, r) <= c.r1; }));
  }
}

TEST(ChainCoverPlanner, TruncatedPlanStaysConnectedAndCountsUncovered) {
  const RelayPlanConfig c{.r1 = 4, .r2 = 15, .max_relays = 2};
  const RelayPlan p = ChainCoverPlanner{}.Plan({{5, 5}, {30, 30}}, {0, 0}, c);
  ASSERT_EQ(p.relays.size(), 2u);
  EXPECT_TRUE(ConnectedToCenter(p.relays, {0, 0}, c.r2));
  EXPECT_EQ(p.uncovered, 1u);  // (30, 30) needs the chain's later AVs
}

TEST(ChainCoverPlanner, NothingToCoverNeedsNoRelay) {
  EXPECT_TRUE(ChainCoverPlanner{}.Plan({}, {0, 0}, {}).relays.empty());
  EXPECT_THROW(ChainCoverPlanner{}.Plan({{1, 1}}, {0, 0}, {.r1 = 0}), std::invalid_argument);
}

// AnnealingPlanner: deterministic annealing with the center as an anchor.
// Constraints checked directly: every ground vehicle within r1 of an AV
// (r_ground = 0), every AV reaching the center by hops <= r2.
bool AllCovered(const std::vector<Vec2>& ground, const std::vector<Vec2>& relays, double r1) {
  return std::all_of(ground.begin(), ground.end(), [&](Vec2 g) {
    return std::any_of(relays.begin(), relays.end(),
                       [&](Vec2 r) { return Distance(g, r) <= r1 + 1e-9; });
  });
}

TEST(AnnealingPlanner, ChainOfClustersReachesTheCenter) {
  // Three tight clusters on a line 30 m apart, the center 30 m before the
  // first: r1 = 10, r2 = 35, so each cluster needs its own AV, and the AVs
  // must chain back to the center.
  const std::vector<Vec2> ground{{30, 0}, {31, 1}, {60, 0}, {61, -1}, {90, 0}, {90, 1}};
  const Vec2 center{0, 0};
  const RelayPlanConfig cfg{.r1 = 10, .r2 = 35, .max_relays = 6};
  const RelayPlan p = AnnealingPlanner{}.Plan(ground, center, cfg);
  EXPECT_TRUE(p.Complete());
  EXPECT_EQ(p.uncovered, 0u);
  EXPECT_LE(p.relays.size(), 6u);
  EXPECT_TRUE(AllCovered(ground, p.relays, cfg.r1));
  EXPECT_TRUE(ConnectedToCenter(p.relays, center, cfg.r2));
  // One AV per cluster, the first within r2 = 35 of the center: 3.
  EXPECT_EQ(p.relays.size(), 3u);
  // ChainCoverPlanner answers the same constraints with at least as many.
  const RelayPlan c = ChainCoverPlanner{}.Plan(ground, center, cfg);
  EXPECT_LE(p.relays.size(), c.relays.size());
}

TEST(AnnealingPlanner, FarCenterGetsAChain) {
  // One cluster 100 m from the center, r1 = 5, r2 = 30: one AV covers the
  // cluster, and the chain to the center needs hops of at most 30 m.
  const std::vector<Vec2> ground{{100, 0}, {101, 1}, {100, 2}};
  const Vec2 center{0, 0};
  const RelayPlanConfig cfg{.r1 = 5, .r2 = 30, .max_relays = 8};
  const RelayPlan p = AnnealingPlanner{}.Plan(ground, center, cfg);
  EXPECT_TRUE(p.Complete());
  EXPECT_TRUE(AllCovered(ground, p.relays, cfg.r1));
  EXPECT_TRUE(ConnectedToCenter(p.relays, center, cfg.r2));
  EXPECT_LE(p.relays.size(), 8u);
}

TEST(AnnealingPlanner, AtMostCountAndSaysWhenShort) {
  const std::vector<Vec2> ground{{30, 0}, {60, 0}, {90, 0}, {120, 0}};
  const Vec2 center{0, 0};
  const RelayPlanConfig cfg{.r1 = 5, .r2 = 35, .max_relays = 2};
  const RelayPlan p = AnnealingPlanner{}.Plan(ground, center, cfg);
  EXPECT_LE(p.relays.size(), 2u);
  EXPECT_FALSE(p.Complete());
  EXPECT_GT(p.uncovered, 0u);
  const RelayPlan none =
      AnnealingPlanner{}.Plan(ground, center, {.r1 = 5, .r2 = 35, .max_relays = 0});
  EXPECT_TRUE(none.relays.empty());
  EXPECT_EQ(none.uncovered, ground.size());
}

TEST(AnnealingPlanner, GroundRangeMergesClusters) {
  // Vehicles 8 m apart in a line from the center: with r_ground = 10 they
  // and the center form one cluster that already talks; one AV suffices.
  std::vector<Vec2> ground;
  for (int i = 1; i <= 6; ++i) ground.push_back({8.0 * i, 0});
  const Vec2 center{0, 0};
  RelayPlanConfig cfg{.r1 = 3, .r2 = 20, .max_relays = 6, .r_ground = 10};
  const RelayPlan merged = AnnealingPlanner{}.Plan(ground, center, cfg);
  EXPECT_TRUE(merged.Complete());
  EXPECT_EQ(merged.relays.size(), 1u);
  cfg.r_ground = 0;  // singletons: every vehicle within r1 = 3 of an AV
  const RelayPlan single = AnnealingPlanner{}.Plan(ground, center, cfg);
  EXPECT_TRUE(single.Complete());
  EXPECT_TRUE(AllCovered(ground, single.relays, cfg.r1));
  EXPECT_GT(single.relays.size(), 1u);
}

TEST(AnnealingPlanner, Deterministic) {
  const std::vector<Vec2> ground{{30, 0}, {31, 1}, {60, 5}, {61, -1}, {90, 0}};
  const RelayPlanConfig cfg{.r1 = 10, .r2 = 35, .max_relays = 5};
  const RelayPlan a = AnnealingPlanner{}.Plan(ground, {0, 0}, cfg);
  const RelayPlan b = AnnealingPlanner{}.Plan(ground, {0, 0}, cfg);
  ASSERT_EQ(a.relays.size(), b.relays.size());
  for (size_t i = 0; i < a.relays.size(); ++i) {
    EXPECT_EQ(a.relays[i].x, b.relays[i].x);
    EXPECT_EQ(a.relays[i].y, b.relays[i].y);
  }
}

TEST(AnnealingPlanner, RejectsBadRadii) {
  EXPECT_THROW(AnnealingPlanner{}.Plan({{1, 1}}, {0, 0}, {.r1 = 0, .r2 = 10}),
               std::invalid_argument);
}

}  // namespace
}  // namespace swarmnet
