// Aerial relay placement (paper Sec. V; issue #15): the fewest aerial
// vehicles (AVs) and their positions such that
//   (a) every cluster of ground vehicles has some member within R1 of some
//       AV (coverage), and
//   (b) the AVs form a connected graph with links no longer than R2.
// A cluster is a connected component of the ground graph at range R_ground
// (ground vehicles within R_ground of each other already talk; R_ground <= 0
// makes every vehicle its own cluster, so every vehicle must be within R1 of
// an AV). With (a) and (b) the whole network -- ground links inside each
// cluster, ground-AV links up to R1, AV-AV links up to R2 -- is connected.
//
// PlaceRelays solves it by deterministic annealing (K. Rose, "Deterministic
// annealing for clustering, compression, classification, regression, and
// related optimization problems", Proc. IEEE 86(11), 1998): mass-constrained
// Gibbs associations p(y_j|x) ~ p(y_j) exp(-|x - y_j|^2 / T), centroid
// updates, geometric cooling, and a codevector split whenever T falls below
// the critical temperature 2 lambda_max of its cluster's covariance. The two
// constraints are folded into the cost as quadratic penalties (coverage: the
// gap between a cluster's nearest member-AV distance and R1; connectivity:
// the excess over R2 of every edge of the AVs' minimum spanning tree), so the
// centroid update becomes a weighted mean of the data and of the points on
// the constraint circles (a majorise-minimise step). The outer loop tries
// K = min_avs, min_avs + 1, ... max_avs and stops at the first K whose
// annealed placement satisfies both constraints exactly.
//
// PlaceRelaysKMeans (k-means++ and Lloyd for increasing K, no constraint in
// the cost) is the baseline, and PlaceRelaysExhaustive (every set of K
// points of a square grid, smallest K first) the reference; both answer the
// same question and are checked with the same CheckPlacement. The model, the
// objective that breaks ties and the comparison table are in
// docs/models/relay-placement.md.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "swarmnet/core/geometry/vec2.h"

namespace swarmnet {

// The problem: radii in metres.
struct PlacementProblem {
  double r1 = 0;        // ground-AV link range
  double r2 = 0;        // AV-AV link range
  double r_ground = 0;  // ground-ground link range defining clusters; <= 0: singletons
  int min_avs = 1;      // 0 allows "no AV needed" when the ground graph is already connected
  int max_avs = 8;
};

struct AnnealingConfig {
  // Starting temperature [m^2]; <= 0 picks 1.25 times the first critical
  // temperature 2 lambda_max(C_x) of all the ground vehicles (and at least
  // 1 m^2), so the annealing starts with one codevector.
  double initial_temperature = 0;
  double cooling = 0.9;              // T <- cooling * T, in (0, 1)
  double min_temperature = 0.01;     // T_min [m^2]: annealing stops below it
  double split_perturbation = 0.01;  // split offset, as a fraction of the cluster's std. dev.
  double penalty_weight = 10;        // mu: penalty weight relative to the (unit) data mass
  int max_iterations_per_temperature = 200;
  double tolerance = 1e-6;  // fixed point reached when no AV moves more [m]
  int polish_rounds = 6;    // at T_min: mu *= 10 this many times while infeasible
  // A quadratic penalty is never exactly zero at a finite weight, so the
  // penalties aim at r1 (1 - margin) and r2 (1 - margin): a converged
  // placement then meets r1 and r2 themselves.
  double constraint_margin = 1e-3;
  // Still infeasible after polishing: at most this many sweeps of
  // projections onto the violated constraints (see relay-placement.cc).
  int projection_sweeps = 1000;
};

struct PlacementCheck {
  bool coverage = false;   // (a)
  bool connected = false;  // (b)
  int uncovered_clusters = 0;
  bool Holds() const { return coverage && connected; }
};

struct RelayPlacement {
  std::vector<Vec2> avs;         // AV positions
  std::vector<int> association;  // per ground vehicle: index of its nearest AV (-1: no AV)
  std::vector<int> cluster;      // per ground vehicle: its cluster (0 .. clusters - 1)
  int clusters = 0;
  PlacementCheck check;           // of avs, by CheckPlacement
  bool constraints_hold = false;  // check.Holds()
  int iterations = 0;             // fixed-point iterations (DA), Lloyd iterations (k-means),
                                  // placements examined (exhaustive), over all K tried
  int temperatures = 0;           // DA: temperature steps over all K tried
  int splits = 0;                 // DA: critical-temperature splits in the last K tried
  double distortion = 0;          // mean over ground vehicles of the squared distance to
                                  // the nearest AV [m^2] (the tie-breaking objective)
};

// Cluster index of every ground vehicle (components at r_ground, numbered in
// order of their lowest-index member). Returns the count.
int GroundClusters(std::span<const Vec2> ground, double r_ground, std::vector<int>& cluster);

// Constraints (a) and (b) for AVs at `avs` (with 1e-9 m of slack).
PlacementCheck CheckPlacement(std::span<const Vec2> ground, std::span<const int> cluster,
                              int clusters, std::span<const Vec2> avs, const PlacementProblem& p);

// Mean squared distance of the ground vehicles to their nearest AV.
double PlacementDistortion(std::span<const Vec2> ground, std::span<const Vec2> avs);

// Deterministic annealing (above). Deterministic: no random numbers; splits
// go along the principal axis of the cluster. Throws std::invalid_argument
// on bad radii, counts or annealing parameters. If no K <= max_avs
// satisfies the constraints, the placement for max_avs is returned with
// constraints_hold = false.
RelayPlacement PlaceRelays(std::span<const Vec2> ground, const PlacementProblem& problem,
                           const AnnealingConfig& config = {});

struct KMeansConfig {
  uint64_t seed = 1;  // k-means++ seeding (a RandomStream named "kmeans")
  int restarts = 10;  // best distortion of this many seedings per K
  int max_iterations = 100;
};

// Baseline: k-means++ with Lloyd iterations for K = min_avs, ..., max_avs,
// the first K whose clustering of the ground vehicles satisfies the
// constraints (the constraints are checked, not optimised).
RelayPlacement PlaceRelaysKMeans(std::span<const Vec2> ground, const PlacementProblem& problem,
                                 const KMeansConfig& config = {});

struct ExhaustiveConfig {
  double grid_step = 2.0;  // candidate AV positions: a square grid of this pitch [m] over the
                           // ground vehicles' bounding box grown by r1
  int max_avs = 3;         // 1 to 3: the search is O(cells * neighbours^(K-1))
};

// Reference: the smallest K <= config.max_avs (and <= problem.max_avs) for
// which some K grid points satisfy both constraints; among those placements
// the one of least distortion. constraints_hold = false if none exists.
RelayPlacement PlaceRelaysExhaustive(std::span<const Vec2> ground, const PlacementProblem& problem,
                                     const ExhaustiveConfig& config = {});

// Largest distance between matched AVs under the best one-to-one matching
// of two equally long position lists (the bottleneck matching distance;
// exact by permutation search, so at most 8 AVs). Throws on unequal sizes.
double MatchedDistance(std::span<const Vec2> a, std::span<const Vec2> b);

}  // namespace swarmnet
