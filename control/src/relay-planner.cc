#include "swarmnet/control/relay-planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace swarmnet {

RelayPlan ChainCoverPlanner::Plan(const std::vector<Vec2>& ground, Vec2 center,
                                  const RelayPlanConfig& config) const {
  if (!(config.r1 > 0) || !(config.r2 > 0) || !std::isfinite(config.r1) ||
      !std::isfinite(config.r2)) {
    throw std::invalid_argument("ChainCoverPlanner: r1 and r2 must be finite and > 0 m");
  }
  // 1. Cover.
  std::vector<size_t> order(ground.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return DistanceSquared(ground[a], center) < DistanceSquared(ground[b], center);
  });
  std::vector<Vec2> cover;
  std::vector<bool> covered(ground.size(), false);
  for (size_t i : order) {
    if (covered[i]) continue;
    Vec2 sum{0, 0};
    int count = 0;
    for (size_t j : order) {
      if (!covered[j] && Distance(ground[i], ground[j]) <= config.r1) {
        sum = sum + ground[j];
        ++count;
      }
    }
    const Vec2 c = sum * (1.0 / count);
    cover.push_back(c);
    for (size_t j = 0; j < ground.size(); ++j) {
      if (Distance(ground[j], c) <= config.r1) covered[j] = true;
    }
    covered[i] = true;  // the centroid is within r1 of i (all averaged points are)
  }
  // 2. Connect, Prim's order from the center; chain AVs go before the AV
  // they lead to.
  std::vector<Vec2> tree{center};  // positions already connected (center first)
  std::vector<bool> done(cover.size(), false);
  std::vector<Vec2> relays;
  for (size_t added = 0; added < cover.size(); ++added) {
    double best = std::numeric_limits<double>::infinity();
    size_t bi = 0, bt = 0;
    for (size_t i = 0; i < cover.size(); ++i) {
      if (done[i]) continue;
      for (size_t t = 0; t < tree.size(); ++t) {
        const double d = Distance(cover[i], tree[t]);
        if (d < best) {
          best = d;
          bi = i;
          bt = t;
        }
      }
    }
    done[bi] = true;
    const Vec2 from = tree[bt], to = cover[bi];
    const auto hops = static_cast<size_t>(std::ceil(best / config.r2));
    for (size_t h = 1; h < hops; ++h) {
      const Vec2 p = from + (to - from) * (static_cast<double>(h) / static_cast<double>(hops));
      relays.push_back(p);
      tree.push_back(p);
    }
    relays.push_back(to);
    tree.push_back(to);
  }
  RelayPlan plan;
  // A prefix of the tree order is still connected to the center.
  if (relays.size() > config.max_relays) relays.resize(config.max_relays);
  plan.relays = relays;
  for (const Vec2& g : ground) {
    const bool ok = std::any_of(relays.begin(), relays.end(),
                                [&](Vec2 r) { return Distance(g, r) <= config.r1; });
    plan.uncovered += ok ? 0 : 1;
  }
  return plan;
}

}  // namespace swarmnet
