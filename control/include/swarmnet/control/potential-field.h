// The potential J of the paper's eq. (1) and its analytic gradient:
//
//   J(p) = lg f_g(rho(p, T)) + ln sum_j f_n(|p - p_j|)
//        + lo sum_o f_o(d_o(p)) + lm sum_m f_m(|p - m| - R_e)
//
// over what one vehicle knows (its FieldInput): the target T, the known
// neighbour positions p_j, the known obstacles o (d_o = signed distance to the
// boundary) and the known threat positions m. The gradient is the chain rule
// f'(rho) grad(rho) of each term; grad(rho) comes from the geometry
// (Target::DistanceGradient, Obstacle::DistanceGradient, unit vectors).
// docs/models/controller.md has the equations and the defaults.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <optional>
#include <span>
#include <vector>

#include "swarmnet/control/connectivity-term.h"
#include "swarmnet/control/link-term.h"
#include "swarmnet/control/potential-terms.h"
#include "swarmnet/control/target.h"
#include "swarmnet/core/geometry/obstacle.h"
#include "swarmnet/core/geometry/vec2.h"

namespace swarmnet {

// The weights lambda of eq. (1).
struct PotentialWeights {
  double goal = 1.0;          // lambda_g
  double neighbour = 1.0;     // lambda_n
  double obstacle = 1.0;      // lambda_o
  double threat = 1.0;        // lambda_m
  double link = 0.0;          // lambda_c: the communication-aware term (link-term.h); 0 = off
  double connectivity = 0.0;  // lambda_k: lambda2 maintenance (connectivity-term.h); 0 = off
};

// The profiles of the four terms and the threat kill radius R_e (the threat
// distance is measured from the kill circle, rho = |p - m| - R_e).
struct PotentialTerms {
  GoalTerm goal;
  NeighbourTerm neighbour;
  KhatibTerm obstacle = DefaultObstacleTerm();
  KhatibTerm threat = DefaultThreatTerm();
  double kill_radius = std::sqrt(2.0) / 2;  // R_e, paper Sec. IV
  LinkTerm link;
  ConnectivityTerm connectivity;
};

// What the vehicle knows, as non-owning views (valid for one evaluation).
// No target: the goal term is absent (J has only the repulsive parts).
// Neighbours must not include the vehicle itself; a neighbour at exactly p
// contributes no gradient (no defined direction).
// The link term (weights.link > 0) needs link_partners (the known positions
// of the vehicles whose links this one should keep) and a predictor; without
// either it is absent. The connectivity term (weights.connectivity > 0)
// needs known_graph (ConnectivityTerm::Neighbourhood, built once per slot)
// and the predictor; without either, or with no other node in the graph, it
// is absent.
struct FieldInput {
  std::optional<Target> target;
  std::span<const Vec2> neighbours;
  std::span<const Obstacle* const> obstacles;
  std::span<const Vec2> threats;
  std::span<const Vec2> link_partners = {};
  const LinkQualityPredictor* predictor = nullptr;
  const KnownGraph* known_graph = nullptr;
};

// Owning storage for a FieldInput, reused slot after slot.
struct FieldInputStorage {
  std::optional<Target> target;
  std::vector<Vec2> neighbours;
  std::vector<const Obstacle*> obstacles;
  std::vector<Vec2> threats;
  std::vector<Vec2> link_partners;
  const LinkQualityPredictor* predictor = nullptr;
  std::optional<KnownGraph> known_graph;

  FieldInput View() const {
    return {target,
            neighbours,
            obstacles,
            threats,
            link_partners,
            predictor,
            known_graph ? &*known_graph : nullptr};
  }
  void Clear() {
    target.reset();
    neighbours.clear();
    obstacles.clear();
    threats.clear();
    link_partners.clear();
    known_graph.reset();
  }
};

// The four weighted terms of J at one point (their sum is J).
struct PotentialBreakdown {
  double goal = 0;
  double neighbour = 0;
  double obstacle = 0;
  double threat = 0;
  double link = 0;
  double connectivity = 0;
  double Total() const { return goal + neighbour + obstacle + threat + link + connectivity; }
};

class PotentialField {
 public:
  explicit PotentialField(PotentialWeights weights = {}, PotentialTerms terms = {});

  double Value(Vec2 p, const FieldInput& in) const { return Terms(p, in).Total(); }
  PotentialBreakdown Terms(Vec2 p, const FieldInput& in) const;
  // Analytic grad J(p).
  Eigen::Vector2d Gradient(Eigen::Vector2d p, const FieldInput& in) const;
  Vec2 Gradient(Vec2 p, const FieldInput& in) const;

  const PotentialWeights& Weights() const { return weights_; }
  const PotentialTerms& TermParameters() const { return terms_; }

 private:
  bool LinkActive(const FieldInput& in) const {
    return weights_.link > 0 && in.predictor != nullptr && !in.link_partners.empty();
  }
  bool ConnectivityActive(const FieldInput& in) const {
    return weights_.connectivity > 0 && in.predictor != nullptr && in.known_graph != nullptr &&
           !in.known_graph->others.empty();
  }

  PotentialWeights weights_;
  PotentialTerms terms_;
};

}  // namespace swarmnet
