// The connectivity term (issue #15): lambda2 of graphs with known spectra,
// the edge weight's smoothness, the known-graph selection, the gradient
// against central differences of the value on random configurations (with
// and without known obstacles), the disconnected case, and the term inside J.
#include "swarmnet/control/connectivity-term.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "swarmnet/control/potential-field.h"

namespace swarmnet {
namespace {

// Log-distance SNR with a smooth extra loss around each known obstacle's
// centre near either end (smooth, so central differences are exact to O(h^2)).
class SmoothPredictor : public LinkQualityPredictor {
 public:
  double SnrDb(Vec2 a, Vec2 b, std::span<const Obstacle* const> known) const override {
    double snr = 60 - 30 * std::log10(std::max(Distance(a, b), 1e-3));
    for (const Obstacle* o : known) {
      snr -= 8 * std::exp(-DistanceSquared(a, o->Center()) / 25);
      snr -= 8 * std::exp(-DistanceSquared(b, o->Center()) / 25);
    }
    return snr;
  }
  Vec2 SnrGradientDb(Vec2 a, Vec2 b, std::span<const Obstacle* const> known) const override {
    const Vec2 d = a - b;
    Vec2 g = (-30 / std::log(10.0) / NormSquared(d)) * d;
    for (const Obstacle* o : known) {
      const Vec2 e = a - o->Center();
      g += (8 * 2.0 / 25 * std::exp(-NormSquared(e) / 25)) * e;
    }
    return g;
  }
};

Eigen::MatrixXd Unweighted(int n, const std::vector<std::pair<int, int>>& edges) {
  Eigen::MatrixXd w = Eigen::MatrixXd::Zero(n, n);
  for (auto [a, b] : edges) w(a, b) = w(b, a) = 1;
  return w;
}

TEST(AlgebraicConnectivity, KnownSpectra) {
  for (int n = 2; n <= 9; ++n) {
    std::vector<std::pair<int, int>> path, cycle, star, complete;
    for (int i = 0; i + 1 < n; ++i) path.emplace_back(i, i + 1);
    cycle = path;
    if (n > 2) cycle.emplace_back(n - 1, 0);
    for (int i = 1; i < n; ++i) star.emplace_back(0, i);
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j) complete.emplace_back(i, j);
    }
    const double pi = std::numbers::pi;
    EXPECT_NEAR(AlgebraicConnectivity(Unweighted(n, path)).lambda2, 2 * (1 - std::cos(pi / n)),
                1e-12)
        << "P_" << n;
    if (n > 2) {
      EXPECT_NEAR(AlgebraicConnectivity(Unweighted(n, cycle)).lambda2,
                  2 * (1 - std::cos(2 * pi / n)), 1e-12)
          << "C_" << n;
    }
    EXPECT_NEAR(AlgebraicConnectivity(Unweighted(n, star)).lambda2, n > 2 ? 1.0 : 2.0, 1e-12)
        << "star " << n;
    EXPECT_NEAR(AlgebraicConnectivity(Unweighted(n, complete)).lambda2, n, 1e-12) << "K_" << n;
  }
  // Weighted: two nodes joined by w have lambda2 = 2w; the Fiedler vector
  // is a unit vector orthogonal to the constant one.
  Eigen::MatrixXd w2(2, 2);
  w2 << 0, 0.3, 0.3, 0;
  const FiedlerPair f = AlgebraicConnectivity(w2);
  EXPECT_NEAR(f.lambda2, 0.6, 1e-12);
  EXPECT_NEAR(f.vector.norm(), 1, 1e-12);
  EXPECT_NEAR(f.vector.sum(), 0, 1e-12);
  // Disconnected: lambda2 = 0; fewer than two nodes: 0 and no vector.
  EXPECT_NEAR(AlgebraicConnectivity(Unweighted(4, {{0, 1}, {2, 3}})).lambda2, 0, 1e-12);
  EXPECT_EQ(AlgebraicConnectivity(Eigen::MatrixXd::Zero(1, 1)).lambda2, 0);
  EXPECT_EQ(AlgebraicConnectivity(Eigen::MatrixXd::Zero(1, 1)).vector.size(), 0);
}

TEST(ConnectivityTerm, EdgeWeightIsAC1Smoothstep) {
  const ConnectivityTerm t{.threshold_db = 10, .width_db = 8};
  EXPECT_EQ(t.EdgeWeight(10), 0);
  EXPECT_EQ(t.EdgeWeight(-50), 0);
  EXPECT_EQ(t.EdgeWeight(18), 1);
  EXPECT_EQ(t.EdgeWeight(99), 1);
  EXPECT_DOUBLE_EQ(t.EdgeWeight(14), 0.5);
  // The derivative vanishes at both ends (C^1) and matches the value.
  EXPECT_NEAR(t.EdgeWeightDerivative(10 + 1e-9), 0, 1e-8);
  EXPECT_NEAR(t.EdgeWeightDerivative(18 - 1e-9), 0, 1e-8);
  for (double s : {10.5, 12.0, 14.0, 17.3}) {
    const double h = 1e-6;
    EXPECT_NEAR(t.EdgeWeightDerivative(s), (t.EdgeWeight(s + h) - t.EdgeWeight(s - h)) / (2 * h),
                1e-8)
        << s;
  }
  EXPECT_DOUBLE_EQ(t.EdgeWeightDerivative(14), 1.5 / 8);  // the maximum, 1.5 / width
}

