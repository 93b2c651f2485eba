// Relay placement (issue #15): deterministic annealing against instances
// with a known answer, the exhaustive grid reference and the k-means
// baseline; constraint reports re-checked by independent code.
#include "swarmnet/control/relay-placement.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "swarmnet/core/random.h"

namespace swarmnet {
namespace {

// The constraints, written out again without the library's helpers.
bool Covered(const std::vector<Vec2>& ground, double r_ground, const std::vector<Vec2>& avs,
             double r1) {
  // Clusters by repeated relaxation: label = smallest index reachable.
  const size_t n = ground.size();
  std::vector<size_t> label(n);
  for (size_t i = 0; i < n; ++i) label[i] = i;
  for (bool changed = true; changed;) {
    changed = false;
    for (size_t i = 0; i < n; ++i) {
      for (size_t j = 0; j < n; ++j) {
        if (r_ground > 0 && Distance(ground[i], ground[j]) <= r_ground + 1e-9 &&
            label[j] < label[i]) {
          label[i] = label[j];
          changed = true;
        }
      }
    }
  }
  for (size_t c = 0; c < n; ++c) {
    bool has_members = false, covered = false;
    for (size_t i = 0; i < n; ++i) {
      if (label[i] != c) continue;
      has_members = true;
      for (Vec2 y : avs) covered = covered || Distance(ground[i], y) <= r1 + 1e-9;
    }
    if (has_members && !covered) return false;
  }
  return true;
}

bool Connected(const std::vector<Vec2>& avs, double r2) {
  if (avs.empty()) return true;
  std::vector<bool> in(avs.size(), false);
  in[0] = true;
  for (bool changed = true; changed;) {
    changed = false;
    for (size_t i = 0; i < avs.size(); ++i) {
      for (size_t j = 0; j < avs.size(); ++j) {
        if (in[i] && !in[j] && Distance(avs[i], avs[j]) <= r2 + 1e-9) {
          in[j] = true;
          changed = true;
        }
      }
    }
  }
  for (bool b : in) {
    if (!b) return false;
  }
  return true;
}

std::vector<Vec2> RandomInstance(RandomStream& rng, int groups, int vehicles, double area,
                                 double spread) {
  std::vector<Vec2> centres;
  for (int g = 0; g < groups; ++g) centres.push_back({rng.Uniform(0, area), rng.Uniform(0, area)});
  std::vector<Vec2> x;
  for (int i = 0; i < vehicles; ++i) {
    const Vec2 c = centres[static_cast<size_t>(i % groups)];
    x.push_back({c.x + rng.Uniform(-spread, spread), c.y + rng.Uniform(-spread, spread)});
  }
  return x;
}

TEST(RelayPlacement, OneTightGroupNeedsOneAvAtItsCentroid) {
  const std::vector<Vec2> ground{{-5, 0}, {5, 0}, {0, 3}, {0, -3}};
  const PlacementProblem p{.r1 = 8, .r2 = 20, .r_ground = 0};
  const RelayPlacement r = PlaceRelays(ground, p);
  ASSERT_EQ(r.avs.size(), 1u);
  EXPECT_TRUE(r.constraints_hold);
  EXPECT_EQ(r.clusters, 4);  // r_ground = 0: every vehicle is a cluster of its own
  EXPECT_NEAR(r.avs[0].x, 0, 1e-4);
  EXPECT_NEAR(r.avs[0].y, 0, 1e-4);
  EXPECT_EQ(r.association, (std::vector<int>{0, 0, 0, 0}));
}

TEST(RelayPlacement, TwoFarClustersNeedTwoAvsOrOneIfR1CoversBoth) {
  const std::vector<Vec2> ground{{0, 0}, {2, 0}, {0, 2}, {100, 0}, {102, 0}, {100, 2}};
  PlacementProblem p{.r1 = 10, .r2 = 200, .r_ground = 5};
  const RelayPlacement two = PlaceRelays(ground, p);
  EXPECT_EQ(two.clusters, 2);
  ASSERT_EQ(two.avs.size(), 2u);
  EXPECT_TRUE(two.constraints_hold);
  // Each AV sits at its cluster's centroid (the DA's zero-temperature limit).
  const std::vector<Vec2> centroids{{2.0 / 3, 2.0 / 3}, {100 + 2.0 / 3, 2.0 / 3}};
  EXPECT_LT(MatchedDistance(two.avs, centroids), 1e-3);
  EXPECT_EQ(two.splits, 1);  // one split, at T_c = 2 lambda_max ~ 2 * 50^2 m^2

  p.r1 = 52;  // one AV half-way reaches a member of each cluster
  const RelayPlacement one = PlaceRelays(ground, p);
  ASSERT_EQ(one.avs.size(), 1u);
  EXPECT_TRUE(one.constraints_hold);
}

TEST(RelayPlacement, ChainBetweenTwoVehiclesNeedsRelays) {
  // Two vehicles 100 m apart, r1 = 10, r2 = 30: the end AVs are at least
  // 100 - 2 r1 = 80 m apart, so the AV chain needs ceil(80 / 30) = 3 links:
  // 4 AVs, and 4 suffice (AVs at 10, 36.7, 63.3, 90).
  const std::vector<Vec2> ground{{0, 0}, {100, 0}};
  const PlacementProblem p{.r1 = 10, .r2 = 30, .r_ground = 0};
  const RelayPlacement r = PlaceRelays(ground, p);
  ASSERT_EQ(r.avs.size(), 4u);
  EXPECT_TRUE(r.constraints_hold);
  EXPECT_TRUE(Covered(ground, 0, r.avs, 10));
  EXPECT_TRUE(Connected(r.avs, 30));
  // k-means puts AVs only at data: with two vehicles it never links them.
  const RelayPlacement km = PlaceRelaysKMeans(ground, p);
  EXPECT_FALSE(km.constraints_hold);
}

TEST(RelayPlacement, ReportedConstraintsAreTrueOnRandomInstances) {
  RandomStream rng(7, 1, "placement-test");
  int held = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int groups = 1 + static_cast<int>(rng.Integer(0, 3));
    const int n = groups + static_cast<int>(rng.Integer(0, 6));
    const std::vector<Vec2> ground = RandomInstance(rng, groups, n, 80, 6);
    const PlacementProblem p{.r1 = 10, .r2 = 25, .r_ground = 8, .max_avs = 8};
    const RelayPlacement r = PlaceRelays(ground, p);
    const bool truth = Covered(ground, 8, r.avs, 10) && Connected(r.avs, 25);
    EXPECT_EQ(r.constraints_hold, truth) << "trial " << trial;
    held += r.constraints_hold ? 1 : 0;
    ASSERT_EQ(r.association.size(), ground.size());
    for (size_t i = 0; i < ground.size(); ++i) {
      for (size_t j = 0; j < r.avs.size(); ++j) {
        EXPECT_LE(Distance(ground[i], r.avs[r.association[i]]), Distance(ground[i], r.avs[j]));
      }
    }
  }
  EXPECT_EQ(held, 40);  // 8 AVs always suffice in an 80 m square with these radii
}

TEST(RelayPlacement, IsDeterministic) {
  RandomStream rng(3, 1, "placement-test");
  const std::vector<Vec2> ground = RandomInstance(rng, 3, 8, 60, 5);
  const PlacementProblem p{.r1 = 8, .r2 = 20, .r_ground = 6};
  const RelayPlacement a = PlaceRelays(ground, p);
  const RelayPlacement b = PlaceRelays(ground, p);
  ASSERT_EQ(a.avs.size(), b.avs.size());
  for (size_t j = 0; j < a.avs.size(); ++j) EXPECT_EQ(a.avs[j], b.avs[j]);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(PlaceRelaysKMeans(ground, p).avs, PlaceRelaysKMeans(ground, p).avs);
}

TEST(RelayPlacement, ConnectedGroundNeedsNoAvWhenAllowed) {
  const std::vector<Vec2> ground{{0, 0}, {5, 0}, {10, 0}};
  const PlacementProblem p{.r1 = 3, .r2 = 10, .r_ground = 6, .min_avs = 0};
  const RelayPlacement r = PlaceRelays(ground, p);
  EXPECT_TRUE(r.avs.empty());
  EXPECT_TRUE(r.constraints_hold);
  EXPECT_EQ(r.association, (std::vector<int>{-1, -1, -1}));
  const PlacementProblem split{.r1 = 3, .r2 = 10, .r_ground = 4, .min_avs = 0};
  EXPECT_FALSE(CheckPlacement(ground, std::vector<int>{0, 1, 2}, 3, {}, split).Holds());
}

TEST(RelayPlacement, ExhaustiveFindsTheKnownMinimum) {
  // Vehicles at 0, 40, 80 on a line, r1 = 10, r2 = 32: an AV reaches at
  // most one vehicle (40 > 2 r1), so K >= 3; three AVs at 8, 40, 72 are
  // linked (32 m apart) and that is the least-distortion placement (moving
  // the outer AVs outwards would break the links).
  const std::vector<Vec2> ground{{0, 0}, {40, 0}, {80, 0}};
  const PlacementProblem p{.r1 = 10, .r2 = 32, .r_ground = 0};
  const RelayPlacement ex = PlaceRelaysExhaustive(ground, p, {.grid_step = 2.5, .max_avs = 3});
  ASSERT_EQ(ex.avs.size(), 3u);
  EXPECT_TRUE(ex.constraints_hold);
  const RelayPlacement da = PlaceRelays(ground, p);
  EXPECT_EQ(da.avs.size(), 3u);
  EXPECT_TRUE(da.constraints_hold);
  const std::vector<Vec2> optimum{{8, 0}, {40, 0}, {72, 0}};
  EXPECT_LE(MatchedDistance(ex.avs, optimum), 2.5);  // one grid step: 8 and 72 are off the grid
  EXPECT_LT(MatchedDistance(da.avs, optimum), 0.1);
}

TEST(RelayPlacement, AnnealingMatchesExhaustiveCountOnSmallInstances) {
  RandomStream rng(11, 1, "placement-test");
  int compared = 0, same = 0, fewer = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const std::vector<Vec2> ground = RandomInstance(rng, 2, 5, 40, 4);
    const PlacementProblem p{.r1 = 8, .r2 = 18, .r_ground = 6};
    const RelayPlacement ex = PlaceRelaysExhaustive(ground, p, {.grid_step = 2, .max_avs = 3});
    if (!ex.constraints_hold) continue;
    const RelayPlacement da = PlaceRelays(ground, p);
    ASSERT_TRUE(da.constraints_hold) << "trial " << trial;
    EXPECT_TRUE(Covered(ground, 6, da.avs, 8) && Connected(da.avs, 18)) << "trial " << trial;
    ++compared;
    same += da.avs.size() == ex.avs.size() ? 1 : 0;
    // Fewer than the grid's optimum is possible (the grid misses placements
    // that need an off-grid point) and is then a verified better answer.
    fewer += da.avs.size() < ex.avs.size() ? 1 : 0;
    EXPECT_LE(da.avs.size(), ex.avs.size() + 1) << "trial " << trial;
  }
  ASSERT_GE(compared, 8);
  EXPECT_GE(same + fewer, compared - 1);  // at most one instance above the optimum count
}

