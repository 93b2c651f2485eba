// AnalyseGraph against graphs whose lambda2, components, bridges and
// articulation points are known in closed form or by hand.
#include "swarmnet/experiment/connectivity/graph-analysis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace swarmnet {
namespace {

UndirectedGraph Path(uint32_t n, double w = 1) {
  UndirectedGraph g{n, {}};
  for (uint32_t i = 0; i + 1 < n; ++i) g.edges.push_back({i, i + 1, w});
  return g;
}
UndirectedGraph Cycle(uint32_t n) {
  UndirectedGraph g = Path(n);
  g.edges.push_back({n - 1, 0, 1});
  return g;
}
UndirectedGraph Complete(uint32_t n) {
  UndirectedGraph g{n, {}};
  for (uint32_t i = 0; i < n; ++i)
    for (uint32_t j = i + 1; j < n; ++j) g.edges.push_back({i, j, 1});
  return g;
}
UndirectedGraph Star(uint32_t leaves) {
  UndirectedGraph g{leaves + 1, {}};
  for (uint32_t i = 1; i <= leaves; ++i) g.edges.push_back({0, i, 1});
  return g;
}

TEST(GraphAnalysis, PathLambda2) {
  for (uint32_t n : {2u, 3u, 5u, 10u, 40u}) {
    const GraphMetrics m = AnalyseGraph(Path(n));
    EXPECT_NEAR(m.lambda2, 2 * (1 - std::cos(std::numbers::pi / n)), 1e-9) << n;
    EXPECT_EQ(m.components, 1u);
    EXPECT_EQ(m.bridges.size(), n - 1);              // every edge of a path is a bridge
    EXPECT_EQ(m.articulation_points.size(), n - 2);  // every inner vertex
  }
}

TEST(GraphAnalysis, CycleLambda2NoBridges) {
  for (uint32_t n : {3u, 4u, 7u, 30u}) {
    const GraphMetrics m = AnalyseGraph(Cycle(n));
    EXPECT_NEAR(m.lambda2, 2 * (1 - std::cos(2 * std::numbers::pi / n)), 1e-9) << n;
    EXPECT_TRUE(m.bridges.empty());
    EXPECT_TRUE(m.articulation_points.empty());
  }
}

TEST(GraphAnalysis, CompleteLambda2IsN) {
  for (uint32_t n : {2u, 3u, 6u, 20u}) {
    const GraphMetrics m = AnalyseGraph(Complete(n));
    EXPECT_NEAR(m.lambda2, n, 1e-9) << n;
    EXPECT_EQ(m.links, n * (n - 1) / 2);
  }
}

TEST(GraphAnalysis, StarLambda2IsOne) {
  for (uint32_t leaves : {2u, 3u, 9u}) {
    const GraphMetrics m = AnalyseGraph(Star(leaves));
    EXPECT_NEAR(m.lambda2, 1, 1e-9) << leaves;
    EXPECT_EQ(m.bridges.size(), leaves);
    ASSERT_EQ(m.articulation_points.size(), 1u);
    EXPECT_EQ(m.articulation_points[0], 0u);
  }
}

TEST(GraphAnalysis, WeightedByHand) {
  // Path 0 -w1- 1 -w2- 2: L = [[w1,-w1,0],[-w1,w1+w2,-w2],[0,-w2,w2]];
  // characteristic polynomial x (x^2 - 2(w1+w2) x + 3 w1 w2), so
  // lambda2 = (w1 + w2) - sqrt(w1^2 - w1 w2 + w2^2).
  const double w1 = 0.5, w2 = 0.9;
  UndirectedGraph g{3, {{0, 1, w1}, {1, 2, w2}}};
  const GraphMetrics m = AnalyseGraph(g);
  EXPECT_NEAR(m.lambda2_weighted, (w1 + w2) - std::sqrt(w1 * w1 - w1 * w2 + w2 * w2), 1e-12);
  EXPECT_NEAR(m.lambda2, 1, 1e-12);  // unweighted P_3: 2(1 - cos(pi/3)) = 1
  // A uniform weight scales the spectrum.
  const GraphMetrics c = AnalyseGraph(Path(6, 0.25));
  EXPECT_NEAR(c.lambda2_weighted, 0.25 * c.lambda2, 1e-12);
}

TEST(GraphAnalysis, TwoTrianglesJoinedByAnEdge) {
  // 0-1-2 triangle, 3-4-5 triangle, bridge 2-3; cut vertices 2 and 3.
  UndirectedGraph g{6,
                    {{0, 1, 1}, {1, 2, 1}, {0, 2, 1}, {3, 4, 1}, {4, 5, 1}, {3, 5, 1}, {3, 2, 1}}};
  const GraphMetrics m = AnalyseGraph(g);
  ASSERT_EQ(m.bridges.size(), 1u);
  EXPECT_EQ(m.bridges[0].a, 2u);
  EXPECT_EQ(m.bridges[0].b, 3u);
  EXPECT_EQ(m.articulation_points, (std::vector<uint32_t>{2, 3}));
  EXPECT_EQ(m.components, 1u);
  EXPECT_GT(m.lambda2, 0);
}

TEST(GraphAnalysis, Tree) {
  // 0 - 1, 0 - 2, 2 - 3, 2 - 4: every edge a bridge, cut vertices 0 and 2.
  UndirectedGraph g{5, {{0, 1, 1}, {0, 2, 1}, {2, 3, 1}, {2, 4, 1}}};
  const GraphMetrics m = AnalyseGraph(g);
  EXPECT_EQ(m.bridges.size(), 4u);
  EXPECT_EQ(m.articulation_points, (std::vector<uint32_t>{0, 2}));
}

TEST(GraphAnalysis, DisconnectedHasZeroLambda2) {
  // A triangle, an edge and an isolated vertex.
  UndirectedGraph g{6, {{0, 1, 1}, {1, 2, 1}, {0, 2, 1}, {3, 4, 0.5}}};
  const GraphMetrics m = AnalyseGraph(g);
  EXPECT_EQ(m.components, 3u);
  EXPECT_EQ(m.largest_component, 3u);
  EXPECT_EQ(m.lambda2, 0);
  EXPECT_EQ(m.lambda2_weighted, 0);
  ASSERT_EQ(m.bridges.size(), 1u);
  EXPECT_EQ(m.bridges[0].a, 3u);
  EXPECT_TRUE(m.articulation_points.empty());
  EXPECT_EQ(m.component_of, (std::vector<uint32_t>{0, 0, 0, 1, 1, 2}));
}

TEST(GraphAnalysis, AboveTheEigenLimitLambda2IsNotComputed) {
  const GraphMetrics m = AnalyseGraph(Cycle(10), 9);
  EXPECT_TRUE(std::isnan(m.lambda2));
  EXPECT_TRUE(std::isnan(m.lambda2_weighted));
  EXPECT_EQ(m.components, 1u);
  // Disconnected graphs need no solve at any size.
  UndirectedGraph d{20, {}};
  EXPECT_EQ(AnalyseGraph(d, 9).lambda2, 0);
}

TEST(GraphAnalysis, BadEdgesAreRejected) {
  EXPECT_THROW(AnalyseGraph(UndirectedGraph{2, {{0, 2, 1}}}), std::invalid_argument);
  EXPECT_THROW(AnalyseGraph(UndirectedGraph{2, {{1, 1, 1}}}), std::invalid_argument);
  EXPECT_THROW(AnalyseGraph(UndirectedGraph{2, {{0, 1, 0}}}), std::invalid_argument);
  EXPECT_THROW(AnalyseGraph(UndirectedGraph{2, {{0, 1, 1}, {1, 0, 1}}}), std::invalid_argument);
}

}  // namespace
}  // namespace swarmnet
