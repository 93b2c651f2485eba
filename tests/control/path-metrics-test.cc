// Path smoothness metrics on synthetic paths with known answers.
#include "swarmnet/control/path-metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace swarmnet {
namespace {

TEST(PathMetrics, StraightLineHasNoTurnsAndItsLength) {
  std::vector<Vec2> line;
  for (int i = 0; i <= 10; ++i) line.push_back({1.0 * i, 0.5 * i});
  const PathMetrics m = ComputePathMetrics(line);
  EXPECT_NEAR(m.length, 10 * std::hypot(1.0, 0.5), 1e-12);
  EXPECT_EQ(m.turns, 0u);
  EXPECT_EQ(m.reversals, 0u);
  EXPECT_NEAR(m.total_turn, 0, 1e-12);
  EXPECT_EQ(m.ReversalsPerMetre(), 0);
}

TEST(PathMetrics, ZigzagReversesAtEveryVertexButTheFirst) {
  // (0,0) (1,a) (2,0) (3,a) ... : n segments, n - 1 turns alternating in
  // sign, so n - 2 reversals; each turn is 2 atan(a).
  const double a = 0.5;
  const int n = 12;
  std::vector<Vec2> zz;
  for (int i = 0; i <= n; ++i) zz.push_back({1.0 * i, i % 2 ? a : 0.0});
  const PathMetrics m = ComputePathMetrics(zz);
  EXPECT_NEAR(m.length, n * std::hypot(1.0, a), 1e-12);
  EXPECT_EQ(m.turns, static_cast<size_t>(n - 1));
  EXPECT_EQ(m.reversals, static_cast<size_t>(n - 2));
  EXPECT_NEAR(m.total_turn, (n - 1) * 2 * std::atan(a), 1e-12);
  EXPECT_NEAR(m.ReversalsPerMetre(), (n - 2) / m.length, 1e-12);
}

TEST(PathMetrics, ArcTurnsOneWayOnly) {
  // A half circle of radius 4 in 1 m chords: every turn to the left.
  std::vector<Vec2> arc;
  const double r = 4, dphi = 2 * std::asin(0.5 / r);
  for (double phi = 0; phi <= std::numbers::pi; phi += dphi)
    arc.push_back({r * std::cos(phi), r * std::sin(phi)});
  const PathMetrics m = ComputePathMetrics(arc);
  EXPECT_EQ(m.reversals, 0u);
  EXPECT_EQ(m.turns, arc.size() - 2);
  EXPECT_NEAR(m.MeanAbsCurvature(), m.total_turn / m.length, 1e-15);
  // Chord turn angles add up to the tangent's turn between the first and the last chord.
  EXPECT_NEAR(m.total_turn, (arc.size() - 2) * dphi, 1e-9);
}

TEST(PathMetricsDeadBand, SmallWobblesAndRestsAreNotReversals) {
  // Wobble of 1 mm per metre: turns of 0.002 rad, inside the 0.035 rad band.
  std::vector<Vec2> wobble;
  for (int i = 0; i <= 10; ++i) wobble.push_back({1.0 * i, i % 2 ? 1e-3 : 0.0});
  EXPECT_EQ(ComputePathMetrics(wobble).reversals, 0u);
  EXPECT_EQ(ComputePathMetrics(wobble, {.min_segment = 1e-3, .dead_band = 1e-4}).reversals, 8u);
  // Standing still between moves carries no heading: the turn is measured
  // across the pause, so a straight path with pauses stays straight.
  const std::vector<Vec2> paused{{0, 0}, {1, 0}, {1, 0}, {1, 1e-4}, {2, 0}, {3, 0}};
  const PathMetrics m = ComputePathMetrics(paused);
  EXPECT_EQ(m.reversals, 0u);
  EXPECT_EQ(m.turns, 0u);
}

TEST(PathMetrics, WrapsTurnsAcrossMinusPi) {
  // Headings 170 deg then -170 deg: a 20 deg left turn, not 340 deg right.
  const double d = std::numbers::pi / 180;
  const std::vector<Vec2> p{
      {0, 0},
      {std::cos(170 * d), std::sin(170 * d)},
      {std::cos(170 * d) + std::cos(-170 * d), std::sin(170 * d) + std::sin(-170 * d)}};
  const PathMetrics m = ComputePathMetrics(p);
  EXPECT_NEAR(m.total_turn, 20 * d, 1e-12);
  EXPECT_EQ(m.turns, 1u);
  EXPECT_THROW(ComputePathMetrics(p, {.min_segment = -1}), std::invalid_argument);
  EXPECT_THROW(ComputePathMetrics(p, {.dead_band = 4}), std::invalid_argument);
  EXPECT_EQ(ComputePathMetrics(std::vector<Vec2>{}).length, 0);
}

}  // namespace
}  // namespace swarmnet
