// A vehicle's knowledge base for the paper's Algorithm 2: what it has sensed
// itself (line 5), the target it was told about (line 6), and what it merged
// from its neighbours' broadcasts (line 7).
//
// Merge rules (docs/models/controller.md):
//  - One item per (kind, subject). An incoming item replaces the stored one
//    only if it was observed strictly later (ties keep the stored item, so a
//    merge is idempotent and the result does not depend on arrival order).
//  - The target: a higher version wins whatever the timestamps (the server's
//    update is authoritative, Sec. II); the same version with a later
//    timestamp refreshes the stamp.
//  - Items about the vehicle itself from others are ignored: its own
//    position is set by SetOwnPosition only.
//  - Expiry: vehicle and threat items older than their max age are dropped
//    (they move, so an old position misleads the controller). Obstacles are
//    static (Sec. II) and never expire; nor do the target and the own item.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "swarmnet/control/knowledge-item.h"
#include "swarmnet/control/potential-field.h"
#include "swarmnet/control/target.h"
#include "swarmnet/control/world.h"
#include "swarmnet/core/geometry/obstacle-set.h"
#include "swarmnet/core/time.h"

namespace swarmnet {

struct KnowledgeConfig {
  Time vehicle_max_age = Seconds(3);  // three 1 s slots
  Time threat_max_age = Seconds(3);
};

class KnowledgeBase {
 public:
  explicit KnowledgeBase(uint32_t self, KnowledgeConfig config = {});

  uint32_t Self() const { return self_; }
  const KnowledgeConfig& Config() const { return config_; }

  void SetOwnPosition(Vec2 p, Time now);
  std::optional<Vec2> OwnPosition() const;

  // Merges one item by the rules above; true when it was stored.
  bool Update(const KnowledgeItem& item);
  // Merges many; returns how many were stored.
  int Merge(std::span<const KnowledgeItem> items);
  // Line 5: a local detection. Obstacle items take their centre and radius
  // from the world's obstacle set (ids are its ids).
  void ObserveSensed(const SensedSet& sensed, const ObstacleSet& obstacles);
  // Line 6: the server's notification.
  bool SetTarget(const Target& target, uint32_t version, Time issued);

  // Drops the stale vehicle and threat items; returns how many.
  int Expire(Time now);

  const KnowledgeItem* Find(KnowledgeKind kind, uint32_t subject) const;
  std::optional<Target> GetTarget() const;
  uint32_t TargetVersion() const;  // 0: no target known
  int size() const { return static_cast<int>(items_.size()); }
  // All items, ordered by (kind, subject): what a broadcast carries.
  std::vector<KnowledgeItem> Items() const;

  // The controller's view: target, other vehicles, obstacles (resolved by id
  // in the world's geometry; unknown ids are skipped), threats. Pointers stay
  // valid while `obstacles` lives and is not added to.
  void FillFieldInput(const ObstacleSet& obstacles, FieldInputStorage* out) const;

 private:
  using Key = std::pair<uint8_t, uint32_t>;
  static Key KeyOf(KnowledgeKind kind, uint32_t subject) {
    return {static_cast<uint8_t>(kind), subject};
  }

  uint32_t self_;
  KnowledgeConfig config_;
  std::map<Key, KnowledgeItem> items_;
};

// The obstacle item for world obstacle `id` observed at `when`.
KnowledgeItem ObstacleItem(const Obstacle& obstacle, int id, Time when);

}  // namespace swarmnet
