#include "swarmnet/control/knowledge.h"

#include <cmath>

namespace swarmnet {

KnowledgeBase::KnowledgeBase(uint32_t self, KnowledgeConfig config)
    : self_(self), config_(config) {}

void KnowledgeBase::SetOwnPosition(Vec2 p, Time now) {
  items_[KeyOf(KnowledgeKind::kVehicle, self_)] = KnowledgeItem::Vehicle(self_, p, now);
}

std::optional<Vec2> KnowledgeBase::OwnPosition() const {
  const KnowledgeItem* own = Find(KnowledgeKind::kVehicle, self_);
  if (!own) return std::nullopt;
  return own->position;
}

bool KnowledgeBase::Update(const KnowledgeItem& item) {
  if (item.kind == KnowledgeKind::kVehicle && item.subject == self_) return false;
  const Key key = KeyOf(item.kind, item.subject);
  auto it = items_.find(key);
  if (it == items_.end()) {
    items_.emplace(key, item);
    return true;
  }
  KnowledgeItem& old = it->second;
  bool newer = item.observed > old.observed;
  if (item.kind == KnowledgeKind::kTarget) {
    newer = item.version > old.version || (item.version == old.version && newer);
  }
  if (!newer) return false;
  old = item;
  return true;
}

int KnowledgeBase::Merge(std::span<const KnowledgeItem> items) {
  int stored = 0;
  for (const KnowledgeItem& i : items) stored += Update(i) ? 1 : 0;
  return stored;
}

KnowledgeItem ObstacleItem(const Obstacle& obstacle, int id, Time when) {
  KnowledgeItem item = KnowledgeItem::Obstacle(static_cast<uint32_t>(id), {}, 0, when);
  if (obstacle.IsCircle()) {
    item.position = obstacle.Center();
    item.radius = obstacle.Radius();
  } else {
    // Bounding circle about the box centre: a conservative summary; the
    // controller resolves the exact polygon by id.
    item.position = obstacle.Bounds().Center();
    for (Vec2 v : obstacle.Vertices()) {
      item.radius = std::max(item.radius, Distance(v, item.position));
    }
  }
  return item;
}

void KnowledgeBase::ObserveSensed(const SensedSet& sensed, const ObstacleSet& obstacles) {
  for (const SensedVehicle& v : sensed.vehicles) {
    Update(KnowledgeItem::Vehicle(v.id, v.position, sensed.when));
  }
  for (int id : sensed.obstacles) Update(ObstacleItem(obstacles[id], id, sensed.when));
  for (const SensedThreat& m : sensed.threats) {
    Update(KnowledgeItem::Threat(m.id, m.position, sensed.when));
  }
}

bool KnowledgeBase::SetTarget(const Target& target, uint32_t version, Time issued) {
  return Update(KnowledgeItem::Target(target.center, target.radius, version, issued));
}

int KnowledgeBase::Expire(Time now) {
  int dropped = 0;
  for (auto it = items_.begin(); it != items_.end();) {
    const KnowledgeItem& i = it->second;
    bool stale = false;
    if (i.kind == KnowledgeKind::kVehicle && i.subject != self_) {
      stale = now - i.observed > config_.vehicle_max_age;
    } else if (i.kind == KnowledgeKind::kThreat) {
      stale = now - i.observed > config_.threat_max_age;
    }
    if (stale) {
      it = items_.erase(it);
      ++dropped;
    } else {
      ++it;
    }
  }
  return dropped;
}

const KnowledgeItem* KnowledgeBase::Find(KnowledgeKind kind, uint32_t subject) const {
  auto it = items_.find(KeyOf(kind, subject));
  return it == items_.end() ? nullptr : &it->second;
}

std::optional<Target> KnowledgeBase::GetTarget() const {
  const KnowledgeItem* t = Find(KnowledgeKind::kTarget, 0);
  if (!t) return std::nullopt;
  return Target{t->position, t->radius};
}

uint32_t KnowledgeBase::TargetVersion() const {
  const KnowledgeItem* t = Find(KnowledgeKind::kTarget, 0);
  return t ? t->version : 0;
}

std::vector<KnowledgeItem> KnowledgeBase::Items() const {
  std::vector<KnowledgeItem> out;
  out.reserve(items_.size());
  for (const auto& [key, item] : items_) out.push_back(item);
  return out;
}

void KnowledgeBase::FillFieldInput(const ObstacleSet& obstacles, FieldInputStorage* out) const {
  out->Clear();
  out->target = GetTarget();
  for (const auto& [key, i] : items_) {
    switch (i.kind) {
      case KnowledgeKind::kVehicle:
        if (i.subject != self_) out->neighbours.push_back(i.position);
        break;
      case KnowledgeKind::kObstacle:
        if (i.subject < static_cast<uint32_t>(obstacles.size())) {
          out->obstacles.push_back(&obstacles[static_cast<int>(i.subject)]);
        }
        break;
      case KnowledgeKind::kThreat:
        out->threats.push_back(i.position);
        break;
      case KnowledgeKind::kTarget:
        break;
    }
  }
}

}  // namespace swarmnet
