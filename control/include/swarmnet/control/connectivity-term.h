// Connectivity maintenance (issue #15, "Communication-aware control"): a
// potential term that keeps up the algebraic connectivity lambda2 of the
// graph a vehicle knows, in the manner of Sabattini, Chopra and Secchi
// (decentralised lambda2 estimation and ascent) and Zavlanos and Pappas
// (potential fields on lambda2), computed here per vehicle on its own known
// neighbourhood rather than estimated over the network.
//
// The known graph: node 0 is the vehicle (at p, the point J is evaluated
// at), nodes 1..m its known neighbours q_j (own sensing, received or relayed
// positions). The weight of an edge is a C^1 smoothstep of the predicted SNR
// of the link (LinkQualityPredictor, over the known obstacles only):
//
//   w(s) = 0 for s <= threshold_db, 1 for s >= threshold_db + width_db,
//   w(s) = 3x^2 - 2x^3 in between, x = (s - threshold_db) / width_db.
//
// With L = D - W its weighted Laplacian, lambda2 the second-smallest
// eigenvalue and v a unit Fiedler vector, the term is the hinge
//
//   J_k(p) = lambda_k max(0, lambda2_min - lambda2(p))^2,
//
// zero while the known graph is connected well enough (lambda2 >= lambda2_min)
// and growing as it nears a split; for a simple lambda2,
//
//   grad lambda2 = sum_j w'(s_0j) grad_p s_0j (v_0 - v_j)^2,
//
// (only the vehicle's own edges move with p), so
// grad J_k = -2 lambda_k max(0, lambda2_min - lambda2) grad lambda2. J_k is in
// [0, lambda_k lambda2_min^2] and its gradient is bounded (|w'| <= 1.5 /
// width_db, (v_i - v_j)^2 <= 2). docs/models/controller.md, section
// "Connectivity term", explains the choices and the degenerate cases.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "swarmnet/core/geometry/obstacle.h"
#include "swarmnet/core/geometry/vec2.h"
#include "swarmnet/core/link-quality-predictor.h"

namespace swarmnet {

// lambda2 and a unit Fiedler vector of the weighted Laplacian of a symmetric
// weight matrix (zero diagonal), by Eigen's SelfAdjointEigenSolver. A graph
// of fewer than two nodes has lambda2 = 0 and an empty vector.
struct FiedlerPair {
  double lambda2 = 0;
  Eigen::VectorXd vector;
};
FiedlerPair AlgebraicConnectivity(const Eigen::MatrixXd& weights);

// What the term needs of a vehicle's neighbourhood for one slot: the other
// nodes' positions and the weights among them (they do not move with p, so
// they are predicted once per slot, not once per evaluation).
struct KnownGraph {
  std::vector<Vec2> others;
  Eigen::MatrixXd weights;  // others.size() square, symmetric, zero diagonal
};

struct ConnectivityTerm {
  double threshold_db = 10;      // edge weight 0 at or below this predicted SNR
  double width_db = 10;          // ... and 1 at or above threshold_db + width_db
  double lambda2_min = 0.5;      // the term is zero while lambda2 >= lambda2_min
  uint32_t max_neighbours = 12;  // the known graph keeps at most this many others

  double EdgeWeight(double snr_db) const;
  double EdgeWeightDerivative(double snr_db) const;  // dw/ds [1/dB]

  // The known graph seen from p0 (the vehicle's position at the slot's
  // start): the known neighbours reachable from p0 over edges of nonzero
  // weight (the vehicle's connected component; the rest cannot be kept and
  // would only pin lambda2 at 0), the max_neighbours nearest to p0 of them,
  // and their mutual weights.
  KnownGraph Neighbourhood(Vec2 p0, std::span<const Vec2> known_neighbours,
                           std::span<const Obstacle* const> known,
                           const LinkQualityPredictor& predictor) const;

  // lambda2 of the known graph with the vehicle at p, the unweighted term
  // max(0, lambda2_min - lambda2)^2, and its gradient with respect to p.
  double Lambda2(Vec2 p, const KnownGraph& g, std::span<const Obstacle* const> known,
                 const LinkQualityPredictor& predictor) const;
  double Value(Vec2 p, const KnownGraph& g, std::span<const Obstacle* const> known,
               const LinkQualityPredictor& predictor) const;
  Vec2 Gradient(Vec2 p, const KnownGraph& g, std::span<const Obstacle* const> known,
                const LinkQualityPredictor& predictor) const;
};

}  // namespace swarmnet
