#include "swarmnet/control/potential-field.h"

#include <stdexcept>

#include "swarmnet/control/eigen-vec2.h"

namespace swarmnet {

namespace {
void Require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(what);
}
}  // namespace

PotentialField::PotentialField(PotentialWeights weights, PotentialTerms terms)
    : weights_(weights), terms_(terms) {
  Require(weights.goal >= 0 && weights.neighbour >= 0 && weights.obstacle >= 0 &&
              weights.threat >= 0 && weights.link >= 0 && std::isfinite(weights.link) &&
              weights.connectivity >= 0 && std::isfinite(weights.connectivity),
          "PotentialWeights: every lambda must be >= 0");
  Require(std::isfinite(terms.link.threshold_db) && std::isfinite(terms.link.margin_db) &&
              terms.link.margin_db >= 0,
          "LinkTerm: need a finite threshold_db and a finite margin_db >= 0");
  const ConnectivityTerm& c = terms.connectivity;
  Require(std::isfinite(c.threshold_db) && std::isfinite(c.width_db) && c.width_db > 0 &&
              std::isfinite(c.lambda2_min) && c.lambda2_min > 0 && c.max_neighbours >= 1,
          "ConnectivityTerm: need a finite threshold_db, width_db > 0, lambda2_min > 0 and "
          "max_neighbours >= 1");
  const NeighbourTerm& n = terms.neighbour;
  Require(n.alpha > 0 && n.d0 > 0 && n.d1 > n.d0 && n.min_distance > 0 && n.min_distance < n.d0,
          "NeighbourTerm: need alpha > 0 and 0 < min_distance < d0 < d1");
  for (const KhatibTerm* k : {&terms.obstacle, &terms.threat}) {
    Require(k->eta > 0 && k->rho0 > 0 && k->min_distance > 0 && k->min_distance < k->rho0,
            "KhatibTerm: need eta > 0 and 0 < min_distance < rho0");
  }
  Require(terms.kill_radius >= 0 && std::isfinite(terms.kill_radius),
          "PotentialTerms: kill_radius must be finite and >= 0");
}

PotentialBreakdown PotentialField::Terms(Vec2 p, const FieldInput& in) const {
  PotentialBreakdown b;
  if (in.target) b.goal = weights_.goal * terms_.goal.Value(in.target->Distance(p));
  for (Vec2 q : in.neighbours) b.neighbour += terms_.neighbour.Value(Distance(p, q));
  b.neighbour *= weights_.neighbour;
  for (const Obstacle* o : in.obstacles) b.obstacle += terms_.obstacle.Value(o->SignedDistance(p));
  b.obstacle *= weights_.obstacle;
  for (Vec2 m : in.threats) b.threat += terms_.threat.Value(Distance(p, m) - terms_.kill_radius);
  b.threat *= weights_.threat;
  if (LinkActive(in)) {
    b.link = weights_.link * terms_.link.Value(p, in.link_partners, in.obstacles, *in.predictor);
  }
  if (ConnectivityActive(in)) {
    b.connectivity = weights_.connectivity *
                     terms_.connectivity.Value(p, *in.known_graph, in.obstacles, *in.predictor);
  }
  return b;
}

Eigen::Vector2d PotentialField::Gradient(Eigen::Vector2d pe, const FieldInput& in) const {
  const Vec2 p = ToVec2(pe);
  Eigen::Vector2d g = Eigen::Vector2d::Zero();
  if (in.target) {
    // d/dp f_g(rho) = f_g'(rho) grad rho; for a point target this is 2(p - c).
    g += weights_.goal * terms_.goal.Derivative(in.target->Distance(p)) *
         ToEigen(in.target->DistanceGradient(p));
  }
  Eigen::Vector2d gn = Eigen::Vector2d::Zero();
  for (Vec2 q : in.neighbours) {
    gn += terms_.neighbour.Derivative(Distance(p, q)) * ToEigen(Normalized(p - q));
  }
  g += weights_.neighbour * gn;
  Eigen::Vector2d go = Eigen::Vector2d::Zero();
  for (const Obstacle* o : in.obstacles) {
    const double rho = o->SignedDistance(p);
    if (rho >= terms_.obstacle.rho0) continue;  // also skips DistanceGradient's work
    go += terms_.obstacle.Derivative(rho) * ToEigen(o->DistanceGradient(p));
  }
  g += weights_.obstacle * go;
  Eigen::Vector2d gm = Eigen::Vector2d::Zero();
  for (Vec2 m : in.threats) {
    gm +=
        terms_.threat.Derivative(Distance(p, m) - terms_.kill_radius) * ToEigen(Normalized(p - m));
  }
  g += weights_.threat * gm;
  if (LinkActive(in)) {
    g += weights_.link *
         ToEigen(terms_.link.Gradient(p, in.link_partners, in.obstacles, *in.predictor));
  }
  if (ConnectivityActive(in)) {
    g += weights_.connectivity *
         ToEigen(terms_.connectivity.Gradient(p, *in.known_graph, in.obstacles, *in.predictor));
  }
  return g;
}

Vec2 PotentialField::Gradient(Vec2 p, const FieldInput& in) const {
  return ToVec2(Gradient(ToEigen(p), in));
}

}  // namespace swarmnet
