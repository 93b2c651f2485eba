// The communication-aware potential term (issue #15, "Communication-aware
// control"): a quadratic penalty on the predicted SNR of the links a vehicle
// should keep,
//
//   J_c(p) = lambda_c sum_k h(margin - (SNR(p, q_k) - threshold)),
//   h(u) = u^2 for u > 0, else 0,
//
// over the partners q_k (their last known positions), with SNR predicted by
// a LinkQualityPredictor from the obstacles the vehicle knows. Zero while
// every link keeps `margin_db` above `threshold_db`; beyond that it pulls
// the vehicle back up the predicted SNR. h is C^1, so the gradient
// -2 lambda_c sum_k h'(u_k)/2 grad SNR(p, q_k) is continuous wherever the
// predictor is smooth. docs/models/controller.md, section
// "Communication-aware term".
#pragma once

#include <span>

#include "swarmnet/core/geometry/obstacle.h"
#include "swarmnet/core/geometry/vec2.h"
#include "swarmnet/core/link-quality-predictor.h"

namespace swarmnet {

struct LinkTerm {
  double threshold_db = 10;  // SNR the link needs (e.g. the control rate's decoding threshold)
  double margin_db = 3;      // the term is zero while SNR >= threshold + margin

  // The unweighted sum over partners, and its gradient with respect to p.
  double Value(Vec2 p, std::span<const Vec2> partners, std::span<const Obstacle* const> known,
               const LinkQualityPredictor& predictor) const;
  Vec2 Gradient(Vec2 p, std::span<const Vec2> partners, std::span<const Obstacle* const> known,
                const LinkQualityPredictor& predictor) const;
};

}  // namespace swarmnet
