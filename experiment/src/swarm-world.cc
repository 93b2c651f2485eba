// The parametric swarm world (docs/models/swarm-scenario.md). The paper's
// Fig. 2 setting -- 4 vehicles, 9 obstacles and the threats in a 40 m square,
// three flows -- grown at constant density: N vehicles in a square of side
// sqrt(N * area_per_vehicle), in groups of 4 that start in the paper's
// pattern, each in its own cell of a grid over the area, with obstacles and
// threats drawn uniformly over the whole area from keyed random streams of
// run.seed, and one target and one command center as in the paper.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "swarmnet/core/random.h"
#include "swarmnet/experiment/swarm-scenario.h"

namespace swarmnet {
namespace {

constexpr uint32_t kGroupSize = 4;
constexpr double kPaperSide = 40;  // m, the paper's area for one group
// The paper's start pattern (PaperScenario) and obstacle radii, cycled.
constexpr Vec2 kStarts[kGroupSize] = {{2, 18}, {3, 2}, {5, 3}, {16, 2}};
constexpr double kRadii[] = {3, 3, 3, 2, 2, 1.5, 2, 1.5, 1.5};
constexpr double kMaxRadius = 3;
// Free space kept around generated things [m]: between obstacles (a vehicle
// fits through), around starts and the server, beyond the target disc.
constexpr double kGap = 1;
constexpr int kTries = 1000;  // draws per obstacle or threat before it is left out

// Points binned in square cells, for "is anything within r of p".
class PointGrid {
 public:
  explicit PointGrid(double cell) : cell_(cell) {}
  void Add(Vec2 p, double r) { cells_[Key(Cell(p.x), Cell(p.y))].push_back({p, r}); }
  // Any stored (q, rq) with |p - q| < r + rq; stored radii are <= max_r.
  bool AnyWithin(Vec2 p, double r, double max_r) const {
    const double reach = r + max_r;
    for (int64_t cx = Cell(p.x - reach); cx <= Cell(p.x + reach); ++cx) {
      for (int64_t cy = Cell(p.y - reach); cy <= Cell(p.y + reach); ++cy) {
        const auto it = cells_.find(Key(cx, cy));
        if (it == cells_.end()) continue;
        for (const auto& [q, rq] : it->second) {
          const double dx = p.x - q.x, dy = p.y - q.y, d = r + rq;
          if (dx * dx + dy * dy < d * d) return true;
        }
      }
    }
    return false;
  }

