// Excess path loss of a link from the obstacles in and near its first Fresnel
// zone (paper, Sec. IV: shadowing "based on the obstruction that lie in the
// first Fresnel zone and the Fresnel zone radius").
//
// The world is the 2D plane, so an obstacle's lateral excursion into the line
// of sight plays the role of a knife edge's height: the signal is taken to
// bend around whichever side of each obstacle is easier. Several obstacles are
// combined with a multiple-knife-edge method (Deygout or Epstein-Peterson).
// docs/models/obstruction-loss.md states the equations and approximations.
//
// The loss is to be added to the free-space (or other) path loss of the link.
// LossDb is const, allocation-free for links near at most 32 obstacles, and
// safe to call concurrently; the caller caches per link.
#pragma once

#include <array>
#include <vector>

#include "swarmnet/core/enum-names.h"
#include "swarmnet/core/geometry/obstacle-set.h"
#include "swarmnet/core/geometry/vec2.h"
#include "swarmnet/wifi/propagation/knife-edge.h"

namespace swarmnet {

enum class MultiEdgeMethod {
  // Main edge (largest v) plus the worst edge of each side sub-path, at most 3
  // edges (Deygout 1966; the 3-edge limit as in ITU-R P.526 editions of ~2001).
  kDeygout,
  // Every edge against the line joining its neighbours' tips, summed
  // (Epstein & Peterson 1953).
  kEpsteinPeterson,
  // Only the single worst edge.
  kSingleWorst,
};

template <>
struct EnumNames<MultiEdgeMethod> {
  static constexpr std::array<EnumName<MultiEdgeMethod>, 3> kTable{{
      {MultiEdgeMethod::kDeygout, "deygout"},
      {MultiEdgeMethod::kEpsteinPeterson, "epstein-peterson"},
      {MultiEdgeMethod::kSingleWorst, "single"},
  }};
};

struct ObstructionConfig {
  KnifeEdgeMethod knife_edge = KnifeEdgeMethod::kExact;
  MultiEdgeMethod multi_edge = MultiEdgeMethod::kDeygout;
  // Extra attenuation per metre of line of sight inside obstacles (0 = opaque
  // obstacles are handled by diffraction alone).
  double db_per_meter_inside = 0;
};

// One obstacle that reaches into the first Fresnel zone (v > -0.78), as seen
// on its own against the direct path.
struct EdgeReport {
  int obstacle_id;
  double d1;        // distance of the edge from a along the path (m)
  double d2;        // distance from the edge to b (m)
  double h;         // penetration into the line of sight (m), < 0 when it clears it
  double r1;        // first Fresnel zone radius at the edge (m)
  double v;         // diffraction parameter sqrt(2) h / r1
  double loss_db;   // J(v), floored at 0 dB
  double inside_m;  // length of the line of sight inside the obstacle (m)
};

class FresnelObstructionLoss {
 public:
  // Keeps a reference: the obstacle set must outlive this object.
  FresnelObstructionLoss(const ObstacleSet& obstacles, ObstructionConfig config = {});

  const ObstructionConfig& Config() const { return config_; }
  // The obstacle set's version: losses computed at another one are stale.
  uint64_t ObstaclesVersion() const { return obstacles_->Version(); }

  // Excess loss in dB (>= 0) of the link a -> b at the given wavelength;
  // symmetric in a and b. Throws std::invalid_argument for a non-positive or
  // non-finite wavelength.
  double LossDb(Vec2 a, Vec2 b, double wavelength_m) const;
  // As above, and replaces *report with every obstructing obstacle in order of
  // distance from a (for diagnostics; this one may allocate). The total is not
  // the sum of the reported single-edge losses: the multi-edge method decides
  // how they combine.
  double LossDb(Vec2 a, Vec2 b, double wavelength_m, std::vector<EdgeReport>* report) const;

  // For a caller that only needs to know whether the loss reaches `enough_db`
  // (the channel's "below the delivery floor"): returns either the exact
  // LossDb (*exact = true) or, with *exact = false, a lower bound of it that
  // is at least `enough_db`, found before the whole multi-edge construction
  // (the first edge deep enough on the direct path, or the Deygout main edge
  // before the sub-paths are searched). A bound is never the loss: callers
  // must not report or cache it as one. Only kDeygout and kSingleWorst bound
  // (their total is at least any one edge's loss); kEpsteinPeterson, and a
  // negative db_per_meter_inside, always return the exact loss.
  double LossBoundDb(Vec2 a, Vec2 b, double wavelength_m, double enough_db, bool* exact) const;

 private:
  double Evaluate(Vec2 a, Vec2 b, double wavelength_m, std::vector<EdgeReport>* report,
                  double enough_db, bool* exact) const;

  const ObstacleSet* obstacles_;
  ObstructionConfig config_;
};

}  // namespace swarmnet
