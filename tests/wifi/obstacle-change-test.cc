// An obstacle added mid-run between two static nodes changes their link at
// once: the channel's cached loss for the link is dropped when the obstacle
// set's version changes (issue #13, "obstacles added or moved mid-run").
#include <gtest/gtest.h>

#include <vector>

#include "wifi/static-link-fixture.h"

namespace swarmnet {
namespace {

TEST(ObstacleChange, AnObstacleAddedBetweenStaticNodesRaisesTheirLossAtOnce) {
  ObstacleSet world;
  test::StaticLinkFixture f(world);
  for (int k = 0; k < 3; ++k) f.SendAt(Seconds(1) + MilliSeconds(10 * k));
  // A wall reaching 1 m past the line of sight, half way.
  f.sim.ScheduleAt(Seconds(2), [&] {
    world.Add(Obstacle::Polygon({{14, -5}, {16, -5}, {16, 1}, {14, 1}}));
  });
  for (int k = 0; k < 3; ++k) f.SendAt(Seconds(3) + MilliSeconds(10 * k));
  f.sim.RunUntil(Seconds(4));

  const std::vector<double>& rx_dbm = f.rx_dbm;
  ASSERT_EQ(rx_dbm.size(), 6u);
  // Before: the same power three times, the last two from the cache.
  EXPECT_EQ(rx_dbm[0], rx_dbm[1]);
  EXPECT_EQ(rx_dbm[1], rx_dbm[2]);
  // After: the wall's diffraction loss (a 1 m edge at mid-path of a 30 m
  // link near 2.4 GHz: v about 1.5, J about 10 dB), from the first frame on.
  EXPECT_LT(rx_dbm[3], rx_dbm[2] - 5);
  EXPECT_EQ(rx_dbm[3], rx_dbm[4]);
  EXPECT_EQ(rx_dbm[4], rx_dbm[5]);
  EXPECT_EQ(f.channel->GetCounters().loss_cache_flushes, 1u);
  // The new value is the chain's own for the new obstacle set.
  const LinkEnds l{{0, 0}, {30, 0}, 1.5, 1.5, 0, 1};
  const double expected = f.TxPowerDbm() - f.channel->Loss().LossDb(l, f.FrequencyHz());
  EXPECT_DOUBLE_EQ(rx_dbm[3], expected);
}

TEST(ObstacleChange, VersionCountsAdds) {
  ObstacleSet set;
  EXPECT_EQ(set.Version(), 0u);
  set.Add(Obstacle::Circle({0, 0}, 1));
  set.Add(Obstacle::Circle({5, 0}, 1));
  EXPECT_EQ(set.Version(), 2u);
}

}  // namespace
}  // namespace swarmnet
