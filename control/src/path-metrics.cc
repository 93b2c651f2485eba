#include "swarmnet/control/path-metrics.h"

#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>

namespace swarmnet {

PathMetrics ComputePathMetrics(std::span<const Vec2> path, PathMetricsConfig config) {
  if (!(config.min_segment >= 0) ||
      !(config.dead_band >= 0 && config.dead_band < std::numbers::pi)) {
    throw std::invalid_argument("PathMetricsConfig: need min_segment >= 0 and 0 <= dead_band < pi");
  }
  PathMetrics m;
  std::optional<double> heading;  // of the last segment that had one
  int last_sign = 0;              // sign of the last significant turn
  for (size_t i = 1; i < path.size(); ++i) {
    const Vec2 d = path[i] - path[i - 1];
    const double len = Norm(d);
    m.length += len;
    if (len < config.min_segment || len == 0) continue;
    const double h = std::atan2(d.y, d.x);
    if (heading) {
      double turn = h - *heading;
      // Wrap to (-pi, pi].
      turn = std::remainder(turn, 2 * std::numbers::pi);
      if (turn <= -std::numbers::pi) turn += 2 * std::numbers::pi;
      m.total_turn += std::abs(turn);
      if (std::abs(turn) > config.dead_band) {
        ++m.turns;
        const int sign = turn > 0 ? 1 : -1;
        if (last_sign != 0 && sign != last_sign) ++m.reversals;
        last_sign = sign;
      }
    }
    heading = h;
  }
  return m;
}

}  // namespace swarmnet
