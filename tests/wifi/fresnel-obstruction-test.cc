#include "swarmnet/wifi/propagation/fresnel-obstruction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

namespace swarmnet {
namespace {

// 2.4 GHz (802.11b channel 7 is 2.442 GHz; 2.4 keeps the hand numbers round).
constexpr double kLambda = 299792458.0 / 2.4e9;  // 0.12491352 m

ObstructionConfig Approx(MultiEdgeMethod m = MultiEdgeMethod::kDeygout) {
  return {.knife_edge = KnifeEdgeMethod::kApprox, .multi_edge = m};
}

// k(d1, d2) = sqrt(2 (d1 + d2) / (lambda d1 d2)), so that v = h k.
double K(double d1, double d2) { return std::sqrt(2 * (d1 + d2) / (kLambda * d1 * d2)); }

TEST(FresnelObstructionTest, CircleAcrossMidPathByHand) {
  // a = (0,0), b = (20,0); circle at (10, 0.5), R = 3. The centre is 0.5 m to
  // the left, so passing on the right needs the least bending:
  // h = R - |delta| = 2.5 m at d1 = d2 = 10 m.
  // r1 = sqrt(0.12491352 * 10 * 10 / 20) = 0.7902959 m,
  // v = sqrt(2) * 2.5 / 0.7902959 = 4.4736837,
  // J (P.526 eq. 32) = 6.9 + 20 log10(sqrt(4.3736837^2 + 1) + 4.3736837)
  //                  = 6.9 + 20 log10(8.8602...) = 25.8489 dB.
  ObstacleSet world;
  world.Add(Obstacle::Circle({10, 0.5}, 3));
  FresnelObstructionLoss model(world, Approx());
  std::vector<EdgeReport> report;
  EXPECT_NEAR(model.LossDb({0, 0}, {20, 0}, kLambda, &report), 25.8489, 1e-3);
  ASSERT_EQ(report.size(), 1u);
  EXPECT_EQ(report[0].obstacle_id, 0);
  EXPECT_NEAR(report[0].d1, 10, 1e-12);
  EXPECT_NEAR(report[0].d2, 10, 1e-12);
  EXPECT_NEAR(report[0].h, 2.5, 1e-12);
  EXPECT_NEAR(report[0].r1, 0.7902959, 1e-6);
  EXPECT_NEAR(report[0].v, 4.4736837, 1e-6);
  EXPECT_NEAR(report[0].loss_db, 25.8489, 1e-3);
  // Chord 2 sqrt(R^2 - 0.5^2) = 2 sqrt(8.75) = 5.91608 m.
  EXPECT_NEAR(report[0].inside_m, 5.91608, 1e-5);
  // The exact form uses the same v.
  FresnelObstructionLoss exact(world, {.knife_edge = KnifeEdgeMethod::kExact});
  EXPECT_NEAR(exact.LossDb({0, 0}, {20, 0}, kLambda), KnifeEdgeLossExactDb(4.4736837), 1e-5);
  // The no-report overload agrees.
  EXPECT_EQ(model.LossDb({0, 0}, {20, 0}, kLambda),
            model.LossDb({0, 0}, {20, 0}, kLambda, &report));
}

TEST(FresnelObstructionTest, MirrorImageGivesSameLoss) {
  ObstacleSet left, right;
  left.Add(Obstacle::Circle({10, 2}, 3));    // h = 1 passing on the right
  right.Add(Obstacle::Circle({10, -2}, 3));  // h = 1 passing on the left
  FresnelObstructionLoss l(left, Approx()), r(right, Approx());
  // v = 1 * k(10, 10) = 1.7894737.
  const double expected = KnifeEdgeLossApproxDb(K(10, 10));
  EXPECT_NEAR(l.LossDb({0, 0}, {20, 0}, kLambda), expected, 1e-9);
  EXPECT_NEAR(r.LossDb({0, 0}, {20, 0}, kLambda), expected, 1e-9);
}

TEST(FresnelObstructionTest, DistantOrBehindObstaclesCostNothing) {
  ObstacleSet world;
  world.Add(Obstacle::Circle({10, 8}, 3));  // clears by 5 m >> r1 = 0.79 m
  world.Add(Obstacle::Circle({-5, 0}, 3));  // behind a
  world.Add(Obstacle::Circle({26, 0}, 3));  // beyond b
  world.Add(Obstacle::Polygon({{5, 4}, {15, 4}, {15, 6}, {5, 6}}));
  for (MultiEdgeMethod m : {MultiEdgeMethod::kDeygout, MultiEdgeMethod::kEpsteinPeterson,
                            MultiEdgeMethod::kSingleWorst}) {
    FresnelObstructionLoss model(world, Approx(m));
    std::vector<EdgeReport> report;
    EXPECT_EQ(model.LossDb({0, 0}, {20, 0}, kLambda, &report), 0);
    EXPECT_TRUE(report.empty());
  }
  ObstacleSet empty;
  EXPECT_EQ(FresnelObstructionLoss(empty).LossDb({0, 0}, {20, 0}, kLambda), 0);
}

TEST(FresnelObstructionTest, JustClearingCostsLessThanGrazing) {
  // Circle at (10, 3.2), R = 3: clears by 0.2 m, h = -0.2,
  // v = -0.2 * k(10, 10) = -0.3578947, J (eq. 32) = 3.0501 dB.
  ObstacleSet world;
  world.Add(Obstacle::Circle({10, 3.2}, 3));
  EXPECT_NEAR(FresnelObstructionLoss(world, Approx()).LossDb({0, 0}, {20, 0}, kLambda), 3.0501,
              1e-3);
  const double exact = FresnelObstructionLoss(world).LossDb({0, 0}, {20, 0}, kLambda);
  EXPECT_GT(exact, 0);
  EXPECT_LT(exact, 6.02);
}

TEST(FresnelObstructionTest, TwoEqualEdgesOnTheSameSide) {
  // Path (0,0) -> (40,0); circles at u = 10 and 30, centres 1 m to the right,
  // R = 2: each reaches 1 m past the line of sight (tip w = +1), h = 1.
  // Alone: v = 1 * k(10, 30) = 1.4610990, J = 16.5862 dB.
  // Epstein-Peterson: edge 1 against (0,0)-(30,1): line at u=10 is 1/3, so
  // h' = 2/3, d1 = 10, d2 = 20, v = 1.0331530, J = 14.1380; edge 2 mirrors
  // it. Total 28.2760 dB.
  // Deygout: main edge u = 10 (tie, first) J = 16.5862; right sub-path
  // (10,1)-(40,0): h' = 2/3 at d1 = 20, d2 = 10, J = 14.1380. Total 30.7242.
  ObstacleSet world;
  world.Add(Obstacle::Circle({10, -1}, 2));
  world.Add(Obstacle::Circle({30, -1}, 2));
  const Vec2 a{0, 0}, b{40, 0};
  EXPECT_NEAR(
      FresnelObstructionLoss(world, Approx(MultiEdgeMethod::kSingleWorst)).LossDb(a, b, kLambda),
      16.5862, 1e-3);
  EXPECT_NEAR(FresnelObstructionLoss(world, Approx(MultiEdgeMethod::kEpsteinPeterson))
                  .LossDb(a, b, kLambda),
              28.2760, 1e-3);
  EXPECT_NEAR(
      FresnelObstructionLoss(world, Approx(MultiEdgeMethod::kDeygout)).LossDb(a, b, kLambda),
      30.7242, 1e-3);
}

TEST(FresnelObstructionTest, EdgesOnOppositeSidesForceAZigzag) {
  // A at (10, 1) R = 2 is passed on the right (tip w = -1); B at (30, -1)
  // R = 2 on the left (tip w = +1). Deygout main edge A (v = 1.4610990,
  // 16.5862 dB); right sub-path (10,-1)-(40,0) is at -1/3 at u = 30, so B's
  // left tip needs h' = 1 + 1/3 = 4/3 (its right tip, -3, would need 8/3),
  // v = 4/3 * k(20, 10) = 2.0663060, J = 19.3075. Total 35.8937 dB, more than
  // the same-side case above because the ray must bend twice.
  ObstacleSet world;
  world.Add(Obstacle::Circle({10, 1}, 2));
  world.Add(Obstacle::Circle({30, -1}, 2));
  EXPECT_NEAR(FresnelObstructionLoss(world, Approx()).LossDb({0, 0}, {40, 0}, kLambda), 35.8937,
              1e-3);
}

TEST(FresnelObstructionTest, DeygoutTwoUnequalEdgesByHand) {
  // ITU-R P.526's Deygout construction on two unequal edges whose main edge
  // is the second one, so the sub-path that matters is on the left.
  // Path (0,0) -> (40,0). A: circle at (10, -1), R = 2, tip w = +1 (h = 1);
  // B: circle at (25, -0.5), R = 2.5, tip w = +2 (h = 2).
  //   v_A = 1 * k(10, 30) = 1.4610990, v_B = 2 * k(25, 15) = 2.6136933:
  //   B is the main edge. J(v_B) = 21.251737 dB (eq. 32), 21.342516 (eq. 31).
  //   Left sub-path (0,0) -> (25,2) is at 0.8 at u = 10, so A needs
  //   h' = 0.2 at d1 = 10, d2 = 15: v' = 0.2 * k(10, 15) = 0.3267117,
  //   J = 8.852702 dB (eq. 32), 8.819724 (eq. 31). Right sub-path
  //   (25,2) -> (40,0): no edge.
  //   Deygout = 30.104439 dB (eq. 32), 30.162240 (eq. 31).
  // (Taking the first edge, A, as main instead would give 16.586169 + J(B
  // against (10,1)-(40,0): h' = 1.5, v = 2.1916485) = 36.375042 dB.)
  // Epstein-Peterson: A against (0,0)-(25,2) as above, B against
  // (10,1)-(40,0) = 19.788873: 28.641576 dB. Single worst: J(v_B).
  // Eq. 31 values by Simpson's rule on the Fresnel integrals (2e5 panels),
  // independently of the library's series and continued fraction.
  ObstacleSet world;
  world.Add(Obstacle::Circle({10, -1}, 2));
  world.Add(Obstacle::Circle({25, -0.5}, 2.5));
  const Vec2 a{0, 0}, b{40, 0};
  std::vector<EdgeReport> report;
  EXPECT_NEAR(FresnelObstructionLoss(world, Approx(MultiEdgeMethod::kDeygout))
                  .LossDb(a, b, kLambda, &report),
              30.104439, 1e-5);
  ASSERT_EQ(report.size(), 2u);  // both edges, against the direct path, by u
  EXPECT_NEAR(report[0].v, 1.4610990, 1e-6);
  EXPECT_NEAR(report[0].h, 1, 1e-12);
  EXPECT_NEAR(report[1].v, 2.6136933, 1e-6);
  EXPECT_NEAR(report[1].h, 2, 1e-12);
  EXPECT_NEAR(FresnelObstructionLoss(world, {KnifeEdgeMethod::kExact, MultiEdgeMethod::kDeygout})
                  .LossDb(a, b, kLambda),
              30.162240, 1e-5);
  EXPECT_NEAR(FresnelObstructionLoss(world, Approx(MultiEdgeMethod::kEpsteinPeterson))
                  .LossDb(a, b, kLambda),
              28.641576, 1e-5);
  EXPECT_NEAR(
      FresnelObstructionLoss(world, Approx(MultiEdgeMethod::kSingleWorst)).LossDb(a, b, kLambda),
      21.251737, 1e-5);
  EXPECT_NEAR(
      FresnelObstructionLoss(world, {KnifeEdgeMethod::kExact, MultiEdgeMethod::kSingleWorst})
          .LossDb(a, b, kLambda),
      21.342516, 1e-5);
  // The same from the other end: B's sub-path is then on the right.
  EXPECT_NEAR(FresnelObstructionLoss(world, Approx()).LossDb(b, a, kLambda), 30.104439, 1e-5);
}

TEST(FresnelObstructionTest, AnEdgeThatMattersOnlyForASubPathIsFound) {
  // Path (0,0) -> (100,0). Main edge M: circle at (50, -3), R = 4, tip w = +1
  // (h = 1, v = 1 * k(50, 50) = 0.8002769, J = 12.570960 dB, eq. 32).
  // S: circle at (25, 1.5), R = 0.5, bottom at w = 1. The direct path clears
  // it by 1 m: v = -1 * k(25, 75) = -0.9240801, outside the first zone (and
  // 1 m is beyond the direct corridor's 0.98 m half-width, so the direct
  // search never meets it). But the sub-path (0,0) -> (50,1) of the bent ray
  // is at w = 0.5 there: h' = -0.5, v' = -0.5 * k(25, 25) = -0.5658812,
  // J = 1.475736 dB.
  //   Deygout = 12.570960 + 1.475736 = 14.046696 dB.
  //   Epstein-Peterson: S against (0,0)-(50,1) as above, M against
  //   (25,1)-(100,0): line at 0.666667, h' = 1/3, v = 0.3267117,
  //   J = 8.852702: 10.328438 dB.
  ObstacleSet main_only, both;
  main_only.Add(Obstacle::Circle({50, -3}, 4));
  both.Add(Obstacle::Circle({50, -3}, 4));
  both.Add(Obstacle::Circle({25, 1.5}, 0.5));
  const Vec2 a{0, 0}, b{100, 0};
  EXPECT_NEAR(FresnelObstructionLoss(main_only, Approx()).LossDb(a, b, kLambda), 12.570960, 1e-5);
  std::vector<EdgeReport> report;
  EXPECT_NEAR(FresnelObstructionLoss(both, Approx()).LossDb(a, b, kLambda, &report), 14.046696,
              1e-5);
  // The report lists the edges in the direct path's first zone: M only.
  ASSERT_EQ(report.size(), 1u);
  EXPECT_EQ(report[0].obstacle_id, 0);
  EXPECT_NEAR(
      FresnelObstructionLoss(both, Approx(MultiEdgeMethod::kEpsteinPeterson)).LossDb(a, b, kLambda),
      10.328438, 1e-5);
  // From the other end the sub-path is on the right: the same loss.
  EXPECT_NEAR(FresnelObstructionLoss(both, Approx()).LossDb(b, a, kLambda), 14.046696, 1e-5);
  EXPECT_NEAR(
      FresnelObstructionLoss(both, Approx(MultiEdgeMethod::kEpsteinPeterson)).LossDb(b, a, kLambda),
      10.328438, 1e-5);
}

TEST(FresnelObstructionTest, ACircleAroundAnEndIsAnEdgeAsWellAsAChord) {
  // The rule (docs/models/obstruction-loss.md): an obstacle counts through
  // its part beside the path's span; a circle whose centre lies beyond an end
  // is cut by that end's perpendicular, like a polygon. Here the circle at
  // (-1, 0), R = 2, holds a: its chord on u = 0 is w in [-1.732, 1.732], kept
  // 1e-6 D inside, so either side is very hard to pass -- and the line of
  // sight's 1 m inside the circle is counted once, with that edge.
  ObstacleSet world;
  world.Add(Obstacle::Circle({-1, 0}, 2));
  const Vec2 a{0, 0}, b{20, 0};
  FresnelObstructionLoss model(world,
                               {.knife_edge = KnifeEdgeMethod::kApprox, .db_per_meter_inside = 3});
  std::vector<EdgeReport> report;
  const double loss = model.LossDb(a, b, kLambda, &report);
  ASSERT_EQ(report.size(), 1u);
  EXPECT_NEAR(report[0].inside_m, 1, 1e-12);
  EXPECT_GT(report[0].v, 100);
  EXPECT_NEAR(loss, report[0].loss_db + 3 * 1, 1e-9);
  // The same reach as a square: a polygon around a gives the same v.
  ObstacleSet square;
  const double s = std::sqrt(3.0);
  square.Add(Obstacle::Polygon({{-3, -s}, {1, -s}, {1, s}, {-3, s}}));
  std::vector<EdgeReport> square_report;
  FresnelObstructionLoss(square, Approx()).LossDb(a, b, kLambda, &square_report);
  ASSERT_EQ(square_report.size(), 1u);
  EXPECT_NEAR(report[0].v, square_report[0].v, 1e-6 * report[0].v);
  // A circle beyond the end that misses the path adds neither.
  ObstacleSet aside;
  aside.Add(Obstacle::Circle({-1, 3}, 2));
  EXPECT_EQ(FresnelObstructionLoss(aside, {.db_per_meter_inside = 3}).LossDb(a, b, kLambda), 0);
}

TEST(FresnelObstructionTest, SymmetricInEndpoints) {
  ObstacleSet world;
  world.Add(Obstacle::Circle({6, 6}, 3));
  world.Add(Obstacle::Circle({10, 15}, 3));
  world.Add(Obstacle::Circle({20, 20}, 3));
  world.Add(Obstacle::Polygon({{24, 8}, {30, 9}, {29, 14}, {26, 12}}));
  const Vec2 points[] = {{1, 1}, {15, 24}, {34, 30}, {2, 20}, {33, 5}, {14, 9}};
  for (MultiEdgeMethod m : {MultiEdgeMethod::kDeygout, MultiEdgeMethod::kEpsteinPeterson,
                            MultiEdgeMethod::kSingleWorst}) {
    FresnelObstructionLoss model(world, {KnifeEdgeMethod::kExact, m});
    int obstructed = 0;
    for (Vec2 a : points) {
      for (Vec2 b : points) {
        const double ab = model.LossDb(a, b, kLambda);
        EXPECT_NEAR(ab, model.LossDb(b, a, kLambda), 1e-9) << a.x << "," << a.y << " " << b.x;
        obstructed += ab > 1;
      }
    }
    EXPECT_GT(obstructed, 4);  // the geometry does exercise the model
  }
}

TEST(FresnelObstructionTest, SquareBlockingThePath) {
  // Square [9,11] x [-1,2] across (0,0)-(20,0): going left needs 2 m, right
  // 1 m; the right-side corners are at u = 9 and 11, both with
  // v = 1 * k(9, 11) = 1.7984885, J (eq. 32) = 18.1921 dB.
  ObstacleSet world;
  world.Add(Obstacle::Polygon({{9, -1}, {11, -1}, {11, 2}, {9, 2}}));
  std::vector<EdgeReport> report;
  EXPECT_NEAR(FresnelObstructionLoss(world, Approx()).LossDb({0, 0}, {20, 0}, kLambda, &report),
              18.1921, 1e-3);
  ASSERT_EQ(report.size(), 1u);
  EXPECT_NEAR(report[0].h, 1, 1e-12);
  EXPECT_TRUE(std::abs(report[0].d1 - 9) < 1e-12 || std::abs(report[0].d1 - 11) < 1e-12);
  EXPECT_NEAR(report[0].inside_m, 2, 1e-12);
}

TEST(FresnelObstructionTest, PolygonReachingPastTheEndIsPassedOnTheOpenSide) {
  // A wall on the left from x = -5 to 11 with a tooth down to y = -0.5 over
  // 9 <= x <= 11. Passing on the left would mean going round the wall beyond
  // a; passing on the right needs h = 0.5 at u = 9 or 11:
  // v = 0.5 * k(9, 11) = 0.8992443, J (eq. 32) = 13.2587 dB.
  ObstacleSet world;
  world.Add(Obstacle::Polygon({{-5, 4}, {-5, 3}, {9, 3}, {9, -0.5}, {11, -0.5}, {11, 4}}));
  EXPECT_NEAR(FresnelObstructionLoss(world, Approx()).LossDb({0, 0}, {20, 0}, kLambda), 13.2587,
              1e-3);
}

TEST(FresnelObstructionTest, ChordAttenuationAddsPerMetreInside) {
  ObstacleSet world;
  world.Add(Obstacle::Circle({10, 0.5}, 3));
  ObstructionConfig with = Approx();
  with.db_per_meter_inside = 2;
  const double base = FresnelObstructionLoss(world, Approx()).LossDb({0, 0}, {20, 0}, kLambda);
  const double more = FresnelObstructionLoss(world, with).LossDb({0, 0}, {20, 0}, kLambda);
  EXPECT_NEAR(more - base, 2 * 2 * std::sqrt(8.75), 1e-9);  // 2 dB/m x 5.91608 m
}

TEST(FresnelObstructionTest, ManyEdgesSpillPastTheFixedBuffer) {
  // 40 small posts along a 41 m path, each grazing the line of sight (h = 0,
  // v = 0): every one is reported; single worst is 6.02 dB (eq. 31 at v = 0).
  ObstacleSet world;
  for (int i = 1; i <= 40; ++i) world.Add(Obstacle::Circle({i * 1.0, 0.1}, 0.1));
  std::vector<EdgeReport> report;
  FresnelObstructionLoss worst(world, {KnifeEdgeMethod::kExact, MultiEdgeMethod::kSingleWorst});
  EXPECT_NEAR(worst.LossDb({0, 0}, {41, 0}, kLambda, &report), 20 * std::log10(2.0), 1e-9);
  EXPECT_EQ(report.size(), 40u);
  for (size_t i = 1; i < report.size(); ++i) EXPECT_LT(report[i - 1].d1, report[i].d1);
  const double ep =
      FresnelObstructionLoss(world, {KnifeEdgeMethod::kExact, MultiEdgeMethod::kEpsteinPeterson})
          .LossDb({0, 0}, {41, 0}, kLambda);
  EXPECT_NEAR(ep, 40 * 20 * std::log10(2.0), 1e-6);  // each grazes its neighbours' chord too
}

TEST(FresnelObstructionTest, LossBoundIsBelowTheLossAndReachesWhatWasAsked) {
  // A dense random world (60 circles and 20 squares over 100 m x 100 m, a
  // fixed LCG so the test is reproducible) and links up to ~140 m: each
  // LossBoundDb answer is either the exact LossDb, bit for bit, or a bound
  // at most LossDb and at least the amount asked. Deygout and single-worst
  // do bound for some links (so both early exits are exercised);
  // Epstein-Peterson and an unbounded request never do.
  uint64_t state = 12345;
  const auto next = [&] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) / 9007199254740992.0;  // [0, 1)
  };
  ObstacleSet world;
  for (int i = 0; i < 60; ++i)
    world.Add(Obstacle::Circle({100 * next(), 100 * next()}, 0.5 + 3 * next()));
  for (int i = 0; i < 20; ++i) {
    const Vec2 c{100 * next(), 100 * next()};
    const double h = 0.5 + 2 * next();
    world.Add(Obstacle::Polygon(
        {{c.x - h, c.y - h}, {c.x + h, c.y - h}, {c.x + h, c.y + h}, {c.x - h, c.y + h}}));
  }
  for (KnifeEdgeMethod k : {KnifeEdgeMethod::kExact, KnifeEdgeMethod::kApprox}) {
    for (MultiEdgeMethod m : {MultiEdgeMethod::kDeygout, MultiEdgeMethod::kSingleWorst,
                              MultiEdgeMethod::kEpsteinPeterson}) {
      FresnelObstructionLoss model(world, {k, m, 0.5});
      int bounded = 0, before_main = 0;
      for (int i = 0; i < 400; ++i) {
        const Vec2 a{100 * next(), 100 * next()}, b{100 * next(), 100 * next()};
        const double loss = model.LossDb(a, b, kLambda);
        for (double enough : {-1.0, 0.0, 3.0, 10.0, 25.0, 40.0, 70.0}) {
          bool exact = false;
          const double got = model.LossBoundDb(a, b, kLambda, enough, &exact);
          if (exact) {
            EXPECT_EQ(got, loss) << i << " " << enough;
          } else {
            ++bounded;
            EXPECT_LE(got, loss) << i << " " << enough;
            EXPECT_GE(got, enough) << i << " " << enough;
            // Above J of one edge plus its through-loss: stopped on the
            // direct path or before a sub-path.
            before_main += got < loss - 1e-6;
          }
        }
        bool exact = false;
        EXPECT_EQ(model.LossBoundDb(a, b, kLambda, std::numeric_limits<double>::infinity(), &exact),
                  loss);
        EXPECT_TRUE(exact);
      }
      if (m == MultiEdgeMethod::kEpsteinPeterson) {
        EXPECT_EQ(bounded, 0);
      } else {
        EXPECT_GT(bounded, 100) << static_cast<int>(m);
        EXPECT_GT(before_main, 50) << static_cast<int>(m);
      }
    }
  }
}

