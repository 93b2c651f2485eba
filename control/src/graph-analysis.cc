#include "swarmnet/control/graph-analysis.h"

#include <Eigen/Dense>
#include <algorithm>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/biconnected_components.hpp>
#include <boost/property_map/property_map.hpp>
#include <cmath>
#include <iterator>
#include <limits>
#include <numeric>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

namespace swarmnet {

namespace {

void Check(const UndirectedGraph& g) {
  std::set<std::pair<uint32_t, uint32_t>> seen;
  for (const GraphEdge& e : g.edges) {
    if (e.a >= g.nodes || e.b >= g.nodes) {
      throw std::invalid_argument("graph edge " + std::to_string(e.a) + "-" + std::to_string(e.b) +
                                  ": vertex out of range (graph has " + std::to_string(g.nodes) +
                                  " vertices)");
    }
    if (e.a == e.b) throw std::invalid_argument("graph edge: a loop at " + std::to_string(e.a));
    if (!(e.weight > 0)) throw std::invalid_argument("graph edge: weight must be > 0");
    if (!seen.insert(std::minmax(e.a, e.b)).second) {
      throw std::invalid_argument("graph edge " + std::to_string(e.a) + "-" + std::to_string(e.b) +
                                  " given twice");
    }
  }
}

// Union-find with path halving.
uint32_t Find(std::vector<uint32_t>& parent, uint32_t v) {
  while (parent[v] != v) v = parent[v] = parent[parent[v]];
  return v;
}

}  // namespace

double AlgebraicConnectivity(const UndirectedGraph& g, bool weighted) {
  if (g.nodes < 2) return std::numeric_limits<double>::quiet_NaN();
  Eigen::MatrixXd lap = Eigen::MatrixXd::Zero(g.nodes, g.nodes);
  for (const GraphEdge& e : g.edges) {
    const double w = weighted ? e.weight : 1.0;
    lap(e.a, e.b) -= w;
    lap(e.b, e.a) -= w;
    lap(e.a, e.a) += w;
    lap(e.b, e.b) += w;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(lap, Eigen::EigenvaluesOnly);
  if (solver.info() != Eigen::Success) return std::numeric_limits<double>::quiet_NaN();
  // Eigenvalues come sorted ascending; the smallest is 0 (up to rounding).
  return std::max(0.0, solver.eigenvalues()(1));
}

GraphMetrics AnalyseGraph(const UndirectedGraph& g, size_t max_eigen_nodes) {
  Check(g);
  GraphMetrics m;
  m.nodes = g.nodes;
  m.links = static_cast<uint32_t>(g.edges.size());

  // --- components ---
  std::vector<uint32_t> parent(g.nodes);
  std::iota(parent.begin(), parent.end(), 0u);
  for (const GraphEdge& e : g.edges) {
    const uint32_t ra = Find(parent, e.a), rb = Find(parent, e.b);
    if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
  }
  m.component_of.assign(g.nodes, 0);
  std::vector<uint32_t> index_of_root(g.nodes, UINT32_MAX), sizes;
  for (uint32_t v = 0; v < g.nodes; ++v) {
    const uint32_t r = Find(parent, v);
    if (index_of_root[r] == UINT32_MAX) {
      index_of_root[r] = static_cast<uint32_t>(sizes.size());
      sizes.push_back(0);
    }
    m.component_of[v] = index_of_root[r];
    ++sizes[index_of_root[r]];
  }
  m.components = static_cast<uint32_t>(sizes.size());
  m.largest_component = sizes.empty() ? 0 : *std::max_element(sizes.begin(), sizes.end());

  // --- lambda2 ---
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (m.components > 1) {
    m.lambda2 = m.lambda2_weighted = 0;
  } else if (g.nodes < 2 || g.nodes > max_eigen_nodes) {
    m.lambda2 = m.lambda2_weighted = nan;
  } else {
    m.lambda2 = AlgebraicConnectivity(g, false);
    m.lambda2_weighted = AlgebraicConnectivity(g, true);
  }

  // --- bridges and articulation points (Boost.Graph) ---
  using Graph =
      boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                            boost::property<boost::edge_index_t, size_t>>;
  Graph bg(g.nodes);
  for (size_t i = 0; i < g.edges.size(); ++i) boost::add_edge(g.edges[i].a, g.edges[i].b, i, bg);
  std::vector<size_t> component(g.edges.size());
  auto cmap =
      boost::make_iterator_property_map(component.begin(), boost::get(boost::edge_index, bg));
  std::vector<uint32_t> points;
  const auto result = boost::biconnected_components(bg, cmap, std::back_inserter(points));
  std::vector<size_t> edges_in(result.first, 0);
  for (size_t c : component) ++edges_in[c];
  for (size_t i = 0; i < g.edges.size(); ++i) {
    if (edges_in[component[i]] == 1) {
      GraphEdge e = g.edges[i];
      if (e.a > e.b) std::swap(e.a, e.b);
      m.bridges.push_back(e);
    }
  }
  std::sort(m.bridges.begin(), m.bridges.end(), [](const GraphEdge& x, const GraphEdge& y) {
    return std::pair(x.a, x.b) < std::pair(y.a, y.b);
  });
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  m.articulation_points = std::move(points);
  return m;
}

}  // namespace swarmnet
