#include "swarmnet/core/geometry/spatial-grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "swarmnet/core/random.h"

namespace swarmnet {
namespace {

// Every point within r is visited; what is visited lies in the touched cells.
TEST(SpatialGrid, CandidatesCoverEveryPointWithinRadius) {
  RandomStream rng(1, 1, "grid");
  SpatialGrid grid(25.0);
  std::vector<Vec2> pts;
  for (uint32_t i = 0; i < 500; ++i) {
    pts.push_back({rng.Uniform(-300, 300), rng.Uniform(-300, 300)});
    grid.Update(i, pts.back());
  }
  for (int q = 0; q < 200; ++q) {
    const Vec2 p{rng.Uniform(-300, 300), rng.Uniform(-300, 300)};
    const double r = rng.Uniform(1, 60);
    std::set<uint32_t> seen;
    grid.VisitCandidates(p, r, [&](uint32_t id) { EXPECT_TRUE(seen.insert(id).second); });
    size_t within = 0;
    for (uint32_t i = 0; i < pts.size(); ++i) {
      if (Distance(pts[i], p) <= r) {
        ++within;
        EXPECT_TRUE(seen.count(i)) << "missed point " << i;
      }
    }
    EXPECT_LE(seen.size(), 500u);
    EXPECT_GE(seen.size(), within);
  }
}

TEST(SpatialGrid, MovesRemovesAndRebins) {
  SpatialGrid grid(10.0);
  grid.Update(0, {1, 1});
  grid.Update(1, {100, 100});
  EXPECT_EQ(grid.Size(), 2u);
  std::vector<uint32_t> got;
  grid.VisitCandidates({0, 0}, 5, [&](uint32_t id) { got.push_back(id); });
  EXPECT_EQ(got, std::vector<uint32_t>{0});
  grid.Update(1, {2, 2});  // moved into the same cell
  got.clear();
  grid.VisitCandidates({0, 0}, 5, [&](uint32_t id) { got.push_back(id); });
  std::sort(got.begin(), got.end());
  EXPECT_EQ(got, (std::vector<uint32_t>{0, 1}));
  grid.Remove(0);
  EXPECT_EQ(grid.Size(), 1u);
  grid.SetCellSize(1000);
  got.clear();
  grid.VisitCandidates({500, 500}, 1, [&](uint32_t id) { got.push_back(id); });
  EXPECT_EQ(got, std::vector<uint32_t>{1});  // same cell after re-binning
}

// VisitStored hands out the position each point was last stored at, through
// moves within a cell, across cells and removals, in insertion order.
TEST(SpatialGrid, VisitStoredGivesTheLastStoredPositions) {
  SpatialGrid grid(10.0);
  grid.Update(0, {1, 1});
  grid.Update(1, {2, 2});
  grid.Update(2, {3, 3});
  grid.Update(1, {4, 5});   // same cell
  grid.Update(0, {15, 1});  // next cell
  grid.Update(0, {5, 5});   // back: now after 1 and 2 in the cell
  grid.Remove(2);
  std::vector<std::pair<uint32_t, Vec2>> got;
  grid.VisitStored({5, 5}, 4, [&](uint32_t id, Vec2 p) { got.emplace_back(id, p); });
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].first, 1u);
  EXPECT_EQ(got[0].second, (Vec2{4, 5}));
  EXPECT_EQ(got[1].first, 0u);
  EXPECT_EQ(got[1].second, (Vec2{5, 5}));
}

}  // namespace
}  // namespace swarmnet