// Deygout's construction steps where two edges compete for the main edge: a
// link of the swarm built-in (N = 40, seed 1; four of its obstacles, the
// ends' positions from one delivery of docs/models/propagation.md's
// obstruction-reuse table) whose two worst edges have v = 0.9791 and 0.9754.
// Moving each end by 3 mm swaps them, the sub-paths change, and the
// Deygout total goes from 29.5 to 44.7 dB; Epstein-Peterson and the single
// worst edge stay continuous. This is the model's, not a cache's: the
// obstruction-reuse approximation's rare errors of 15-40 dB are such steps.
TEST(FresnelObstructionTest, DeygoutStepsWhereTwoEdgesSwapAsMainEdge) {
  ObstacleSet world;
  world.Add(Obstacle::Circle({51.778812757983431, 14.896397066080137}, 3));
  world.Add(Obstacle::Circle({42.363054793806889, 27.329637185629299}, 1.5));
  world.Add(Obstacle::Circle({11.672919950990035, 57.466408300031482}, 1.5));
  world.Add(Obstacle::Circle({33.23220386961632, 39.887585203114938}, 3));
  const double lambda = 299792458.0 / 2.412e9;
  const Vec2 a0{67.316573546277539, 2.7672104942917684}, b0{2.7642919342665531, 64.954226332033556};
  const Vec2 a1{67.317422761483769, 2.770052647433709}, b1{2.7671131140902308, 64.955142817358691};
  ASSERT_LT(Distance(a0, a1), 0.004);
  ASSERT_LT(Distance(b0, b1), 0.004);
  const auto loss = [&](MultiEdgeMethod m, Vec2 a, Vec2 b, std::vector<EdgeReport>* report) {
    const FresnelObstructionLoss f(world, {.multi_edge = m});
    return report != nullptr ? f.LossDb(a, b, lambda, report) : f.LossDb(a, b, lambda);
  };
  std::vector<EdgeReport> r0, r1;
  const double deygout0 = loss(MultiEdgeMethod::kDeygout, a0, b0, &r0);
  const double deygout1 = loss(MultiEdgeMethod::kDeygout, a1, b1, &r1);
  EXPECT_NEAR(deygout0, 29.47, 0.01);
  EXPECT_NEAR(deygout1, 44.71, 0.01);
  // The two worst edges (obstacles 0 and 1) swap order.
  const auto v_of = [](const std::vector<EdgeReport>& r, int id) -> double {
    for (const EdgeReport& e : r)
      if (e.obstacle_id == id) return e.v;
    return NAN;
  };
  EXPECT_GT(v_of(r0, 0), v_of(r0, 1));
  EXPECT_LT(v_of(r1, 0), v_of(r1, 1));
  EXPECT_NEAR(v_of(r0, 0), v_of(r0, 1), 0.005);
  for (MultiEdgeMethod m : {MultiEdgeMethod::kEpsteinPeterson, MultiEdgeMethod::kSingleWorst}) {
    EXPECT_NEAR(loss(m, a0, b0, nullptr), loss(m, a1, b1, nullptr), 0.05);
  }
}

TEST(FresnelObstructionTest, RejectsBadWavelength) {
  ObstacleSet world;
  FresnelObstructionLoss model(world);
  EXPECT_THROW(model.LossDb({0, 0}, {1, 0}, 0), std::invalid_argument);
  EXPECT_THROW(model.LossDb({0, 0}, {1, 0}, std::nan("")), std::invalid_argument);
  EXPECT_EQ(model.LossDb({3, 3}, {3, 3}, kLambda), 0);  // no path, no loss
}

}  // namespace
}  // namespace swarmnet
