// The obstruction-reuse approximation (WirelessChannelConfig::
// obstruction_reuse_m, issue #16): while both ends of a link stay within the
// reuse distance of where its obstruction loss was computed, the channel
// keeps that part and evaluates only the distance law afresh; beyond it, or
// with reuse off, every loss is exact.
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "swarmnet/wifi/propagation/log-distance-loss.h"
#include "swarmnet/wifi/propagation/obstruction-loss-model.h"
#include "wifi/static-link-fixture.h"

namespace swarmnet {
namespace {

// A 30 m link with a 1 m disc 0.5 m beside its middle (about 12 dB of
// obstruction, far above a -140 dBm floor): node 1 is moved between
// broadcasts and the delivered powers recorded.
struct MovingLink {
  explicit MovingLink(double reuse_m)
      : world(MakeWorld()),
        f(world, {{0, 0}, {30, 0}}, {.delivery_floor_dbm = -140, .obstruction_reuse_m = reuse_m}) {
    f.channel->delivery.Connect([this](uint32_t, uint32_t, double dbm) { got.push_back(dbm); });
  }
  static ObstacleSet MakeWorld() {
    ObstacleSet w;
    w.Add(Obstacle::Circle({15, 0.5}, 1));
    return w;
  }
  // Moves node 1 to p at time t and broadcasts from node 0 right after.
  void MoveAndSend(Time t, Vec2 p) {
    f.sim.ScheduleAt(t, [this, p] {
      static_cast<ConstantPositionMobility&>(f.nodes[1].Get<MobilityModel>()).SetPosition(p);
    });
    f.SendAt(t + MicroSeconds(1));
  }
  double Exact(Vec2 rx) const {
    return f.TxPowerDbm() -
           f.channel->Loss().LossDb(LinkEnds{{0, 0}, rx, 1.5, 1.5, 0, 1}, f.FrequencyHz());
  }
  // The power with the distance law at rx and the obstruction loss at `at`.
  double Reused(Vec2 rx, Vec2 at) const {
    const PropagationLossChain& chain = f.channel->Loss();
    const double law = chain.Term(0).LossDb(LinkEnds{{0, 0}, rx, 1.5, 1.5, 0, 1}, f.FrequencyHz());
    const double obstruction =
        chain.Term(1).LossDb(LinkEnds{{0, 0}, at, 1.5, 1.5, 0, 1}, f.FrequencyHz());
    return f.TxPowerDbm() - (law + obstruction);
  }
  ObstacleSet world;
  test::StaticLinkFixture f;
  std::vector<double> got;
};

TEST(ChannelObstructionReuse, KeepsTheObstructionPartWithinTheDistance) {
  MovingLink m(0.25);
  m.MoveAndSend(Seconds(1), {30, 0});
  m.MoveAndSend(Seconds(2), {30.1, 0.1});   // 0.14 m away: reused
  m.MoveAndSend(Seconds(3), {30.2, -0.1});  // 0.22 m from the first: reused
  m.MoveAndSend(Seconds(4), {30.3, 0});     // 0.3 m: evaluated afresh
  m.MoveAndSend(Seconds(5), {30.4, 0});     // 0.1 m from the new anchor
  m.f.sim.RunUntil(Seconds(6));
  ASSERT_EQ(m.got.size(), 5u);
  EXPECT_EQ(m.got[0], m.Exact({30, 0}));
  EXPECT_DOUBLE_EQ(m.got[1], m.Reused({30.1, 0.1}, {30, 0}));
  EXPECT_DOUBLE_EQ(m.got[2], m.Reused({30.2, -0.1}, {30, 0}));
  EXPECT_EQ(m.got[3], m.Exact({30.3, 0}));
  EXPECT_DOUBLE_EQ(m.got[4], m.Reused({30.4, 0}, {30.3, 0}));
  // The approximation is visible: the obstruction part moved with the end.
  EXPECT_NE(m.got[1], m.Exact({30.1, 0.1}));
  EXPECT_EQ(m.f.channel->GetCounters().loss_cache_misses, 2u);
  EXPECT_EQ(m.f.channel->GetCounters().loss_cache_hits, 3u);
}

TEST(ChannelObstructionReuse, OffEveryLossIsExact) {
  MovingLink m(0);
  m.MoveAndSend(Seconds(1), {30, 0});
  m.MoveAndSend(Seconds(2), {30.1, 0.1});
  m.MoveAndSend(Seconds(3), {30.2, -0.1});
  m.f.sim.RunUntil(Seconds(4));
  ASSERT_EQ(m.got.size(), 3u);
  EXPECT_EQ(m.got[0], m.Exact({30, 0}));
  EXPECT_EQ(m.got[1], m.Exact({30.1, 0.1}));
  EXPECT_EQ(m.got[2], m.Exact({30.2, -0.1}));
  EXPECT_EQ(m.f.channel->GetCounters().loss_cache_hits, 0u);
}

TEST(ChannelObstructionReuse, AKeptBoundOnlyDecidesBelowTheFloor) {
  // The obstruction of the 3 m disc on the path is bounded (the link is far
  // below a -95 dBm floor); the end then moves 0.2 m, still below: decided
  // from the kept bound. Asked for the power, the channel evaluates afresh.
  ObstacleSet world;
  world.Add(Obstacle::Circle({15, 0}, 3));
  world.Add(Obstacle::Circle({7, 1.8}, 1));
  test::StaticLinkFixture f(world, {{0, 0}, {30, 0}},
                            {.delivery_floor_dbm = -95, .obstruction_reuse_m = 0.25});
  f.SendAt(Seconds(1));
  f.sim.ScheduleAt(Seconds(2), [&] {
    static_cast<ConstantPositionMobility&>(f.nodes[1].Get<MobilityModel>()).SetPosition({30.2, 0});
  });
  f.SendAt(Seconds(3));
  f.sim.RunUntil(Seconds(4));
  EXPECT_EQ(f.channel->GetCounters().below_floor, 2u);
  EXPECT_EQ(f.channel->GetCounters().loss_cache_misses, 1u);
  EXPECT_EQ(f.channel->GetCounters().loss_cache_hits, 1u);
  const double p = f.TxPowerDbm();
  const double exact =
      f.channel->Loss().LossDb(LinkEnds{{0, 0}, {30.2, 0}, 1.5, 1.5, 0, 1}, f.FrequencyHz());
  EXPECT_EQ(f.channel->RxPowerDbm(f.dev[0]->Phy(), f.dev[1]->Phy(), p), p - exact);
  EXPECT_EQ(f.channel->GetCounters().loss_cache_misses, 2u);
}

TEST(ChannelObstructionReuse, ChainSplitsAndReusesTheObstructionTerm) {
  ObstacleSet world;
  world.Add(Obstacle::Circle({15, 0.5}, 1));
  PropagationLossChain chain;
  chain.Emplace<LogDistanceLoss>(LogDistanceOptions{});
  EXPECT_FALSE(chain.HasReusableTerms());
  chain.Emplace<ObstructionLossModel>(world, ObstructionConfig{});
  EXPECT_TRUE(chain.HasReusableTerms());
  const LinkEnds l{{0, 0}, {30, 0}, 1.5, 1.5, 0, 1};
  double reusable = -1;
  const double total = chain.LossDb(l, 2.412e9, &reusable);
  EXPECT_EQ(total, chain.LossDb(l, 2.412e9));
  EXPECT_EQ(reusable, chain.Term(1).LossDb(l, 2.412e9));
  EXPECT_GT(reusable, 5);
  // Reusing the part at the same positions is the loss itself, bit for bit.
  EXPECT_EQ(chain.LossDbReusing(l, 2.412e9, reusable), total);
  const LinkEnds moved{{0, 0}, {31, 0}, 1.5, 1.5, 0, 1};
  EXPECT_EQ(chain.LossDbReusing(moved, 2.412e9, reusable),
            chain.Term(0).LossDb(moved, 2.412e9) + reusable);
}

TEST(ChannelObstructionReuse, RejectsANegativeDistance) {
  ObstacleSet world;
  EXPECT_THROW(test::StaticLinkFixture(world, {{0, 0}, {30, 0}}, {.obstruction_reuse_m = -1}),
               std::invalid_argument);
}

}  // namespace
}  // namespace swarmnet
