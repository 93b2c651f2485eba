// The communication-aware term: a C^1 quadratic penalty on predicted SNR.
#include "swarmnet/control/link-term.h"

namespace swarmnet {

double LinkTerm::Value(Vec2 p, std::span<const Vec2> partners,
                       std::span<const Obstacle* const> known,
                       const LinkQualityPredictor& predictor) const {
  double sum = 0;
  for (Vec2 q : partners) {
    const double u = margin_db - (predictor.SnrDb(p, q, known) - threshold_db);
    if (u > 0) sum += u * u;
  }
  return sum;
}

Vec2 LinkTerm::Gradient(Vec2 p, std::span<const Vec2> partners,
                        std::span<const Obstacle* const> known,
                        const LinkQualityPredictor& predictor) const {
  Vec2 g;
  for (Vec2 q : partners) {
    const double u = margin_db - (predictor.SnrDb(p, q, known) - threshold_db);
    if (u <= 0) continue;
    g += (-2 * u) * predictor.SnrGradientDb(p, q, known);
  }
  return g;
}

}  // namespace swarmnet