TEST(ConnectivityTerm, NeighbourhoodIsTheVehiclesComponentNearestFirst) {
  const SmoothPredictor pr;
  // SNR 60 - 30 log10(d): the weight is 0 beyond 46.4 m (10 dB) and 1
  // within 21.5 m (20 dB).
  const ConnectivityTerm t{.threshold_db = 10, .width_db = 10, .max_neighbours = 3};
  // A chain 0 -> 30 -> 60 -> 90 along x (each hop 30 m: weight in (0, 1)),
  // one vehicle far away (200 m from everyone), and one close by.
  const std::vector<Vec2> known{{90, 0}, {200, 200}, {30, 0}, {60, 0}, {5, 5}};
  const KnownGraph g = t.Neighbourhood({0, 0}, known, {}, pr);
  // Reachable: (5, 5), (30, 0), (60, 0), (90, 0); at most 3, nearest first
  // as they join.
  ASSERT_EQ(g.others.size(), 3u);
  EXPECT_EQ(g.others[0].x, 5);
  EXPECT_EQ(g.others[1].x, 30);
  EXPECT_EQ(g.others[2].x, 60);  // 60 m from the vehicle: joins through (30, 0)
  ASSERT_EQ(g.weights.rows(), 3);
  for (Eigen::Index i = 0; i < 3; ++i) EXPECT_EQ(g.weights(i, i), 0);
  EXPECT_EQ(g.weights, g.weights.transpose());
  // Without the cap all four reachable ones, never the far one.
  const ConnectivityTerm all{.threshold_db = 10, .width_db = 10, .max_neighbours = 12};
  const KnownGraph h = all.Neighbourhood({0, 0}, known, {}, pr);
  ASSERT_EQ(h.others.size(), 4u);
  for (Vec2 q : h.others) EXPECT_NE(q.x, 200);
}

// The eigenvalue gap of the graph with the vehicle at p: the gradient formula
// needs a simple lambda2.
double Gap(const ConnectivityTerm& t, Vec2 p, const KnownGraph& g,
           std::span<const Obstacle* const> known, const LinkQualityPredictor& pr) {
  const auto m = static_cast<Eigen::Index>(g.others.size());
  Eigen::MatrixXd w = Eigen::MatrixXd::Zero(m + 1, m + 1);
  w.bottomRightCorner(m, m) = g.weights;
  for (Eigen::Index j = 0; j < m; ++j) {
    w(0, j + 1) = w(j + 1, 0) = t.EdgeWeight(pr.SnrDb(p, g.others[static_cast<size_t>(j)], known));
  }
  Eigen::MatrixXd l = -w;
  l.diagonal() = w.rowwise().sum();
  const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(l).eigenvalues();
  return m >= 2 ? ev(2) - ev(1) : 1.0;
}

void CheckGradients(bool with_obstacles) {
  const SmoothPredictor pr;
  const ConnectivityTerm t{.threshold_db = 10, .width_db = 10, .lambda2_min = 2.0};
  const Obstacle o1 = Obstacle::Circle({20, 25}, 2), o2 = Obstacle::Circle({35, 10}, 3);
  std::vector<const Obstacle*> known;
  if (with_obstacles) known = {&o1, &o2};
  std::mt19937 rng(with_obstacles ? 7 : 3);
  std::uniform_real_distribution<double> coord(0, 60);
  std::uniform_int_distribution<int> count(2, 7);
  int checked = 0;
  for (int trial = 0; trial < 200 && checked < 40; ++trial) {
    std::vector<Vec2> others(static_cast<size_t>(count(rng)));
    for (Vec2& q : others) q = {coord(rng), coord(rng)};
    const Vec2 p{coord(rng), coord(rng)};
    const KnownGraph g = t.Neighbourhood(p, others, known, pr);
    if (g.others.empty() || t.Value(p, g, known, pr) == 0) continue;
    if (Gap(t, p, g, known, pr) < 1e-3) continue;  // repeated lambda2: no gradient
    const Vec2 grad = t.Gradient(p, g, known, pr);
    const double h = 1e-5;
    const Vec2 dx{h, 0}, dy{0, h};
    const Vec2 fd{(t.Value(p + dx, g, known, pr) - t.Value(p - dx, g, known, pr)) / (2 * h),
                  (t.Value(p + dy, g, known, pr) - t.Value(p - dy, g, known, pr)) / (2 * h)};
    const double scale = std::max(1e-3, Norm(grad));
    EXPECT_NEAR(grad.x, fd.x, 1e-5 * scale + 1e-9) << "trial " << trial;
    EXPECT_NEAR(grad.y, fd.y, 1e-5 * scale + 1e-9) << "trial " << trial;
    checked += Norm(grad) > 1e-4 ? 1 : 0;
  }
  EXPECT_GE(checked, 20);  // the check covered the active branch with a real slope
}

