// grad J of potential-field.cc against central finite differences of J
// itself at many random points (relative error < 1e-5), per term and in sum.
#include "swarmnet/control/potential-field.h"

#include <gtest/gtest.h>

#include <vector>

#include "swarmnet/control/eigen-vec2.h"
#include "swarmnet/core/random.h"

namespace swarmnet {
namespace {

constexpr double kH = 1e-6;

Vec2 NumericGradient(const PotentialField& f, Vec2 p, const FieldInput& in) {
  const double dx = (f.Value(p + Vec2{kH, 0}, in) - f.Value(p - Vec2{kH, 0}, in)) / (2 * kH);
  const double dy = (f.Value(p + Vec2{0, kH}, in) - f.Value(p - Vec2{0, kH}, in)) / (2 * kH);
  return {dx, dy};
}

struct Scene {
  std::vector<Obstacle> obstacles;
  std::vector<const Obstacle*> obstacle_ptrs;
  std::vector<Vec2> neighbours{{10, 10}, {11.2, 10.4}, {25, 31}};
  std::vector<Vec2> threats{{28, 28}, {20, 12}};
  Target target = Target::Disc({30, 30}, 2);

  Scene() {
    obstacles.push_back(Obstacle::Circle({20, 20}, 3));
    obstacles.push_back(Obstacle::Circle({6, 6}, 2));
    // Convex polygons: their outside distance is C^1 (no medial axis outside).
    obstacles.push_back(Obstacle::Polygon({{12, 25}, {16, 25}, {16, 27}, {12, 27}}));
    obstacles.push_back(Obstacle::Polygon({{30, 8}, {34, 10}, {31, 13}}));
    for (const Obstacle& o : obstacles) obstacle_ptrs.push_back(&o);
  }
  FieldInput Input() const { return {target, neighbours, obstacle_ptrs, threats}; }
};

// Points away from the kinks: the neighbour cut-off d1, the clamps, and the
// inside of obstacles (medial axis).
bool Smooth(const Scene& s, const PotentialTerms& t, Vec2 p) {
  for (const Obstacle& o : s.obstacles) {
    if (o.SignedDistance(p) < 0.05) return false;
  }
  for (Vec2 q : s.neighbours) {
    const double r = Distance(p, q);
    if (std::abs(r - t.neighbour.d1) < 1e-4 || r < 0.05) return false;
  }
  for (Vec2 m : s.threats) {
    if (Distance(p, m) - t.kill_radius < 0.05) return false;
  }
  return true;
}

void ExpectGradientsMatch(const PotentialWeights& w, int* checked) {
  const Scene scene;
  const PotentialField field(w);
  const FieldInput in = scene.Input();
  RandomStream rng(1, 1, "potential-field-test");
  for (int i = 0; i < 4000; ++i) {
    // Half the points near the repulsive features, where the terms are active.
    Vec2 p = {rng.Uniform(0, 40), rng.Uniform(0, 40)};
    if (i % 2 == 1) {
      const std::vector<Vec2> anchors = {{20, 20}, {6, 6},   {14, 26}, {32, 10}, {10.6, 10.2},
                                         {28, 28}, {20, 12}, {25, 31}, {30, 30}};
      p = anchors[static_cast<size_t>(rng.Integer(0, 8))] +
          Vec2{rng.Uniform(-4.5, 4.5), rng.Uniform(-4.5, 4.5)};
    }
    if (!Smooth(scene, field.TermParameters(), p)) continue;
    const Vec2 analytic = field.Gradient(p, in);
    const Vec2 numeric = NumericGradient(field, p, in);
    const double scale = std::max(Norm(analytic), 1e-6);
    ASSERT_LT(Norm(analytic - numeric) / scale, 1e-5)
        << "p = (" << p.x << ", " << p.y << ") analytic (" << analytic.x << ", " << analytic.y
        << ") numeric (" << numeric.x << ", " << numeric.y << ")";
    ++*checked;
  }
}

TEST(PotentialField, GoalGradientMatchesFiniteDifferences) {
  int n = 0;
  ExpectGradientsMatch({.goal = 1, .neighbour = 0, .obstacle = 0, .threat = 0}, &n);
  EXPECT_GT(n, 2000);
}
TEST(PotentialField, NeighbourGradientMatchesFiniteDifferences) {
  int n = 0;
  ExpectGradientsMatch({.goal = 0, .neighbour = 1, .obstacle = 0, .threat = 0}, &n);
  EXPECT_GT(n, 2000);
}
TEST(PotentialField, ObstacleGradientMatchesFiniteDifferences) {
  int n = 0;
  ExpectGradientsMatch({.goal = 0, .neighbour = 0, .obstacle = 1, .threat = 0}, &n);
  EXPECT_GT(n, 2000);
}
TEST(PotentialField, ThreatGradientMatchesFiniteDifferences) {
  int n = 0;
  ExpectGradientsMatch({.goal = 0, .neighbour = 0, .obstacle = 0, .threat = 1}, &n);
  EXPECT_GT(n, 2000);
}
TEST(PotentialField, WeightedSumGradientMatchesFiniteDifferences) {
  int n = 0;
  ExpectGradientsMatch({.goal = 0.7, .neighbour = 2, .obstacle = 3, .threat = 1.5}, &n);
  EXPECT_GT(n, 2000);
}

TEST(PotentialField, PointTargetGradientIsTwoLambdaTimesOffset) {
  const PotentialField f({.goal = 3, .neighbour = 1, .obstacle = 1, .threat = 1});
  const FieldInput in{
      .target = Target::Point({30, 30}), .neighbours = {}, .obstacles = {}, .threats = {}};
  const Vec2 g = f.Gradient(Vec2{10, 25}, in);
  EXPECT_NEAR(g.x, 2 * 3 * (10 - 30), 1e-12);
  EXPECT_NEAR(g.y, 2 * 3 * (25 - 30), 1e-12);
  EXPECT_DOUBLE_EQ(f.Value({10, 25}, in), 3 * (400 + 25));
  const Eigen::Vector2d ge = f.Gradient(Eigen::Vector2d(10, 25), in);
  EXPECT_EQ(ToVec2(ge), g);
}

TEST(PotentialField, BreakdownSumsWeightedTermsAndDiscIsFlatInside) {
  const Obstacle o = Obstacle::Circle({0, 0}, 1);
  const Obstacle* op = &o;
  const std::vector<Vec2> nb{{3, 1}};
  const std::vector<Vec2> th{{3, -1.5}};
  const PotentialField f({.goal = 2, .neighbour = 3, .obstacle = 5, .threat = 7});
  const FieldInput in{Target::Disc({3, 0}, 0.5), nb, {&op, 1}, th};
  const Vec2 p{1.5, 0};
  const PotentialBreakdown b = f.Terms(p, in);
  EXPECT_DOUBLE_EQ(b.goal, 2 * 1.0 * 1.0);
  EXPECT_DOUBLE_EQ(b.neighbour, 3 * NeighbourTerm{}.Value(Distance(p, nb[0])));
  EXPECT_DOUBLE_EQ(b.obstacle, 5 * DefaultObstacleTerm().Value(0.5));
  EXPECT_DOUBLE_EQ(b.threat,
                   7 * DefaultThreatTerm().Value(Distance(p, th[0]) - std::sqrt(2.0) / 2));
  EXPECT_DOUBLE_EQ(f.Value(p, in), b.Total());
  const FieldInput goal_only{Target::Disc({3, 0}, 0.5), {}, {}, {}};
  EXPECT_EQ(f.Gradient(Vec2{3.2, 0.1}, goal_only), (Vec2{0, 0}));
}

TEST(PotentialField, RejectsBadParameters) {
  EXPECT_THROW(PotentialField({.goal = -1, .neighbour = 1, .obstacle = 1, .threat = 1}),
               std::invalid_argument);
  PotentialTerms t;
  t.neighbour.d1 = t.neighbour.d0;
  EXPECT_THROW(PotentialField({}, t), std::invalid_argument);
  PotentialTerms k;
  k.obstacle.rho0 = 0;
  EXPECT_THROW(PotentialField({}, k), std::invalid_argument);
}

}  // namespace
}  // namespace swarmnet
