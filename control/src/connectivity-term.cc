// Connectivity maintenance: lambda2 of the known graph and its gradient.
#include "swarmnet/control/connectivity-term.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <numeric>

namespace swarmnet {

FiedlerPair AlgebraicConnectivity(const Eigen::MatrixXd& weights) {
  const Eigen::Index n = weights.rows();
  if (n < 2) return {};
  Eigen::MatrixXd laplacian = -weights;
  laplacian.diagonal() = weights.rowwise().sum();
  // Eigenvalues come sorted ascending; lambda1 = 0 with the constant vector.
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(laplacian);
  return {std::max(0.0, solver.eigenvalues()(1)), solver.eigenvectors().col(1)};
}

double ConnectivityTerm::EdgeWeight(double snr_db) const {
  const double x = (snr_db - threshold_db) / width_db;
  if (x <= 0) return 0;
  if (x >= 1) return 1;
  return x * x * (3 - 2 * x);
}

double ConnectivityTerm::EdgeWeightDerivative(double snr_db) const {
  const double x = (snr_db - threshold_db) / width_db;
  if (x <= 0 || x >= 1) return 0;
  return 6 * x * (1 - x) / width_db;
}

KnownGraph ConnectivityTerm::Neighbourhood(Vec2 p0, std::span<const Vec2> known_neighbours,
                                           std::span<const Obstacle* const> known,
                                           const LinkQualityPredictor& predictor) const {
  // Candidates nearest first (ties by index: deterministic).
  std::vector<size_t> order(known_neighbours.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return DistanceSquared(p0, known_neighbours[a]) < DistanceSquared(p0, known_neighbours[b]);
  });
  // Grow the vehicle's component outward: a candidate joins when it has an
  // edge of nonzero weight to a member; passes repeat until none joins.
  std::vector<Vec2> members{p0};
  std::vector<bool> in(order.size(), false);
  for (bool grew = true; grew && members.size() <= max_neighbours;) {
    grew = false;
    for (size_t k = 0; k < order.size() && members.size() <= max_neighbours; ++k) {
      if (in[k]) continue;
      const Vec2 q = known_neighbours[order[k]];
      for (const Vec2 m : members) {
        if (EdgeWeight(predictor.SnrDb(m, q, known)) > 0) {
          in[k] = true;
          members.push_back(q);
          grew = true;
          break;
        }
      }
    }
  }
  KnownGraph g;
  g.others.assign(members.begin() + 1, members.end());
  const auto m = static_cast<Eigen::Index>(g.others.size());
  g.weights = Eigen::MatrixXd::Zero(m, m);
  for (Eigen::Index i = 0; i < m; ++i) {
    for (Eigen::Index j = i + 1; j < m; ++j) {
      const double w = EdgeWeight(predictor.SnrDb(g.others[static_cast<size_t>(i)],
                                                  g.others[static_cast<size_t>(j)], known));
      g.weights(i, j) = g.weights(j, i) = w;
    }
  }
  return g;
}

namespace {

// The full weight matrix with the vehicle at p as node 0.
Eigen::MatrixXd WithVehicle(const ConnectivityTerm& t, Vec2 p, const KnownGraph& g,
                            std::span<const Obstacle* const> known,
                            const LinkQualityPredictor& predictor) {
  const auto m = static_cast<Eigen::Index>(g.others.size());
  Eigen::MatrixXd w = Eigen::MatrixXd::Zero(m + 1, m + 1);
  w.bottomRightCorner(m, m) = g.weights;
  for (Eigen::Index j = 0; j < m; ++j) {
    w(0, j + 1) = w(j + 1, 0) =
        t.EdgeWeight(predictor.SnrDb(p, g.others[static_cast<size_t>(j)], known));
  }
  return w;
}

}  // namespace

double ConnectivityTerm::Lambda2(Vec2 p, const KnownGraph& g,
                                 std::span<const Obstacle* const> known,
                                 const LinkQualityPredictor& predictor) const {
  return AlgebraicConnectivity(WithVehicle(*this, p, g, known, predictor)).lambda2;
}

double ConnectivityTerm::Value(Vec2 p, const KnownGraph& g, std::span<const Obstacle* const> known,
                               const LinkQualityPredictor& predictor) const {
  if (g.others.empty()) return 0;
  const double u = lambda2_min - Lambda2(p, g, known, predictor);
  return u > 0 ? u * u : 0;
}

Vec2 ConnectivityTerm::Gradient(Vec2 p, const KnownGraph& g, std::span<const Obstacle* const> known,
                                const LinkQualityPredictor& predictor) const {
  if (g.others.empty()) return {};
  const FiedlerPair f = AlgebraicConnectivity(WithVehicle(*this, p, g, known, predictor));
  const double u = lambda2_min - f.lambda2;
  if (u <= 0) return {};
  // d lambda2 / d w_0j = (v_0 - v_j)^2 for a unit eigenvector of a simple
  // lambda2 (first-order perturbation: v^T dL v).
  Vec2 grad_lambda2;
  for (size_t j = 0; j < g.others.size(); ++j) {
    const double dw = EdgeWeightDerivative(predictor.SnrDb(p, g.others[j], known));
    if (dw == 0) continue;
    const double dv = f.vector(0) - f.vector(static_cast<Eigen::Index>(j) + 1);
    grad_lambda2 += (dw * dv * dv) * predictor.SnrGradientDb(p, g.others[j], known);
  }
  return (-2 * u) * grad_lambda2;
}

}  // namespace swarmnet