TEST(RelayPlacement, RejectsBadInput) {
  const std::vector<Vec2> ground{{0, 0}};
  EXPECT_THROW(PlaceRelays({}, {.r1 = 1, .r2 = 1}), std::invalid_argument);
  EXPECT_THROW(PlaceRelays(ground, {.r1 = 0, .r2 = 1}), std::invalid_argument);
  EXPECT_THROW(PlaceRelays(ground, {.r1 = 1, .r2 = -1}), std::invalid_argument);
  EXPECT_THROW(PlaceRelays(ground, {.r1 = 1, .r2 = 1, .min_avs = 3, .max_avs = 2}),
               std::invalid_argument);
  EXPECT_THROW(PlaceRelays(ground, {.r1 = 1, .r2 = 1}, {.cooling = 1}), std::invalid_argument);
  EXPECT_THROW(PlaceRelays(ground, {.r1 = 1, .r2 = 1}, {.min_temperature = 0}),
               std::invalid_argument);
  const std::vector<Vec2> nan{{std::nan(""), 0}};
  EXPECT_THROW(PlaceRelays(nan, {.r1 = 1, .r2 = 1}), std::invalid_argument);
  EXPECT_THROW(MatchedDistance(ground, {}), std::invalid_argument);
}

}  // namespace
}  // namespace swarmnet
