// The channel decides "below the delivery floor" from a lower bound of a
// link's loss when the chain finds one cheaply (the Deygout main edge before
// the sub-paths, issue #16); the bound never stands for the loss: a later
// RxPowerDbm gives the exact value, and the cache counters read as if every
// loss had been exact.
#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "swarmnet/wifi/propagation/log-distance-loss.h"
#include "swarmnet/wifi/propagation/obstruction-loss-model.h"
#include "wifi/static-link-fixture.h"

namespace swarmnet {
namespace {

TEST(ChannelLossBound, BelowTheFloorFromABoundAndExactWhenAsked) {
  // A 30 m link: log-distance 46.6777 + 30 log10 30 = 90.99 dB, so 16.02 dBm
  // arrives at -74.97 dBm without obstacles. A 3 m disc centred on the path
  // (v about 4.4, J about 26 dB) puts it below a -95 dBm floor on its own;
  // a 1 m disc near the path's first third adds a sub-path edge, so the
  // exact loss is above the main edge's bound.
  ObstacleSet world;
  world.Add(Obstacle::Circle({15, 0}, 3));
  world.Add(Obstacle::Circle({7, 1.8}, 1));
  test::StaticLinkFixture f(world, {{0, 0}, {30, 0}}, {.delivery_floor_dbm = -95});
  f.SendAt(Seconds(1));
  f.SendAt(Seconds(1) + MilliSeconds(10));
  f.sim.RunUntil(Seconds(2));

  const WirelessChannel& channel = *f.channel;
  EXPECT_TRUE(f.rx_dbm.empty());
  EXPECT_EQ(channel.GetCounters().below_floor, 2u);
  EXPECT_EQ(channel.GetCounters().loss_cache_misses, 1u);
  EXPECT_EQ(channel.GetCounters().loss_cache_hits, 1u);  // the bounded entry, positions unchanged

  // The chain does bound this link (the path the channel took), strictly
  // below the exact loss, which is above the budget.
  const LinkEnds l{{0, 0}, {30, 0}, 1.5, 1.5, 0, 1};
  const double budget = f.TxPowerDbm() + 95;
  const double exact_loss = channel.Loss().LossDb(l, f.FrequencyHz());
  bool exact = true;
  const double bound = channel.Loss().LossBoundDb(l, f.FrequencyHz(), budget + 1e-6, &exact);
  EXPECT_FALSE(exact);
  EXPECT_GT(bound, budget);
  EXPECT_LT(bound, exact_loss - 1);

  // Asked for the power, the channel computes the exact loss (a hit: the
  // link is where it was) and keeps it.
  const double p = f.TxPowerDbm();
  EXPECT_EQ(f.channel->RxPowerDbm(f.dev[0]->Phy(), f.dev[1]->Phy(), p), p - exact_loss);
  EXPECT_EQ(channel.GetCounters().loss_cache_hits, 2u);
  EXPECT_EQ(f.channel->RxPowerDbm(f.dev[0]->Phy(), f.dev[1]->Phy(), p), p - exact_loss);
  EXPECT_EQ(channel.GetCounters().loss_cache_hits, 3u);
  EXPECT_EQ(channel.GetCounters().loss_cache_misses, 1u);
}

TEST(ChannelLossBound, AboveTheFloorTheDeliveryHasTheExactPower) {
  // The same link with a floor the exact loss clears: delivered at the
  // chain's exact power, twice (the second from the cache).
  ObstacleSet world;
  world.Add(Obstacle::Circle({15, 0}, 3));
  world.Add(Obstacle::Circle({7, 1.8}, 1));
  test::StaticLinkFixture f(world, {{0, 0}, {30, 0}}, {.delivery_floor_dbm = -140});
  // (The channel's delivery trace: at about -101 dBm the PHY does not
  // lock on, so rx_begin stays silent.)
  std::vector<double> delivered;
  f.channel->delivery.Connect([&](uint32_t, uint32_t, double dbm) { delivered.push_back(dbm); });
  f.SendAt(Seconds(1));
  f.SendAt(Seconds(1) + MilliSeconds(10));
  f.sim.RunUntil(Seconds(2));
  const LinkEnds l{{0, 0}, {30, 0}, 1.5, 1.5, 0, 1};
  const double expected = f.TxPowerDbm() - f.channel->Loss().LossDb(l, f.FrequencyHz());
  ASSERT_EQ(delivered.size(), 2u);
  EXPECT_EQ(delivered[0], expected);
  EXPECT_EQ(delivered[1], expected);
  EXPECT_EQ(f.channel->GetCounters().loss_cache_hits, 1u);
  EXPECT_EQ(f.channel->GetCounters().below_floor, 0u);
}

TEST(ChannelLossBound, ChainBoundAddsTheTermsInOrder) {
  // Log-distance then obstruction: a bound is the law's exact loss plus the
  // obstruction's bound against what is left; an infinite request is exact.
  ObstacleSet world;
  world.Add(Obstacle::Circle({15, 0}, 3));
  world.Add(Obstacle::Circle({7, 1.8}, 1));
  PropagationLossChain chain;
  const LogDistanceLoss& law = chain.Emplace<LogDistanceLoss>(LogDistanceOptions{});
  const ObstructionLossModel& obstruction =
      chain.Emplace<ObstructionLossModel>(world, ObstructionConfig{});
  const LinkEnds l{{0, 0}, {30, 0}, 1.5, 1.5, 0, 1};
  const double f = 2.4e9;
  bool exact = false;
  EXPECT_EQ(chain.LossBoundDb(l, f, std::numeric_limits<double>::infinity(), &exact),
            chain.LossDb(l, f));
  EXPECT_TRUE(exact);
  const double pl = law.LossDb(l, f);
  bool term_exact = true;
  const double ob = obstruction.LossBoundDb(l, f, 20, &term_exact);
  EXPECT_FALSE(term_exact);
  EXPECT_EQ(chain.LossBoundDb(l, f, pl + 20, &exact), pl + ob);
  EXPECT_FALSE(exact);
  EXPECT_LT(pl + ob, chain.LossDb(l, f));
}

}  // namespace
}  // namespace swarmnet
