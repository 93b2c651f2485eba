// Per-snapshot cost of the connectivity analysis (AnalyseGraph) on a
// synthetic random geometric graph: N nodes uniform in a square sized for a
// mean degree of about 8, links within a fixed range, weights in (0.9, 1].
// "full" (the graph made connected) includes the two dense lambda2 solves
// (O(N^3)); "no_eigen" is
// components, bridges and articulation points only (lambda2 above
// connectivity.max_eigen_nodes). docs/PERFORMANCE.md quotes the figures.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <random>

#include "swarmnet/experiment/connectivity/graph-analysis.h"

namespace {

swarmnet::UndirectedGraph Geometric(uint32_t n) {
  std::mt19937_64 rng(42);
  const double range = 1.0, mean_degree = 8;
  // n * pi r^2 / side^2 = mean degree
  const double side = std::sqrt(n * M_PI * range * range / mean_degree);
  std::uniform_real_distribution<double> u(0, side), w(0.9, 1.0);
  std::vector<double> x(n), y(n);
  for (uint32_t i = 0; i < n; ++i) x[i] = u(rng), y[i] = u(rng);
  swarmnet::UndirectedGraph g{n, {}};
  for (uint32_t i = 0; i < n; ++i)
    for (uint32_t j = i + 1; j < n; ++j)
      if (std::hypot(x[i] - x[j], y[i] - y[j]) <= range) g.edges.push_back({i, j, w(rng)});
  return g;
}

// The same graph made connected (an edge from each further component's
// first vertex to vertex 0), so that lambda2 is solved for.
swarmnet::UndirectedGraph Connected(uint32_t n) {
  swarmnet::UndirectedGraph g = Geometric(n);
  const swarmnet::GraphMetrics m = swarmnet::AnalyseGraph(g, 1);
  std::vector<bool> seen(m.components, false);
  seen[m.component_of[0]] = true;
  for (uint32_t v = 0; v < n; ++v) {
    if (!seen[m.component_of[v]]) {
      seen[m.component_of[v]] = true;
      g.edges.push_back({0, v, 0.95});
    }
  }
  return g;
}

void BM_AnalyseFull(benchmark::State& state) {
  const auto g = Connected(static_cast<uint32_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(swarmnet::AnalyseGraph(g, 1u << 20));
  state.counters["links"] = static_cast<double>(g.edges.size());
}

void BM_AnalyseNoEigen(benchmark::State& state) {
  const auto g = Geometric(static_cast<uint32_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(swarmnet::AnalyseGraph(g, 1));
  state.counters["links"] = static_cast<double>(g.edges.size());
}

}  // namespace

BENCHMARK(BM_AnalyseFull)->Arg(40)->Arg(400)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AnalyseNoEigen)
    ->Arg(40)
    ->Arg(400)
    ->Arg(1000)
    ->Arg(10000)
    ->Unit(benchmark::kMillisecond);