TEST(ConnectivityTerm, GradientMatchesFiniteDifferences) { CheckGradients(false); }
TEST(ConnectivityTerm, GradientMatchesFiniteDifferencesWithObstacles) { CheckGradients(true); }

TEST(ConnectivityTerm, ZeroWhenWellConnectedFlatWhenSplit) {
  const SmoothPredictor pr;
  const ConnectivityTerm t{.threshold_db = 10, .width_db = 10, .lambda2_min = 0.5};
  // Three vehicles 10 m apart: weights 1, K_3, lambda2 = 3 >= 0.5: no term.
  const std::vector<Vec2> near{{10, 0}, {5, 8}};
  const KnownGraph g = t.Neighbourhood({0, 0}, near, {}, pr);
  EXPECT_NEAR(t.Lambda2({0, 0}, g, {}, pr), 3, 1e-9);
  EXPECT_EQ(t.Value({0, 0}, g, {}, pr), 0);
  EXPECT_EQ(t.Gradient({0, 0}, g, {}, pr).x, 0);
  // The vehicle far from both (beyond 46.4 m: weight 0): lambda2 = 0, the
  // term is at its ceiling lambda2_min^2 and exerts no force (the known
  // graph is split; the term cannot pull it back together).
  const Vec2 far{-80, 0};
  EXPECT_NEAR(t.Lambda2(far, g, {}, pr), 0, 1e-12);
  EXPECT_NEAR(t.Value(far, g, {}, pr), 0.25, 1e-12);
  EXPECT_NEAR(Norm(t.Gradient(far, g, {}, pr)), 0, 1e-12);
  // Near the split (weight in (0, 1)) it pulls the vehicle back towards them.
  const Vec2 edge{-35, 0};
  ASSERT_GT(t.Value(edge, g, {}, pr), 0);
  const Vec2 grad = t.Gradient(edge, g, {}, pr);
  EXPECT_LT(grad.x, 0);  // descent (-grad) moves +x, towards the others
  // No other node: no term.
  EXPECT_EQ(t.Value({0, 0}, KnownGraph{}, {}, pr), 0);
}

TEST(ConnectivityTerm, InsideJOnlyWithWeightAndGraph) {
  const SmoothPredictor pr;
  PotentialTerms terms;
  terms.connectivity = {.threshold_db = 10, .width_db = 10, .lambda2_min = 1.0};
  const std::vector<Vec2> others{{35, 0}, {60, 10}};
  const KnownGraph g = terms.connectivity.Neighbourhood({0, 0}, others, {}, pr);
  FieldInput in;
  in.target = Target::Point({50, 50});
  in.neighbours = others;
  in.predictor = &pr;
  in.known_graph = &g;
  const PotentialField off(PotentialWeights{}, terms);
  PotentialWeights w;
  w.connectivity = 40;
  const PotentialField on(w, terms);
  const Vec2 p{-5, 3};
  ASSERT_GT(terms.connectivity.Value(p, g, {}, pr), 0);
  EXPECT_EQ(off.Terms(p, in).connectivity, 0);
  EXPECT_DOUBLE_EQ(on.Terms(p, in).connectivity, 40 * terms.connectivity.Value(p, g, {}, pr));
  const Vec2 d = on.Gradient(p, in) - off.Gradient(p, in);
  const Vec2 want = 40 * terms.connectivity.Gradient(p, g, {}, pr);
  EXPECT_NEAR(d.x, want.x, 1e-9);
  EXPECT_NEAR(d.y, want.y, 1e-9);
  // With the weight on but no graph (or no predictor) the term is absent.
  FieldInput bare = in;
  bare.known_graph = nullptr;
  EXPECT_EQ(on.Terms(p, bare).connectivity, 0);
  EXPECT_EQ(on.Gradient(p, bare).x, off.Gradient(p, bare).x);
  // Bad parameters are refused.
  PotentialTerms bad = terms;
  bad.connectivity.width_db = 0;
  EXPECT_THROW(PotentialField(w, bad), std::invalid_argument);
  bad = terms;
  bad.connectivity.lambda2_min = 0;
  EXPECT_THROW(PotentialField(w, bad), std::invalid_argument);
}

}  // namespace
}  // namespace swarmnet
