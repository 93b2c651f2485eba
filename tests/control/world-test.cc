// World: validation messages, sensing within R_d, the R_e kill rule, target
// versions and the mission-running test of Algorithm 1 line 3.
#include "swarmnet/control/world.h"

#include <gtest/gtest.h>

#include <cmath>

namespace swarmnet {
namespace {

PositionFunction At(Vec2 p) {
  return [p](Time) { return p; };
}

TEST(World, PaperDefaults) {
  const World w;
  EXPECT_EQ(w.Area(), (Rect{{0, 0}, {40, 40}}));
  EXPECT_EQ(w.Config().detection_range, 3);
  EXPECT_DOUBLE_EQ(w.Config().kill_radius, std::sqrt(2.0) / 2);
  EXPECT_EQ(w.TargetVersion(), 0u);
  EXPECT_FALSE(w.InsideTarget({30, 30}));
}

TEST(World, RejectsInvalidConfigurations) {
  EXPECT_THROW(World({.area = {{0, 0}, {0, 40}}}), std::invalid_argument);
  EXPECT_THROW(World({.area = {{0, 0}, {40, 40}}, .detection_range = 0}), std::invalid_argument);
  EXPECT_THROW(World({.area = {{0, 0}, {40, 40}}, .detection_range = 3, .kill_radius = -1}),
               std::invalid_argument);
  try {
    World({.area = {{0, 0}, {40, 40}}, .detection_range = 3, .kill_radius = 3});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("R_e"), std::string::npos) << e.what();
  }
  World w;
  w.AddObstacle(Obstacle::Circle({10, 10}, 2));
  try {
    w.AddVehicle(At({11, 10}));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("inside obstacle 0"), std::string::npos) << e.what();
  }
  EXPECT_THROW(w.AddVehicle(At({12, 10})), std::invalid_argument);  // on the boundary
  EXPECT_THROW(w.AddVehicle(At({41, 10})), std::invalid_argument);
  EXPECT_THROW(w.AddVehicle(nullptr), std::invalid_argument);
  EXPECT_EQ(w.VehicleCount(), 0);
  EXPECT_THROW(w.SetTarget(Target::Point({50, 30})), std::invalid_argument);
  EXPECT_THROW(w.SetTarget(Target::Disc({30, 30}, -1)), std::invalid_argument);
  EXPECT_THROW(w.SetTarget(Target::Point({10, 10})), std::invalid_argument);
  EXPECT_EQ(w.TargetVersion(), 0u);
  w.AddVehicle(At({5, 5}));
  EXPECT_THROW(w.AddObstacle(Obstacle::Circle({5, 6}, 2)), std::invalid_argument);
  EXPECT_THROW(w.AddThreat(nullptr), std::invalid_argument);
}

TEST(World, SenseReturnsWhatIsWithinRd) {
  World w;
  const uint32_t me = w.AddVehicle(At({20, 20}));
  const uint32_t near = w.AddVehicle(At({23, 20}));                   // exactly R_d: included
  w.AddVehicle(At({23.001, 20}));                                     // just beyond
  const int o_near = w.AddObstacle(Obstacle::Circle({20, 25}, 2.0));  // distance 3
  w.AddObstacle(Obstacle::Circle({20, 26}, 2.0));                     // distance 4
  const uint32_t m = w.AddThreat([](Time t) { return Vec2{17 + t.Seconds(), 20}; });
  const SensedSet s0 = w.Sense(me, Seconds(0));
  ASSERT_EQ(s0.vehicles.size(), 1u);
  EXPECT_EQ(s0.vehicles[0].id, near);
  ASSERT_EQ(s0.obstacles.size(), 1u);
  EXPECT_EQ(s0.obstacles[0], o_near);
  ASSERT_EQ(s0.threats.size(), 1u);
  EXPECT_EQ(s0.threats[0].id, m);
  EXPECT_EQ(s0.threats[0].position, (Vec2{17, 20}));
  EXPECT_EQ(s0.when, Seconds(0));
  // The threat moves in; at t = 10 s it is 7 m past us.
  EXPECT_TRUE(w.Sense(me, Seconds(10)).threats.empty());
  // kNoVehicle: everyone, including the vehicle at p.
  EXPECT_EQ(w.Sense({20, 20}, 3, Seconds(0)).vehicles.size(), 2u);
}

TEST(World, KillCheckDestroysVehiclesCloserThanRe) {
  // R_e = 0.75 is exact in binary, so "exactly R_e away" is exact too.
  World w({.area = {{0, 0}, {40, 40}}, .detection_range = 3, .kill_radius = 0.75});
  const double re = w.Config().kill_radius;
  const uint32_t a = w.AddVehicle(At({10, 10}));
  const uint32_t b = w.AddVehicle(At({30, 10}));
  w.AddThreat([&](Time t) { return Vec2{10 + re + 1e-9 - t.Seconds() * 2e-9, 10}; });
  w.AddThreat(At({30 + re, 10}));  // exactly R_e: survives ("at least R_e")
  EXPECT_TRUE(w.KillCheck(Seconds(0)).empty());
  const std::vector<uint32_t> killed = w.KillCheck(Seconds(1));  // now R_e - 1e-9 away
  ASSERT_EQ(killed.size(), 1u);
  EXPECT_EQ(killed[0], a);
  EXPECT_FALSE(w.Alive(a));
  EXPECT_TRUE(w.Alive(b));
  EXPECT_EQ(w.AliveVehicles(), std::vector<uint32_t>{b});
  EXPECT_TRUE(w.KillCheck(Seconds(2)).empty());  // already dead: not reported twice
  EXPECT_TRUE(w.Sense(b, Seconds(2)).vehicles.empty());
}

TEST(World, TargetVersionsAndMission) {
  World w;
  Vec2 pos{10, 10};
  w.AddVehicle([&](Time) { return pos; });
  w.SetTarget(Target::Point({20, 30}));
  EXPECT_EQ(w.TargetVersion(), 1u);
  w.SetTarget(Target::Disc({30, 30}, 1));
  EXPECT_EQ(w.TargetVersion(), 2u);
  EXPECT_TRUE(w.InsideTarget({30.5, 30.5}));
  EXPECT_FALSE(w.InsideTarget({31, 31}));
  EXPECT_TRUE(w.MissionRunning(Seconds(0)));
  pos = {30.2, 29.9};
  EXPECT_FALSE(w.MissionRunning(Seconds(0)));
}

}  // namespace
}  // namespace swarmnet
