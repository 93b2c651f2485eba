// Where the command center puts its aerial relays (AVs; issue #15, paper
// Sec. V): from the ground positions it knows, the target positions of at
// most `max_relays` AVs such that every ground vehicle is within `r1` of an
// AV (horizontally) and the AVs, with the center as their root, form a
// connected graph with hops no longer than `r2`.
//
// RelayPlanner is the interface the center calls; the deterministic-
// annealing placement of Section V is meant to implement it.
// ChainCoverPlanner is the interim planner: a greedy cover followed by
// straight chains, documented in docs/models/aerial-relays.md. It is
// deterministic and makes no claim to use the fewest AVs.
#pragma once

#include <cstddef>
#include <vector>

#include "swarmnet/core/geometry/vec2.h"

namespace swarmnet {

struct RelayPlanConfig {
  double r1 = 25;  // m, an AV covers a ground vehicle within this horizontal distance
  double r2 = 40;  // m, the longest AV-AV (and AV-center) hop
  size_t max_relays = 3;
};

struct RelayPlan {
  std::vector<Vec2> relays;  // target positions, at most max_relays
  // Ground positions no AV of the plan covers (0 when max_relays sufficed).
  size_t uncovered = 0;
};

class RelayPlanner {
 public:
  virtual ~RelayPlanner() = default;
  // `ground`: positions of the vehicles to cover; `center`: the command
  // center, the root the AVs must connect to. Must be deterministic.
  virtual RelayPlan Plan(const std::vector<Vec2>& ground, Vec2 center,
                         const RelayPlanConfig& config) const = 0;
};

// Interim planner. 1. Cover: the ground positions in order of distance from
// the center (ties by index); each one not within r1 of an AV yet gets an
// AV at the centroid of the uncovered positions within r1 of it (at most
// r1 from it, so it is covered). 2. Connect: grow a tree from the center
// (Prim's order: the closest unconnected AV to the tree next); a hop longer
// than r2 gets evenly spaced AVs inserted on the straight segment. 3. The
// first max_relays positions are kept, chain AVs before the cover AV they
// lead to, so a truncated plan is a connected prefix that covers fewer
// vehicles (RelayPlan::uncovered says how many).
class ChainCoverPlanner final : public RelayPlanner {
 public:
  RelayPlan Plan(const std::vector<Vec2>& ground, Vec2 center,
                 const RelayPlanConfig& config) const override;
};

}  // namespace swarmnet
