#include "swarmnet/control/relay-planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "swarmnet/control/relay-placement.h"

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

namespace {

// Every relay reachable from the center through hops <= r2, or through a
// relay within r1 of a member of the center's cluster (`anchored`).
bool ReachesCenter(const std::vector<Vec2>& relays, Vec2 center, double r2,
                   const std::vector<bool>& anchored) {
  std::vector<bool> in(relays.size(), false);
  std::vector<size_t> stack;
  for (size_t i = 0; i < relays.size(); ++i) {
    if (anchored[i] || Distance(relays[i], center) <= r2 + 1e-9) {
      in[i] = true;
      stack.push_back(i);
    }
  }
  while (!stack.empty()) {
    const size_t a = stack.back();
    stack.pop_back();
    for (size_t b = 0; b < relays.size(); ++b) {
      if (!in[b] && Distance(relays[a], relays[b]) <= r2 + 1e-9) {
        in[b] = true;
        stack.push_back(b);
      }
    }
  }
  return std::all_of(in.begin(), in.end(), [](bool b) { return b; });
}

}  // namespace

RelayPlan AnnealingPlanner::Plan(const std::vector<Vec2>& ground, Vec2 center,
                                 const RelayPlanConfig& config) const {
  if (!(config.r1 > 0) || !(config.r2 > 0) || !std::isfinite(config.r1) ||
      !std::isfinite(config.r2) || !std::isfinite(config.r_ground)) {
    throw std::invalid_argument(
        "AnnealingPlanner: r1 and r2 must be finite and > 0 m, r_ground finite");
  }
  RelayPlan plan;
  if (ground.empty()) return plan;
  if (config.max_relays == 0) {
    plan.uncovered = ground.size();
    return plan;
  }
  // Clusters of the ground vehicles and the center (the last point): the
  // center talks to the vehicles within r_ground of it like they do.
  std::vector<Vec2> points = ground;
  points.push_back(center);
  std::vector<int> cluster;
  const int clusters = GroundClusters(points, config.r_ground, cluster);
  const int center_cluster = cluster.back();

  // The plan for a list of relays: uncovered vehicles, reach to the center.
  auto evaluate = [&](std::vector<Vec2> relays) {
    std::vector<bool> covered(static_cast<size_t>(clusters), false);
    std::vector<bool> anchored(relays.size(), false);
    for (size_t i = 0; i < points.size(); ++i) {
      for (size_t k = 0; k < relays.size(); ++k) {
        if (Distance(points[i], relays[k]) <= config.r1 + 1e-9) {
          covered[static_cast<size_t>(cluster[i])] = true;
          if (cluster[i] == center_cluster) anchored[k] = true;
        }
      }
    }
    RelayPlan out;
    for (size_t i = 0; i < ground.size(); ++i) {
      out.uncovered += covered[static_cast<size_t>(cluster[i])] ? 0 : 1;
    }
    out.connected = ReachesCenter(relays, center, config.r2, anchored);
    out.relays = std::move(relays);
    return out;
  };
  // A straight chain from the center to its nearest relay, hops <= r2,
  // first in the list; truncated to max_relays.
  auto with_chain = [&](std::vector<Vec2> relays) {
    size_t nearest = 0;
    for (size_t k = 1; k < relays.size(); ++k) {
      if (Distance(relays[k], center) < Distance(relays[nearest], center)) nearest = k;
    }
    const Vec2 to = relays[nearest];
    const auto hops = static_cast<size_t>(std::ceil(Distance(center, to) / config.r2));
    std::vector<Vec2> chain;
    for (size_t h = 1; h < hops; ++h) {
      chain.push_back(center +
                      (to - center) * (static_cast<double>(h) / static_cast<double>(hops)));
    }
    chain.insert(chain.end(), relays.begin(), relays.end());
    if (chain.size() > config.max_relays) chain.resize(config.max_relays);
    return evaluate(std::move(chain));
  };

  PlacementProblem problem;
  problem.r1 = config.r1;
  problem.r2 = config.r2;
  problem.r_ground = config.r_ground;
  problem.min_avs = 1;
  problem.max_avs = static_cast<int>(std::min<size_t>(config.max_relays, 64));
  // 1. The ground vehicles alone: often an AV of the fewest lands within r2
  // of the center (or covers the center's cluster) anyway.
  RelayPlan alone = evaluate(PlaceRelays(ground, problem).avs);
  if (alone.Complete()) return alone;
  // 2. Otherwise two candidates: that placement with a chain to the center,
  // and the placement with the center as a cluster that must be covered
  // (an AV within r1 of it or of its cluster), chained if still needed.
  // The complete one with fewer AVs wins (ties: the anchored one).
  RelayPlan chained = with_chain(alone.relays);
  RelayPlan anchored = evaluate(PlaceRelays(points, problem).avs);
  if (!anchored.connected) anchored = with_chain(anchored.relays);
  auto better = [](const RelayPlan& a, const RelayPlan& b) {  // a strictly better than b
    if (a.Complete() != b.Complete()) return a.Complete();
    if (a.Complete()) return a.relays.size() < b.relays.size();
    if (a.connected != b.connected) return a.connected;
    return a.uncovered < b.uncovered;
  };
  return better(chained, anchored) ? chained : anchored;
}

}  // namespace swarmnet
