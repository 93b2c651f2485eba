// Links with an airborne end (aerial relays, issue #15): the distance is 3D
// and there is no obstruction loss; ground links are unchanged.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "swarmnet/wifi/helper/wifi-helper.h"
#include "swarmnet/wifi/propagation/log-distance-loss.h"
#include "swarmnet/wifi/propagation/obstruction-loss-model.h"
#include "wifi/static-link-fixture.h"

namespace swarmnet {
namespace {

TEST(AirborneLink, GroundLinkDistanceIsTheHorizontalOneBitForBit) {
  const LinkEnds l{{0.1, 0.2}, {30.3, 7.7}, 1.5, 1.5, 0, 1};
  EXPECT_FALSE(l.Airborne());
  EXPECT_EQ(l.DistanceM(), Distance(Vec2{0.1, 0.2}, Vec2{30.3, 7.7}));
}

TEST(AirborneLink, AirborneEndUsesThreeDimensionalDistance) {
  LinkEnds l{{0, 0}, {30, 0}, 1.5, 1.5, 0, 1};
  l.rx_altitude_m = 40;
  EXPECT_TRUE(l.Airborne());
  EXPECT_DOUBLE_EQ(l.DistanceM(), 50);  // 30-40-50
  l.tx_altitude_m = 40;                 // air-air at one altitude: horizontal again
  EXPECT_DOUBLE_EQ(l.DistanceM(), 30);
  const LogDistanceLoss law({.exponent = 3, .reference_distance_m = 1, .reference_loss_db = 40});
  l.tx_altitude_m = 0;
  EXPECT_DOUBLE_EQ(law.LossDb(l, 2.4e9), 40 + 30 * std::log10(50.0));
}

TEST(AirborneLink, NoObstructionLossWithAnAirborneEnd) {
  ObstacleSet world;
  world.Add(Obstacle::Circle({15, 0}, 3));
  const ObstructionLossModel obstruction(world, ObstructionConfig{});
  LinkEnds l{{0, 0}, {30, 0}, 1.5, 1.5, 0, 1};
  EXPECT_GT(obstruction.LossDb(l, 2.4e9), 10);  // the ground link is shadowed
  l.tx_altitude_m = 30;
  EXPECT_EQ(obstruction.LossDb(l, 2.4e9), 0);
}

// Through the channel: an obstacle between two nodes; lifting the receiver
// drops the obstruction loss at once (the cache is dropped) and the power
// is the chain's value for the 3D link.
TEST(AirborneLink, ChannelUsesAltitudeAndDropsCachedLosses) {
  ObstacleSet world;
  world.Add(Obstacle::Circle({15, 0}, 3));
  test::StaticLinkFixture f(world);
  f.SendAt(Seconds(1));
  f.sim.ScheduleAt(Seconds(2), [&] { f.channel->SetAltitude(f.dev[1]->Phy(), 40); });
  f.SendAt(Seconds(3));
  f.sim.RunUntil(Seconds(4));
  const std::vector<double>& rx_dbm = f.rx_dbm;
  ASSERT_EQ(rx_dbm.size(), 2u);
  EXPECT_EQ(f.channel->Altitude(f.dev[1]->Phy()), 40);
  LinkEnds air{{0, 0}, {30, 0}, 1.5, 1.5, 0, 1};
  air.rx_altitude_m = 40;
  EXPECT_DOUBLE_EQ(rx_dbm[1], f.TxPowerDbm() - f.channel->Loss().LossDb(air, f.FrequencyHz()));
  // Longer (50 m instead of 30 m) but line of sight: the obstruction loss of
  // a 3 m disc across the path outweighs the extra distance.
  EXPECT_GT(rx_dbm[1], rx_dbm[0]);
  EXPECT_THROW(f.channel->SetAltitude(f.dev[1]->Phy(), -1), std::invalid_argument);
}

}  // namespace
}  // namespace swarmnet
