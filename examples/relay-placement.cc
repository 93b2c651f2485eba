// relay-placement: aerial relay placement by deterministic annealing,
// compared with a k-means++ baseline and an exhaustive grid search on
// random small instances (issue #15; docs/models/relay-placement.md).
//
//   relay-placement --instances=100 --seed=1
//
// Each instance: 3 to 8 ground vehicles in 1 to 3 groups (group centres
// uniform in a --area square, members within --spread of their centre).
// The exhaustive search finds the least AV count K* <= 3 on a --grid-step
// grid and, among those placements, the one of least distortion; instances
// whose optimum needs more than 3 AVs are counted and left out. Output: one
// markdown table row per method. All numbers are deterministic (no wall
// times: compare costs with the iteration counts, or under callgrind).
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "swarmnet/control/relay-placement.h"
#include "swarmnet/core/command-line.h"
#include "swarmnet/core/random.h"

using namespace swarmnet;

namespace {

struct Tally {
  int feasible = 0, optimal_count = 0, fewer = 0, more = 0;
  int matched = 0;  // instances with K = K*, where positions are compared
  double distance_sum = 0, distance_max = 0;
  double gap_sum = 0;  // distortion minus the grid optimum's, when K = K*
  double extra_sum = 0;
  long long iterations = 0;
};

void Add(Tally& t, const RelayPlacement& r, const RelayPlacement& ex) {
  t.iterations += r.iterations;
  if (!r.constraints_hold) return;
  ++t.feasible;
  const auto k = static_cast<int>(r.avs.size());
  const auto kx = static_cast<int>(ex.avs.size());
  t.extra_sum += k - kx;
  if (k < kx) ++t.fewer;
  if (k > kx) ++t.more;
  if (k != kx) return;
  ++t.optimal_count;
  ++t.matched;
  const double d = MatchedDistance(r.avs, ex.avs);
  t.distance_sum += d;
  t.distance_max = std::max(t.distance_max, d);
  t.gap_sum += r.distortion - ex.distortion;
}

void Row(const char* name, const Tally& t, int n) {
  auto pct = [n](int v) { return 100.0 * v / n; };
  std::printf("| %s | %d (%.0f %%) | %d (%.0f %%) | %d | %d | %.2f | %.2f | %.2f | %.2f | %.0f |\n",
              name, t.feasible, pct(t.feasible), t.optimal_count, pct(t.optimal_count), t.fewer,
              t.more, t.feasible ? t.extra_sum / t.feasible : 0.0,
              t.matched ? t.distance_sum / t.matched : 0.0, t.distance_max,
              t.matched ? t.gap_sum / t.matched : 0.0, static_cast<double>(t.iterations) / n);
}

}  // namespace

int main(int argc, char** argv) {
  int64_t instances = 100;
  uint64_t seed = 1;
  double area = 50, spread = 5, r1 = 8, r2 = 20, r_ground = 6, grid_step = 2;
  CommandLine cmd("deterministic annealing vs k-means++ vs exhaustive relay placement");
  cmd.Add("instances", "random instances", instances);
  cmd.Add("seed", "instance generator seed", seed);
  cmd.Add("area", "side of the square of group centres [m]", area);
  cmd.Add("spread", "members within this of their group centre, per axis [m]", spread);
  cmd.Add("r1", "ground-AV range R1 [m]", r1);
  cmd.Add("r2", "AV-AV range R2 [m]", r2);
  cmd.Add("r-ground", "ground-ground range defining clusters [m]", r_ground);
  cmd.Add("grid-step", "exhaustive search grid pitch [m]", grid_step);
  cmd.Parse(argc, argv);
  if (instances < 1 || !(area > 0) || !(spread >= 0) || !(grid_step > 0)) {
    std::fprintf(stderr,
                 "relay-placement: --instances >= 1, --area > 0, --spread >= 0 and "
                 "--grid-step > 0 are required\n");
    return 2;
  }
  const PlacementProblem problem{.r1 = r1, .r2 = r2, .r_ground = r_ground, .max_avs = 8};
  RandomStream rng(seed, 1, "relay-placement-instances");
  Tally da, km;
  int compared = 0, beyond = 0;
  for (int64_t trial = 0; trial < instances; ++trial) {
    const int groups = static_cast<int>(rng.Integer(1, 3));
    const int n = static_cast<int>(rng.Integer(3, 8));
    std::vector<Vec2> centres, ground;
    for (int g = 0; g < groups; ++g)
      centres.push_back({rng.Uniform(0, area), rng.Uniform(0, area)});
    for (int i = 0; i < n; ++i) {
      const Vec2 c = centres[static_cast<size_t>(i % groups)];
      ground.push_back({c.x + rng.Uniform(-spread, spread), c.y + rng.Uniform(-spread, spread)});
    }
    try {
      const RelayPlacement ex =
          PlaceRelaysExhaustive(ground, problem, {.grid_step = grid_step, .max_avs = 3});
      if (!ex.constraints_hold) {
        ++beyond;
        continue;
      }
      ++compared;
      Add(da, PlaceRelays(ground, problem), ex);
      Add(km, PlaceRelaysKMeans(ground, problem, {.seed = seed}), ex);
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "relay-placement: %s\n", e.what());
      return 2;
    }
  }
  std::printf("%lld instances: %d compared, %d need more than 3 AVs on the grid (left out)\n",
              static_cast<long long>(instances), compared, beyond);
  std::printf("R1 = %g m, R2 = %g m, R_ground = %g m, area %g m, spread %g m, grid %g m\n\n", r1,
              r2, r_ground, area, spread, grid_step);
  std::printf(
      "| method | feasible | K = K* | K < K* | K > K* | mean K - K* | mean matched "
      "distance [m] | max matched distance [m] | mean distortion gap [m^2] | "
      "iterations per instance |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  if (compared > 0) {
    Row("deterministic annealing", da, compared);
    Row("k-means++", km, compared);
  }
  return 0;
}
