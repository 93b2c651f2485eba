// The interim relay planner (ChainCoverPlanner, issue #15): every ground
// position within r1 of an AV, AV hops (from the center) no longer than r2,
// and a truncated plan that stays connected.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "swarmnet/control/relay-planner.h"

namespace swarmnet {
namespace {

// Every AV reachable from the center through hops <= r2.
bool Connected(const std::vector<Vec2>& relays, Vec2 center, double r2) {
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
  EXPECT_TRUE(Connected(p.relays, {0, 0}, c.r2));
  EXPECT_EQ(p.uncovered, 0u);
  EXPECT_DOUBLE_EQ(p.relays.back().x, 35);
}

TEST(ChainCoverPlanner, TwoClustersAreCoveredAndConnected) {
  const RelayPlanConfig c{.r1 = 4, .r2 = 15, .max_relays = 10};
  const std::vector<Vec2> ground{{5, 5}, {6, 5}, {30, 30}, {31, 29}};
  const RelayPlan p = ChainCoverPlanner{}.Plan(ground, {0, 0}, c);
  EXPECT_EQ(p.uncovered, 0u);
  EXPECT_TRUE(Connected(p.relays, {0, 0}, c.r2));
  for (Vec2 g : ground) {
    EXPECT_TRUE(std::any_of(p.relays.begin(), p.relays.end(),
                            [&](Vec2 r) { return Distance(g, r) <= c.r1; }));
  }
}

TEST(ChainCoverPlanner, TruncatedPlanStaysConnectedAndCountsUncovered) {
  const RelayPlanConfig c{.r1 = 4, .r2 = 15, .max_relays = 2};
  const RelayPlan p = ChainCoverPlanner{}.Plan({{5, 5}, {30, 30}}, {0, 0}, c);
  ASSERT_EQ(p.relays.size(), 2u);
  EXPECT_TRUE(Connected(p.relays, {0, 0}, c.r2));
  EXPECT_EQ(p.uncovered, 1u);  // (30, 30) needs the chain's later AVs
}

TEST(ChainCoverPlanner, NothingToCoverNeedsNoRelay) {
  EXPECT_TRUE(ChainCoverPlanner{}.Plan({}, {0, 0}, {}).relays.empty());
  EXPECT_THROW(ChainCoverPlanner{}.Plan({{1, 1}}, {0, 0}, {.r1 = 0}), std::invalid_argument);
}

}  // namespace
}  // namespace swarmnet
