// Where the command center puts its aerial relays (AVs; issue #15, paper
// Sec. V): from the ground positions it knows, the target positions of at
// most `max_relays` AVs such that every ground vehicle is within `r1` of an
// AV (horizontally; for AnnealingPlanner: some vehicle of its cluster at
// r_ground) and the AVs, with the center as their root, form a connected
// graph with hops no longer than `r2`.
//
// RelayPlanner is the interface the center calls. AnnealingPlanner (the
// default, scenario key relays.planner = "annealing") wraps the
// deterministic-annealing placement of Section V (PlaceRelays,
// relay-placement.h) and uses the fewest AVs it finds; ChainCoverPlanner
// ("chain-cover") is the earlier greedy cover followed by straight chains.
// Both are documented in docs/models/aerial-relays.md and deterministic.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "swarmnet/core/enum-names.h"
#include "swarmnet/core/geometry/vec2.h"

namespace swarmnet {

struct RelayPlanConfig {
  double r1 = 25;  // m, an AV covers a ground vehicle within this horizontal distance
  double r2 = 40;  // m, the longest AV-AV (and AV-center) hop
  size_t max_relays = 3;
  // m, ground vehicles (and the center) within r_ground of each other form
  // one cluster: they already talk, so one member within r1 of an AV covers
  // the cluster. <= 0: every vehicle is its own cluster. AnnealingPlanner
  // only; ChainCoverPlanner covers every vehicle.
  double r_ground = 0;
};

struct RelayPlan {
  std::vector<Vec2> relays;  // target positions, at most max_relays
  // Ground positions the plan leaves uncovered (0 when max_relays sufficed);
  // each planner's comment says what "covered" means for it.
  size_t uncovered = 0;
  // Every relay reaches the center through hops <= r2 (false only when
  // max_relays was too small for the chain to the center).
  bool connected = true;
  bool Complete() const { return uncovered == 0 && connected; }
};

enum class RelayPlannerKind : uint8_t { kAnnealing, kChainCover };
template <>
struct EnumNames<RelayPlannerKind> {
  static constexpr std::array<EnumName<RelayPlannerKind>, 2> kTable{
      {{RelayPlannerKind::kAnnealing, "annealing"},
       {RelayPlannerKind::kChainCover, "chain-cover"}}};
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

// Deterministic annealing (PlaceRelays) with the center as an anchor. The
// clusters are those of the ground vehicles and the center at r_ground (the
// center talks to vehicles within r_ground like they do). The center has
// joined the AVs when an AV is within r2 of it or within r1 of a member of
// its cluster. 1. PlaceRelays on the ground vehicles alone; if that covers
// every cluster and reaches the center, it is the plan. 2. Otherwise the
// better of: that placement with a straight chain of AVs (hops <= r2) from
// the center to its nearest AV, and PlaceRelays on the ground vehicles plus
// the center (so the center's cluster must be covered within r1), chained
// too if still needed. "Better": complete first, then fewer AVs. Chains go
// first in the list, so a truncated plan keeps them. K runs from 1 to
// max_relays; when no K satisfies the constraints, the best placement of at
// most max_relays AVs is returned and RelayPlan::Complete() is false.
// `uncovered` counts the ground vehicles whose cluster has no member within
// r1 of an AV; `connected` says whether the AVs (hops <= r2) reach the center.
class AnnealingPlanner final : public RelayPlanner {
 public:
  RelayPlan Plan(const std::vector<Vec2>& ground, Vec2 center,
                 const RelayPlanConfig& config) const override;
};

}  // namespace swarmnet