 private:
  struct Item {
    Vec2 p;
    double r;
  };
  int64_t Cell(double v) const { return static_cast<int64_t>(std::floor(v / cell_)); }
  static uint64_t Key(int64_t x, int64_t y) {
    return (static_cast<uint64_t>(x) << 32) ^ static_cast<uint64_t>(y & 0xffffffff);
  }
  double cell_;
  std::unordered_map<uint64_t, std::vector<Item>> cells_;
};

void Check(bool ok, const std::string& key, const std::string& allowed) {
  if (!ok) throw std::invalid_argument(key + ": allowed: " + allowed);
}

}  // namespace

void ValidateSwarmLayout(const SwarmLayoutSpec& w) {
  Check(w.vehicles <= 100000, "swarm.vehicles", "0 (off) or 1..100000");
  Check(std::isfinite(w.area_per_vehicle) && w.area_per_vehicle >= 100 && w.area_per_vehicle <= 1e6,
        "swarm.area_per_vehicle", "a number in 100..1e6 [m^2]");
  Check(std::isfinite(w.obstacles_per_group) && w.obstacles_per_group >= 0 &&
            w.obstacles_per_group <= 20,
        "swarm.obstacles_per_group", "a number in 0..20");
  Check(std::isfinite(w.threats_per_group) && w.threats_per_group >= 0 && w.threats_per_group <= 20,
        "swarm.threats_per_group", "a number in 0..20");
  Check(w.flows_per_group <= 3, "swarm.flows_per_group", "an integer in 0..3");
  Check(std::isfinite(w.flow_rate_bps) && w.flow_rate_bps > 0 && w.flow_rate_bps <= 11e6,
        "swarm.flow_rate_bps", "a number > 0 and <= 11e6 [bit/s]");
}

void GenerateSwarmWorld(SwarmScenario& s) {
  const SwarmLayoutSpec& w = s.swarm;
  if (w.vehicles == 0) return;
  ValidateSwarmLayout(w);

  const uint32_t n = w.vehicles;
  const uint32_t groups = (n + kGroupSize - 1) / kGroupSize;
  const double side = std::sqrt(n * w.area_per_vehicle);
  const double scale_n = std::sqrt(n / static_cast<double>(kGroupSize));  // side / 40 at 400 m^2
  s.area = Rect{{0, 0}, {side, side}};
  s.server = {2, 2};
  // The paper's target (30, 30) radius 3 in the 40 m square, at the same
  // place relative to the area and with a disc that grows with the area.
  s.target = {{0.75 * side, 0.75 * side}, 3 * scale_n * std::sqrt(w.area_per_vehicle / 400)};
  s.target_changes.clear();

  // Groups: one per cell of a k x k grid from the origin; the paper's
  // pattern, shrunk when a cell is narrower than 40 m.
  const uint32_t k = static_cast<uint32_t>(std::ceil(std::sqrt(static_cast<double>(groups))));
  const double cell = side / k;
  const double shrink = std::min(1.0, cell / kPaperSide);
  s.vehicles.clear();
  s.vehicles.reserve(n);
  PointGrid starts(8);
  for (uint32_t v = 0; v < n; ++v) {
    // Row by row, every other row right to left: groups g and g + 1 are
    // always in neighbouring cells.
    const uint32_t g = v / kGroupSize, row = g / k;
    const uint32_t col = row % 2 == 0 ? g % k : k - 1 - g % k;
    const Vec2 origin{col * cell, row * cell};
    const Vec2 p{origin.x + kStarts[v % kGroupSize].x * shrink,
                 origin.y + kStarts[v % kGroupSize].y * shrink};
    s.vehicles.push_back(p);
    starts.Add(p, 0);
  }
  starts.Add(s.server, 0);

  // Obstacles: uniform over the area, kept kGap apart from each other, from
  // the starts and the server, and outside the target disc.
  const auto count = [&](double per_group) {
    return static_cast<uint32_t>(std::llround(per_group * n / kGroupSize));
  };
  s.obstacles.clear();
  RandomStream ro(s.seed, 0, "swarm.obstacles");
  PointGrid placed(8);
  const uint32_t n_obstacles = count(w.obstacles_per_group);
  s.obstacles.reserve(n_obstacles);
  for (uint32_t i = 0; i < n_obstacles; ++i) {
    const double r = std::min(kRadii[i % std::size(kRadii)], side / 4);
    for (int t = 0; t < kTries; ++t) {
      const Vec2 c{ro.Uniform(r, side - r), ro.Uniform(r, side - r)};
      if (placed.AnyWithin(c, r + kGap, kMaxRadius)) continue;
      if (starts.AnyWithin(c, r + kGap, 0)) continue;
      if (Distance(c, s.target.center) < s.target.radius + r + kGap) continue;
      placed.Add(c, r);
      s.obstacles.push_back({c, r, {}});
      break;
    }
  }

  // Threats circle a centre drawn over the area, on an orbit of radius 2..5
  // that keeps R_d + kGap away from every start (none is seen, or kills, at
  // t = 0); speeds as the paper's: 0.05..0.2 rad/s either way, redrawn every 5 s.
  s.threats.clear();
  RandomStream rt(s.seed, 0, "swarm.threats");
  const uint32_t n_threats = count(w.threats_per_group);
  for (uint32_t i = 0; i < n_threats; ++i) {
    for (int t = 0; t < kTries; ++t) {
      const double radius = rt.Uniform(2, 5);
      const Vec2 c{rt.Uniform(0, side), rt.Uniform(0, side)};
      const double phase = rt.Uniform(0, 2 * std::numbers::pi);
      const double sign = rt.Bernoulli(0.5) ? 1 : -1;
      const double lo = 0.05, hi = rt.Uniform(0.1, 0.2);
      if (starts.AnyWithin(c, radius + s.detection_range + kGap, 0)) continue;
      s.threats.push_back(
          {c, radius, sign * (lo + hi) / 2, phase, sign > 0 ? lo : -hi, sign > 0 ? hi : -lo, 5});
      break;
    }
  }

  // Flows as the paper's, per group (vehicle indices a..a+3): a+0 -> a+3 and
  // a+2 -> a+0 inside the group, a+1 -> vehicle 2 of the next group (of the
  // previous one for the last group, of the group itself when there is one),
  // a neighbouring cell, 512 B each. Flows whose ends would be one vehicle
  // (a last group of 1) are left out.
  s.flows.clear();
  uint32_t id = 1;
  for (uint32_t g = 0; g < groups; ++g) {
    const uint32_t a = g * kGroupSize;
    const uint32_t size = std::min(kGroupSize, n - a);
    const uint32_t other = g + 1 < groups ? g + 1 : (g > 0 ? g - 1 : g);
    const uint32_t next = other * kGroupSize;
    const uint32_t next_size = std::min(kGroupSize, n - next);
    const uint32_t srcs[3] = {a + 0, a + 2 % size, a + 1 % size};
    const uint32_t dsts[3] = {a + 3 % size, a + 0, next + 2 % next_size};
    for (uint32_t f = 0; f < w.flows_per_group; ++f) {
      if (srcs[f] == dsts[f]) continue;
      s.flows.push_back({id++, srcs[f], dsts[f], 512, w.flow_rate_bps, 0.5, -1});
    }
  }
}

SwarmScenario SwarmWorldScenario(uint32_t vehicles, uint64_t seed) {
  SwarmScenario s = PaperScenario(4);
  s.name = "swarm";
  s.exchange = ExchangeMode::kInband;
  s.duration = 100;
  s.seed = seed;
  s.swarm.vehicles = vehicles;
  GenerateSwarmWorld(s);
  return s;
}

}  // namespace swarmnet
