// The discrete controller step: clip, obstacle/area guard, and the annealing
// escape, checked against closed-form step counts and geometric invariants.
#include "swarmnet/control/gradient-step.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "swarmnet/control/path-metrics.h"
#include "swarmnet/core/random.h"

namespace swarmnet {
namespace {

const Rect kArea{{0, 0}, {40, 40}};

TEST(ClippedGradientStep, KeepsDirectionAndBoundsLength) {
  EXPECT_EQ(ClippedGradientStep({1, 1}, {2, 0}, 0.25, 1), (Vec2{0.5, 1}));
  const Vec2 q = ClippedGradientStep({0, 0}, {-30, -40}, 0.25, 1);  // 12.5 m -> 1 m
  EXPECT_NEAR(q.x, 0.6, 1e-15);
  EXPECT_NEAR(q.y, 0.8, 1e-15);
}

TEST(GuardedMove, StopsBeforeAThinWallInsteadOfCrossingIt) {
  const Obstacle wall = Obstacle::Polygon({{0.9, -5}, {1.1, -5}, {1.1, 5}, {0.9, 5}});
  const Obstacle* w = &wall;
  // Both end points are outside the wall; only the segment test sees it.
  const GuardedMoveResult r = GuardedMove({0, 0}, {2, 0}, kArea.Inflated(10), {&w, 1}, 0.01);
  EXPECT_TRUE(r.shortened);
  EXPECT_FALSE(wall.Intersects({{0, 0}, r.position}));
  EXPECT_NEAR(r.position.x, 0.89, 1e-9);  // clearance 0.01 before x = 0.9
  EXPECT_EQ(r.position.y, 0);
}

TEST(GuardedMove, StaysInTheAreaAndLeavesFreeMovesAlone) {
  const GuardedMoveResult out = GuardedMove({39.5, 20}, {40.5, 20}, kArea, {}, 0.01);
  EXPECT_TRUE(out.shortened);
  EXPECT_TRUE(kArea.Contains(out.position));
  EXPECT_NEAR(out.position.x, 40, 1e-9);
  const GuardedMoveResult free = GuardedMove({10, 10}, {10.5, 10.5}, kArea, {}, 0.01);
  EXPECT_FALSE(free.shortened);
  EXPECT_EQ(free.position, (Vec2{10.5, 10.5}));
}

TEST(GuardedMove, MovingAwayFromACloseObstacleIsAllowed) {
  const Obstacle c = Obstacle::Circle({0, 0}, 1);
  const Obstacle* cp = &c;
  // Start 1 mm off the boundary (closer than the 1 cm clearance).
  const GuardedMoveResult r = GuardedMove({1.001, 0}, {1.5, 0}, kArea.Inflated(10), {&cp, 1}, 0.01);
  EXPECT_FALSE(r.shortened);
  const GuardedMoveResult in =
      GuardedMove({1.001, 0}, {0.5, 0}, kArea.Inflated(10), {&cp, 1}, 0.01);
  EXPECT_TRUE(in.shortened);
  EXPECT_FALSE(c.Contains(in.position));
}

// Steps for a lone vehicle, goal term only, point target at distance d:
// while 2 alpha lg rho >= s (s = v_max dt) the step is s; below the switch
// radius r_s = s / (2 alpha lg) the remaining distance shrinks by the factor
// q = 1 - 2 alpha lg per step, so reaching tolerance tol takes at most
// ceil((d - r_s) / s) + 1 + ceil(ln(r_s / tol) / ln(1 / q)) steps, and at least
// ceil((d - tol) / s) because no step is longer than s.
TEST(GradientStepper, LoneVehicleReachesPointTargetInAnalyticStepCount) {
  const StepConfig cfg{};  // gain 0.25, 1 m/s, 1 s
  const double s = cfg.MaxStep();
  const PotentialField field;  // lg = 1
  const Vec2 start{2, 3};
  const Target target = Target::Point({30, 30});
  const FieldInput in{target, {}, {}, {}};
  const double d = Distance(start, target.center);
  const double tol = 0.01;
  const double rs = s / (2 * cfg.gain * field.Weights().goal);
  const double q = 1 - 2 * cfg.gain * field.Weights().goal;
  const int upper = static_cast<int>(std::ceil((d - rs) / s) + 1 +
                                     std::ceil(std::log(rs / tol) / std::log(1 / q)));
  const int lower = static_cast<int>(std::ceil((d - tol) / s));
  GradientStepper stepper(cfg);
  RandomStream rng(1, 1, "lone");
  Vec2 p = start;
  int steps = 0;
  while (target.Distance(p) > tol && steps < 1000) {
    const Vec2 next = stepper.Step(p, field, in, kArea, rng).position;
    EXPECT_LE(Distance(p, next), s + 1e-12);
    p = next;
    ++steps;
  }
  EXPECT_LE(steps, upper);
  EXPECT_GE(steps, lower);
  EXPECT_LE(steps, static_cast<int>(std::ceil(d / s)) + 8);  // "ceil(d / (v dt)) + a few"
}

struct DriveResult {
  bool reached = false;
  int steps = 0;
  int escapes = 0;
  Vec2 final_position;
  std::vector<Vec2> path;     // start and the position after every step
  double min_distance = 1e9;  // to the obstacle boundary, over the steps
};

// Drives a vehicle from `start` towards `target` with one circular obstacle
// in the way, checking on every step that it neither ends inside nor crosses
// the obstacle.
DriveResult DriveAroundObstacle(Vec2 start, const Obstacle& obstacle, Target target,
                                EscapeConfig esc, uint64_t seed, StepConfig step = {}) {
  const Obstacle* op = &obstacle;
  const FieldInput in{target, {}, {&op, 1}, {}};
  const PotentialField field;
  GradientStepper stepper(step, esc);
  RandomStream rng(seed, 1, "escape");
  DriveResult run;
  Vec2 p = start;
  run.path.push_back(p);
  for (; run.steps < 400; ++run.steps) {
    if (target.Distance(p) <= 1.0) {
      run.reached = true;
      break;
    }
    const StepOutcome o = stepper.Step(p, field, in, kArea, rng);
    EXPECT_FALSE(obstacle.Contains(o.position)) << run.steps;
    EXPECT_FALSE(obstacle.Intersects({p, o.position})) << run.steps;
    EXPECT_TRUE(kArea.Contains(o.position));
    run.escapes += o.escaping ? 1 : 0;
    p = o.position;
    run.path.push_back(p);
    run.min_distance = std::min(run.min_distance, obstacle.SignedDistance(p));
  }
  run.final_position = p;
  return run;
}

TEST(GradientStepper, HeadOnObstacleTrapsPlainGradientDescent) {
  // Vehicle, obstacle centre and target on one line: grad J has no sideways
  // component, so pure descent stops in front of the obstacle (a saddle).
  const Obstacle o = Obstacle::Circle({20, 20}, 3);
  const DriveResult run = DriveAroundObstacle({5, 20}, o, Target::Point({35, 20}), {}, 1);
  EXPECT_FALSE(run.reached);
  EXPECT_EQ(run.final_position.y, 20);
  EXPECT_LT(run.final_position.x, 17);
  EXPECT_GT(run.final_position.x, 16);  // stopped within rho0 = 1 m of the boundary
}

TEST(GradientStepper, GradientSlotsNeverIncreaseJ) {
  // Armijo backtracking: in front of an obstacle the plain clipped step
  // alternates between 1 m out and the clearance; with it J is monotone.
  const Obstacle o = Obstacle::Circle({20, 20}, 3);
  const Obstacle* op = &o;
  const FieldInput in{Target::Point({35, 20}), {}, {&op, 1}, {}};
  const PotentialField field;
  GradientStepper stepper;
  RandomStream rng(1, 1, "monotone");
  Vec2 p{5, 20};
  for (int i = 0; i < 60; ++i) {
    const Vec2 next = stepper.Step(p, field, in, kArea, rng).position;
    EXPECT_LE(field.Value(next, in), field.Value(p, in)) << i;
    p = next;
  }
  // Settled where the forces balance: 2 (35 - x) = (1/rho - 1) / rho^2, rho = 17 - x.
  const double rho = 17 - p.x;
  EXPECT_NEAR(2 * (35 - p.x), (1 / rho - 1) / (rho * rho), 0.05 * 2 * (35 - p.x));
}

TEST(GradientStepper, EscapeGetsAroundHeadOnObstacle) {
  const Obstacle o = Obstacle::Circle({20, 20}, 3);
  int reached = 0;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    const DriveResult run =
        DriveAroundObstacle({5, 20}, o, Target::Point({35, 20}), {.enabled = true}, seed);
    reached += run.reached ? 1 : 0;
    EXPECT_GT(run.escapes, 0);
  }
  EXPECT_EQ(reached, 10);
}

TEST(GradientStepper, OffAxisApproachSlidesAroundWithoutEscape) {
  const Obstacle o = Obstacle::Circle({20, 20}, 3);
  const DriveResult run = DriveAroundObstacle({5, 21}, o, Target::Point({35, 20}), {}, 1);
  EXPECT_TRUE(run.reached);
  EXPECT_EQ(run.escapes, 0);
  // Around a 3 m obstacle the path is longer than the 30 m straight line, but
  // not by much more than the half-circumference detour.
  EXPECT_GT(run.steps, 29);
  EXPECT_LT(run.steps, 60);
}

// Issue #15: beside an obstacle the explicit step overshoots the contour
// every slot (a zigzag); the proximal (implicit) step follows it. Same
// start, obstacle and target as the off-axis test above.
TEST(GradientStepper, ExplicitStepZigzagsAlongTheContour) {
  const Obstacle o = Obstacle::Circle({20, 20}, 3);
  const DriveResult run = DriveAroundObstacle({5, 21}, o, Target::Point({35, 20}), {}, 1);
  ASSERT_TRUE(run.reached);
  const PathMetrics m = ComputePathMetrics(run.path);
  // Measured: the path swings in and out of the contour once a slot or so.
  EXPECT_GT(m.reversals, 5u);
  EXPECT_GT(m.ReversalsPerMetre(), 0.15);
}

TEST(GradientStepper, ProximalStepFollowsTheContourSmoothly) {
  const Obstacle o = Obstacle::Circle({20, 20}, 3);
  const StepConfig prox{.method = StepMethod::kProximal};
  for (double y0 : {21.0, 22.0, 18.5}) {
    const DriveResult run = DriveAroundObstacle({5, y0}, o, Target::Point({35, 20}), {}, 1, prox);
    ASSERT_TRUE(run.reached) << y0;  // DriveAroundObstacle checks entering/crossing every step
    EXPECT_EQ(run.escapes, 0);
    EXPECT_GT(run.min_distance, 0.05) << y0;
    const PathMetrics m = ComputePathMetrics(run.path);
    EXPECT_LE(m.ReversalsPerMetre(), 0.05) << y0 << ": " << m.reversals << " in " << m.length;
    // Not a detour: at most the straight 30 m plus half the circumference.
    EXPECT_LT(m.length, 30 + std::numbers::pi * 4) << y0;
  }
}

TEST(GradientStepper, ProximalStepIsDeterministicAndKeepsTheEscape) {
  const Obstacle o = Obstacle::Circle({20, 20}, 3);
  const StepConfig prox{.method = StepMethod::kProximal};
  const DriveResult a = DriveAroundObstacle({5, 21.3}, o, Target::Point({35, 20}), {}, 1, prox);
  const DriveResult b = DriveAroundObstacle({5, 21.3}, o, Target::Point({35, 20}), {}, 1, prox);
  EXPECT_EQ(a.path, b.path);
  // Head on: the proximal step has no sideways component either (a saddle);
  // the escape still gets the vehicle around.
  int reached = 0;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    const DriveResult run =
        DriveAroundObstacle({5, 20}, o, Target::Point({35, 20}), {.enabled = true}, seed, prox);
    reached += run.reached ? 1 : 0;
  }
  EXPECT_EQ(reached, 10);
}

