#include "swarmnet/control/relay-criteria.h"

#include <algorithm>
#include <vector>

namespace swarmnet {

double PredictedLinkMarginDb(Vec2 a, Vec2 b, std::span<const Obstacle* const> known,
                             const LinkQualityPredictor& predictor, double link_snr_db) {
  return std::min(predictor.SnrDb(a, b, known), predictor.SnrDb(b, a, known)) - link_snr_db;
}

UndirectedGraph PredictedLinkGraph(std::span<const Vec2> positions,
                                   std::span<const Obstacle* const> known,
                                   const LinkQualityPredictor& predictor, double link_snr_db) {
  UndirectedGraph g;
  g.nodes = static_cast<uint32_t>(positions.size());
  for (uint32_t i = 0; i < g.nodes; ++i) {
    for (uint32_t j = i + 1; j < g.nodes; ++j) {
      if (PredictedLinkMarginDb(positions[i], positions[j], known, predictor, link_snr_db) >= 0) {
        g.edges.push_back({i, j, 1.0});
      }
    }
  }
  return g;
}

bool IsCutOfKnownNeighbourhood(Vec2 self, std::span<const Vec2> known_vehicles,
                               std::span<const Obstacle* const> known,
                               const LinkQualityPredictor& predictor, double link_snr_db) {
  if (known_vehicles.empty()) return false;
  std::vector<Vec2> positions;
  positions.reserve(known_vehicles.size() + 1);
  positions.push_back(self);  // vertex 0
  positions.insert(positions.end(), known_vehicles.begin(), known_vehicles.end());
  const UndirectedGraph g = PredictedLinkGraph(positions, known, predictor, link_snr_db);
  // No lambda2 is needed: max_eigen_nodes = 0 skips the eigen solve.
  const GraphMetrics m = AnalyseGraph(g, 0);
  if (std::binary_search(m.articulation_points.begin(), m.articulation_points.end(), 0u)) {
    return true;
  }
  return std::any_of(m.bridges.begin(), m.bridges.end(),
                     [](const GraphEdge& e) { return e.a == 0 || e.b == 0; });
}

}  // namespace swarmnet
