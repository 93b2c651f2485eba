// KnowledgeBase merge rules: freshness, target version, self, expiry, and
// that merging is order-independent (the epidemic exchange of Algorithm 2
// must converge whatever order messages arrive in).
#include "swarmnet/control/knowledge.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "swarmnet/core/random.h"

namespace swarmnet {
namespace {

TEST(KnowledgeBase, NewerObservationWinsTiesKeepStored) {
  KnowledgeBase kb(0);
  EXPECT_TRUE(kb.Update(KnowledgeItem::Vehicle(1, {1, 1}, Seconds(2))));
  EXPECT_FALSE(kb.Update(KnowledgeItem::Vehicle(1, {9, 9}, Seconds(1))));  // older
  EXPECT_FALSE(kb.Update(KnowledgeItem::Vehicle(1, {8, 8}, Seconds(2))));  // tie
  EXPECT_EQ(kb.Find(KnowledgeKind::kVehicle, 1)->position, (Vec2{1, 1}));
  EXPECT_TRUE(kb.Update(KnowledgeItem::Vehicle(1, {2, 2}, Seconds(3))));
  EXPECT_EQ(kb.Find(KnowledgeKind::kVehicle, 1)->position, (Vec2{2, 2}));
  // Different kinds with the same id are different subjects.
  EXPECT_TRUE(kb.Update(KnowledgeItem::Threat(1, {5, 5}, Seconds(1))));
  EXPECT_EQ(kb.size(), 2);
}

TEST(KnowledgeBase, TargetHigherVersionWinsWhateverTheTimestamp) {
  KnowledgeBase kb(0);
  EXPECT_EQ(kb.TargetVersion(), 0u);
  EXPECT_FALSE(kb.GetTarget());
  kb.SetTarget(Target::Point({20, 30}), 1, Seconds(0));
  // A later-stamped copy of the old target must not undo the update.
  EXPECT_TRUE(kb.SetTarget(Target::Point({30, 30}), 2, Seconds(20)));
  EXPECT_FALSE(kb.Update(KnowledgeItem::Target({20, 30}, 0, 1, Seconds(25))));
  EXPECT_EQ(kb.GetTarget()->center, (Vec2{30, 30}));
  EXPECT_EQ(kb.TargetVersion(), 2u);
  // A newer version issued "earlier" (clock skew) still wins.
  EXPECT_TRUE(kb.Update(KnowledgeItem::Target({31, 31}, 0.5, 3, Seconds(5))));
  EXPECT_EQ(kb.GetTarget(), (Target{{31, 31}, 0.5}));
}

TEST(KnowledgeBase, ItemsAboutSelfFromOthersAreIgnored) {
  KnowledgeBase kb(7);
  kb.SetOwnPosition({1, 2}, Seconds(1));
  EXPECT_FALSE(kb.Update(KnowledgeItem::Vehicle(7, {9, 9}, Seconds(5))));
  EXPECT_EQ(kb.OwnPosition(), (Vec2{1, 2}));
  FieldInputStorage f;
  kb.FillFieldInput(ObstacleSet{}, &f);
  EXPECT_TRUE(f.neighbours.empty());
}

TEST(KnowledgeBase, ThreatsHaveTheirOwnMaxAge) {
  KnowledgeBase kb(0, {.vehicle_max_age = Seconds(3), .threat_max_age = Seconds(2)});
  kb.Update(KnowledgeItem::Vehicle(1, {1, 1}, Seconds(0)));
  kb.Update(KnowledgeItem::Threat(0, {3, 3}, Seconds(0)));
  EXPECT_EQ(kb.Expire(Seconds(2)), 0);  // age 2 = max age: kept
  EXPECT_EQ(kb.Expire(Seconds(2) + NanoSeconds(1)), 1);
  EXPECT_FALSE(kb.Find(KnowledgeKind::kThreat, 0));
  EXPECT_TRUE(kb.Find(KnowledgeKind::kVehicle, 1));
}

TEST(KnowledgeBase, ExpiryBoundaryPerItem) {
  KnowledgeBase kb(0, {.vehicle_max_age = Seconds(3), .threat_max_age = Seconds(3)});
  kb.Update(KnowledgeItem::Vehicle(1, {1, 1}, Seconds(0)));
  kb.Update(KnowledgeItem::Vehicle(2, {2, 2}, Seconds(1)));
  kb.Update(KnowledgeItem::Obstacle(0, {4, 4}, 1, Seconds(0)));
  kb.SetTarget(Target::Point({5, 5}), 1, Seconds(0));
  kb.SetOwnPosition({0, 0}, Seconds(0));
  EXPECT_EQ(kb.Expire(Seconds(3)), 0);
  EXPECT_EQ(kb.Expire(Seconds(3) + NanoSeconds(1)), 1);
  EXPECT_FALSE(kb.Find(KnowledgeKind::kVehicle, 1));
  EXPECT_TRUE(kb.Find(KnowledgeKind::kVehicle, 2));
  EXPECT_EQ(kb.Expire(Seconds(1000)), 1);
  // Static obstacles, the target and the own item survive any age.
  EXPECT_TRUE(kb.Find(KnowledgeKind::kObstacle, 0));
  EXPECT_TRUE(kb.GetTarget());
  EXPECT_TRUE(kb.OwnPosition());
  EXPECT_EQ(kb.size(), 3);
}

TEST(KnowledgeBase, MergeIsOrderIndependent) {
  RandomStream rng(3, 1, "knowledge-merge");
  std::vector<KnowledgeItem> items;
  for (int i = 0; i < 300; ++i) {
    const uint32_t id = static_cast<uint32_t>(rng.Integer(0, 9));
    const Time t = Seconds(rng.Integer(0, 20));
    const Vec2 p{rng.Uniform(0, 40), rng.Uniform(0, 40)};
    switch (rng.Integer(0, 2)) {
      case 0:
        items.push_back(KnowledgeItem::Vehicle(id, p, t));
        break;
      case 1:
        items.push_back(KnowledgeItem::Threat(id, p, t));
        break;
      default:
        items.push_back(KnowledgeItem::Target(p, 0, static_cast<uint32_t>(rng.Integer(1, 5)), t));
    }
  }
  // Ties (same subject and stamp, different content) make order matter, so
  // give every duplicate key+stamp the same content: as real observations would.
  for (size_t i = 0; i < items.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      if (items[j].kind == items[i].kind && items[j].subject == items[i].subject &&
          items[j].observed == items[i].observed && items[j].version == items[i].version) {
        items[i] = items[j];
      }
    }
  }
  KnowledgeBase a(100), b(100);
  a.Merge(items);
  std::vector<KnowledgeItem> reversed(items.rbegin(), items.rend());
  b.Merge(reversed);
  EXPECT_EQ(a.Items(), b.Items());
  // Every stored item is the freshest of its subject.
  for (const KnowledgeItem& s : a.Items()) {
    for (const KnowledgeItem& i : items) {
      if (i.kind != s.kind || i.subject != s.subject) continue;
      if (s.kind == KnowledgeKind::kTarget) {
        EXPECT_GE(s.version, i.version);
      } else {
        EXPECT_GE(s.observed, i.observed);
      }
    }
  }
}

TEST(KnowledgeBase, ObserveSensedAndFillFieldInput) {
  World w;
  const uint32_t me = w.AddVehicle([](Time) { return Vec2{20, 20}; });
  w.AddVehicle([](Time) { return Vec2{21, 20}; });
  w.AddObstacle(Obstacle::Circle({20, 22.5}, 1));
  w.AddObstacle(Obstacle::Polygon({{18, 17}, {19, 17}, {19, 18}, {18, 18}}));
  w.AddThreat([](Time) { return Vec2{18, 21}; });
  w.SetTarget(Target::Point({30, 30}));
  KnowledgeBase kb(me);
  kb.SetOwnPosition(w.VehiclePosition(me, Seconds(1)), Seconds(1));
  kb.SetTarget(w.GetTarget(), w.TargetVersion(), Seconds(0));
  kb.ObserveSensed(w.Sense(me, Seconds(1)), w.Obstacles());
  EXPECT_EQ(kb.size(), 6);
  const KnowledgeItem* poly = kb.Find(KnowledgeKind::kObstacle, 1);
  ASSERT_TRUE(poly);
  EXPECT_EQ(poly->position, (Vec2{18.5, 17.5}));
  EXPECT_DOUBLE_EQ(poly->radius, std::sqrt(0.5));
  EXPECT_EQ(kb.Find(KnowledgeKind::kObstacle, 0)->radius, 1);
  FieldInputStorage f;
  kb.FillFieldInput(w.Obstacles(), &f);
  EXPECT_EQ(f.target, Target::Point({30, 30}));
  EXPECT_EQ(f.neighbours, (std::vector<Vec2>{Vec2{21, 20}}));
  ASSERT_EQ(f.obstacles.size(), 2u);
  EXPECT_EQ(f.obstacles[0], &w.Obstacles()[0]);
  EXPECT_EQ(f.threats, (std::vector<Vec2>{Vec2{18, 21}}));
  // An obstacle id the world does not have is skipped.
  kb.Update(KnowledgeItem::Obstacle(99, {1, 1}, 1, Seconds(1)));
  kb.FillFieldInput(w.Obstacles(), &f);
  EXPECT_EQ(f.obstacles.size(), 2u);
}

}  // namespace
}  // namespace swarmnet