TEST(GradientStepper, ProximalStepNeverCrossesAThinWall) {
  // A 0.2 m wall 0.6 m ahead, target 1 m behind it: the reachable disc
  // reaches past the wall, where J is lower, so the guard (or the explicit
  // fallback) must stop every move short of it.
  const Obstacle wall = Obstacle::Polygon({{10.6, 15}, {10.8, 15}, {10.8, 25}, {10.6, 25}});
  const Obstacle* w = &wall;
  const FieldInput in{Target::Point({11.8, 20.3}), {}, {&w, 1}, {}};
  const PotentialField field;
  GradientStepper stepper({.method = StepMethod::kProximal});
  RandomStream rng(1, 1, "wall");
  Vec2 p{10, 20};
  for (int i = 0; i < 60; ++i) {
    const StepOutcome o = stepper.Step(p, field, in, kArea, rng);
    ASSERT_FALSE(wall.Intersects({p, o.position})) << i;
    ASSERT_FALSE(wall.Contains(o.position)) << i;
    EXPECT_LE(field.Value(o.position, in), field.Value(p, in)) << i;
    p = o.position;
  }
  EXPECT_LT(p.x, 10.6);
}

TEST(ProximalStep, FirstIterateIsTheClippedGradientStepAndTheLimitIsBackwardEuler) {
  const PotentialField field;  // goal only
  const Target target = Target::Point({10, 10});
  const FieldInput in{target, {}, {}, {}};
  // Far: one iteration = the explicit clipped step.
  const Vec2 far{0, 0};
  const Vec2 one = ProximalStep(far, field, in, 0.25, 1, 1, 1e-9);
  const Vec2 explicit_step = ClippedGradientStep(far, field.Gradient(far, in), 0.25, 1);
  EXPECT_NEAR(one.x, explicit_step.x, 1e-12);
  EXPECT_NEAR(one.y, explicit_step.y, 1e-12);
  // Near (unclipped): backward Euler of dp/dt = -alpha 2 (p - c) over one
  // slot, p+ - c = (p - c) / (1 + 2 alpha); the explicit step gives (p - c) / 2.
  const Vec2 near{10.9, 10};
  const Vec2 q = ProximalStep(near, field, in, 0.25, 1, 200, 1e-12);
  EXPECT_NEAR(q.x, 10 + 0.9 / 1.5, 1e-6);
  EXPECT_NEAR(q.y, 10, 1e-9);
  // Clipped: the minimiser of the goal term on the unit disc is the point
  // 1 m straight toward the target.
  const Vec2 c = ProximalStep(far, field, in, 0.25, 1, 200, 1e-12);
  EXPECT_NEAR(c.x, std::sqrt(0.5), 1e-6);
  EXPECT_NEAR(c.y, std::sqrt(0.5), 1e-6);
}

