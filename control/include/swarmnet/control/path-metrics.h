// How smooth a vehicle's path is, from its positions at successive slots
// (issue #15, "Motion a control engineer would accept").
//
// The path is the polyline p_0, p_1, ..., p_n. Segments shorter than
// `min_segment` carry no heading (a vehicle at rest) and are skipped. The
// turn at a vertex is the signed angle between the headings of the segments
// before and after it, wrapped to (-pi, pi]. A turn larger than `dead_band`
// in magnitude is "significant"; a heading reversal is a pair of consecutive
// significant turns of opposite sign (left then right, or right then left):
// the signature of a zigzag. A smooth arc around an obstacle turns one way
// only and has none; a path that swings across a line once per slot has one
// per slot.
#pragma once

#include <cstddef>
#include <span>

#include "swarmnet/core/geometry/vec2.h"

namespace swarmnet {

struct PathMetricsConfig {
  double min_segment = 1e-3;  // [m]: shorter segments have no heading
  double dead_band = 0.035;   // [rad] (about 2 degrees): smaller turns count as straight
};

struct PathMetrics {
  double length = 0;      // sum of segment lengths [m]
  size_t turns = 0;       // significant turns
  size_t reversals = 0;   // sign changes between consecutive significant turns
  double total_turn = 0;  // sum of |turn| over all vertices [rad]
  // Reversals per metre of path (0 for a path of length 0).
  double ReversalsPerMetre() const { return length > 0 ? reversals / length : 0; }
  // Mean absolute curvature: total turn per metre [rad/m].
  double MeanAbsCurvature() const { return length > 0 ? total_turn / length : 0; }
};

// Throws std::invalid_argument unless min_segment >= 0 and 0 <= dead_band < pi.
PathMetrics ComputePathMetrics(std::span<const Vec2> path, PathMetricsConfig config = {});

}  // namespace swarmnet
