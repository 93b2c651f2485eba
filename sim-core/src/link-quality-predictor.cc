// The default gradient of a LinkQualityPredictor: central differences.
#include "swarmnet/core/link-quality-predictor.h"

namespace swarmnet {

Vec2 LinkQualityPredictor::SnrGradientDb(Vec2 a, Vec2 b,
                                         std::span<const Obstacle* const> known) const {
  const double h = GradientStep();
  const Vec2 dx{h, 0}, dy{0, h};
  return {(SnrDb(a + dx, b, known) - SnrDb(a - dx, b, known)) / (2 * h),
          (SnrDb(a + dy, b, known) - SnrDb(a - dy, b, known)) / (2 * h)};
}

}  // namespace swarmnet
