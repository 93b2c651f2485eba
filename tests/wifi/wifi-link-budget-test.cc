// WifiLinkBudget::Inspect gives the same success rate as FrameSuccessRate,
// splits the loss into path loss and obstruction, leaves the channel's state
// alone, and MaxLinkRangeM bounds the distance at which a frame can decode.
#include "swarmnet/wifi/channel/wifi-link-budget.h"

#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "swarmnet/core/geometry/obstacle-set.h"
#include "swarmnet/core/mobility-model.h"
#include "swarmnet/core/simulation.h"
#include "swarmnet/wifi/helper/wifi-helper.h"

namespace swarmnet {
namespace {

struct BudgetNet {
  Simulation sim;
  ObstacleSet world;
  NodeContainer nodes;
  std::vector<WifiNetDevice*> dev;
  WirelessChannel* air = nullptr;
  explicit BudgetNet(std::vector<Vec2> at, bool obstacle) {
    if (obstacle) world.Add(Obstacle::Circle({20, 0.5}, 2));
    nodes = NodeContainer::Create(sim, at.size());
    for (size_t i = 0; i < at.size(); ++i) {
      nodes[i].Install<MobilityModel>(std::make_unique<ConstantPositionMobility>(at[i]));
    }
    WifiChannelHelper ch;
    ch.obstacles = obstacle ? &world : nullptr;
    air = &ch.Create(sim);
    dev = WifiHelper{}.Install(*air, nodes);
  }
};

const WifiMode& Control() { return *FindMode(WifiStandard::k80211b, 1); }

TEST(WifiLinkBudget, InspectAgreesWithFrameSuccessRateAndSplitsTheLoss) {
  BudgetNet net({{0, 0}, {40, 0}, {60, 0}}, true);
  const WifiLinkBudget budget(Control());
  for (size_t a = 0; a < 3; ++a) {
    for (size_t b = 0; b < 3; ++b) {
      if (a == b) continue;
      const auto r = budget.Inspect(*net.dev[a], *net.dev[b], 104);
      EXPECT_DOUBLE_EQ(r.success, budget.FrameSuccessRate(*net.dev[a], *net.dev[b], 104));
      EXPECT_NEAR(r.total_loss_db, r.path_loss_db + r.obstruction_db, 1e-9);  // no shadowing
    }
  }
  // 0 -> 1 passes the obstacle at (20, 0.5); 1 -> 2 does not.
  EXPECT_GT(budget.Inspect(*net.dev[0], *net.dev[1], 104).obstruction_db, 1);
  EXPECT_EQ(budget.Inspect(*net.dev[1], *net.dev[2], 104).obstruction_db, 0);
}

// An airborne end (an aerial relay, WirelessChannel::SetAltitude): Inspect
// sees the altitude as the frames do, so the connectivity graph judges AV
// links by the 3D line-of-sight link and not as shadowed ground links.
TEST(WifiLinkBudget, InspectUsesTheAltitudeOfAnAirborneEnd) {
  BudgetNet net({{0, 0}, {40, 0}}, true);
  const WifiLinkBudget budget(Control());
  const auto ground = budget.Inspect(*net.dev[0], *net.dev[1], 104);
  ASSERT_GT(ground.obstruction_db, 1);  // the obstacle at (20, 0.5)
  net.air->SetAltitude(net.dev[1]->Phy(), 20);
  const auto up = budget.Inspect(*net.dev[0], *net.dev[1], 104);
  EXPECT_EQ(up.obstruction_db, 0);
  LinkEnds air{{0, 0}, {40, 0}, 1.5, 1.5, 0, 1};
  air.rx_altitude_m = 20;
  EXPECT_DOUBLE_EQ(up.total_loss_db, net.air->Loss().LossDb(air, net.dev[0]->Phy().FrequencyHz()));
  EXPECT_DOUBLE_EQ(up.success, budget.FrameSuccessRate(*net.dev[0], *net.dev[1], 104));
}

TEST(WifiLinkBudget, InspectChangesNoChannelState) {
  BudgetNet net({{0, 0}, {30, 0}}, false);
  const WifiLinkBudget budget(Control());
  const WirelessChannel::Counters before = net.air->GetCounters();
  for (int i = 0; i < 5; ++i) budget.Inspect(*net.dev[0], *net.dev[1], 104);
  const WirelessChannel::Counters after = net.air->GetCounters();
  EXPECT_EQ(after.loss_cache_hits, before.loss_cache_hits);
  EXPECT_EQ(after.loss_cache_misses, before.loss_cache_misses);
  // FrameSuccessRate, by contrast, goes through the loss cache.
  budget.FrameSuccessRate(*net.dev[0], *net.dev[1], 104);
  EXPECT_GT(net.air->GetCounters().loss_cache_misses + net.air->GetCounters().loss_cache_hits,
            before.loss_cache_misses + before.loss_cache_hits);
}

TEST(WifiLinkBudget, MaxLinkRangeBoundsWhereAFrameCanDecode) {
  BudgetNet probe({{0, 0}, {1, 0}}, false);
  const double range = WifiLinkBudget::MaxLinkRangeM({probe.dev[0], probe.dev[1]});
  ASSERT_GT(range, 10);
  const WifiLinkBudget budget(Control());
  BudgetNet inside({{0, 0}, {0.98 * range, 0}}, false);
  BudgetNet outside({{0, 0}, {1.02 * range, 0}}, false);
  const double sensitivity = inside.dev[1]->Phy().Config().rx_sensitivity_dbm;
  EXPECT_GE(budget.Inspect(*inside.dev[0], *inside.dev[1], 104).rx_power_dbm, sensitivity);
  EXPECT_EQ(budget.Inspect(*outside.dev[0], *outside.dev[1], 104).success, 0);
  EXPECT_LT(budget.Inspect(*outside.dev[0], *outside.dev[1], 104).rx_power_dbm, sensitivity);
}

}  // namespace
}  // namespace swarmnet
