// Connectivity measures of an undirected, weighted graph, independent of
// the radio: connected components, algebraic connectivity (the second
// smallest eigenvalue lambda2 of the graph Laplacian, unweighted and
// weighted), bridges and articulation points. docs/models/connectivity.md
// says what each means for a swarm and what it costs.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace swarmnet {

struct GraphEdge {
  uint32_t a = 0, b = 0;  // vertex indices < nodes, a != b
  double weight = 1;      // > 0; the weighted Laplacian's off-diagonal is -weight
};

struct UndirectedGraph {
  uint32_t nodes = 0;
  std::vector<GraphEdge> edges;  // each pair at most once
};

struct GraphMetrics {
  uint32_t nodes = 0, links = 0;
  uint32_t components = 0, largest_component = 0;
  // 0 exactly when the graph has more than one component (no solve made);
  // NaN when the graph is connected but has more than `max_eigen_nodes`
  // vertices (not computed), or fewer than 2 vertices.
  double lambda2 = 0, lambda2_weighted = 0;
  std::vector<GraphEdge> bridges;             // edges whose removal disconnects their component
  std::vector<uint32_t> articulation_points;  // ascending
  std::vector<uint32_t> component_of;  // component index per vertex, 0-based, by first vertex
};

// Throws std::invalid_argument for an edge with an end >= nodes, a loop, a
// repeated pair or a weight that is not > 0.
GraphMetrics AnalyseGraph(const UndirectedGraph& g, size_t max_eigen_nodes = 1500);

// The second smallest eigenvalue of the Laplacian of a connected graph (dense
// solve, O(n^3)); exposed for tests and benchmarks.
double AlgebraicConnectivity(const UndirectedGraph& g, bool weighted);

}  // namespace swarmnet