TEST(GradientStepper, TwoVehiclesWithOnlyNeighbourTermsSettleAtD0) {
  const PotentialField field({.goal = 0, .neighbour = 1, .obstacle = 0, .threat = 0});
  const double d0 = field.TermParameters().neighbour.d0;
  for (double start_gap : {0.3, 1.0, 2.5}) {
    Vec2 a{20, 20}, b{20 + start_gap, 20.1};
    GradientStepper sa, sb;
    RandomStream rng(1, 1, "pair");
    for (int i = 0; i < 300; ++i) {
      // Synchronous slot: both plan from the other's previous position.
      const std::vector<Vec2> na{b}, nb{a};
      const Vec2 a2 = sa.Step(a, field, {std::nullopt, na, {}, {}}, kArea, rng).position;
      const Vec2 b2 = sb.Step(b, field, {std::nullopt, nb, {}, {}}, kArea, rng).position;
      a = a2;
      b = b2;
    }
    EXPECT_NEAR(Distance(a, b), d0, 1e-3) << start_gap;
  }
}

TEST(GradientStepper, TemperatureScheduleAndValidation) {
  const GradientStepper s({}, {.enabled = true, .t0 = 3});
  EXPECT_DOUBLE_EQ(s.Temperature(1), 3 / std::log(2.0));
  EXPECT_DOUBLE_EQ(s.Temperature(9), 3 / std::log(10.0));
  EXPECT_THROW(GradientStepper({.gain = 0}), std::invalid_argument);
  EXPECT_THROW(GradientStepper({.proximal_iterations = 0}), std::invalid_argument);
  EXPECT_THROW(GradientStepper({.proximal_tolerance = 0}), std::invalid_argument);
  EXPECT_THROW(GradientStepper({.method = static_cast<StepMethod>(7)}), std::invalid_argument);
  EXPECT_THROW(GradientStepper({}, {.enabled = true, .window_slots = 0}), std::invalid_argument);
}

}  // namespace
}  // namespace swarmnet
