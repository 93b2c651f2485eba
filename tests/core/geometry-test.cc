#include <gtest/gtest.h>

#define BOOST_ALLOW_DEPRECATED_HEADERS
#include <boost/geometry.hpp>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "swarmnet/core/geometry/obstacle-set.h"
#include "swarmnet/core/geometry/obstacle.h"
#include "swarmnet/core/geometry/rect.h"
#include "swarmnet/core/geometry/segment.h"
#include "swarmnet/core/geometry/vec2.h"

namespace swarmnet {
namespace {

static_assert(Vec2{1, 2} + Vec2{3, 4} == Vec2{4, 6});
static_assert(Vec2{1, 2} - Vec2{3, 5} == Vec2{-2, -3});
static_assert(2.0 * Vec2{1, -2} == Vec2{2, -4});
static_assert(Dot(Vec2{1, 2}, Vec2{3, 4}) == 11);
static_assert(Cross(Vec2{1, 0}, Vec2{0, 1}) == 1);  // counter-clockwise is positive
static_assert(Perp(Vec2{1, 0}) == Vec2{0, 1});
static_assert(Rect{{0, 0}, {40, 40}}.Contains({40, 0}));
static_assert(!Rect{{0, 0}, {40, 40}}.Contains({40.5, 3}));
static_assert(Segment{{0, 0}, {10, 0}}.ClosestPoint({3, 4}) == Vec2{3, 0});

void ExpectNear(Vec2 got, Vec2 want, double tol) {
  EXPECT_NEAR(got.x, want.x, tol);
  EXPECT_NEAR(got.y, want.y, tol);
}

TEST(Vec2Test, NormAndDistance) {
  EXPECT_DOUBLE_EQ(Norm({3, 4}), 5);
  EXPECT_DOUBLE_EQ(Distance({1, 1}, {4, 5}), 5);
  ExpectNear(Normalized({0, -2}), {0, -1}, 0);
  EXPECT_EQ(Normalized({0, 0}), (Vec2{0, 0}));
}

TEST(SegmentTest, IntersectionAndDistance) {
  const Segment s{{0, 0}, {4, 4}};
  EXPECT_TRUE(SegmentsIntersect(s, {{0, 4}, {4, 0}}));   // proper crossing
  EXPECT_TRUE(SegmentsIntersect(s, {{4, 4}, {5, 0}}));   // shared end
  EXPECT_TRUE(SegmentsIntersect(s, {{2, 2}, {6, 6}}));   // collinear overlap
  EXPECT_FALSE(SegmentsIntersect(s, {{5, 5}, {6, 6}}));  // collinear, disjoint
  EXPECT_FALSE(SegmentsIntersect(s, {{1, 0}, {3, 0}}));
  EXPECT_DOUBLE_EQ(SegmentDistance(s, {{1, 0}, {3, 0}}), std::sqrt(0.5));  // (1,0) to (0.5,0.5)
  EXPECT_DOUBLE_EQ(s.DistanceTo({4, 0}), std::sqrt(8.0));
  EXPECT_DOUBLE_EQ(s.DistanceTo({-3, -4}), 5);
}

TEST(RectTest, DistanceToSegment) {
  const Rect r{{0, 0}, {2, 1}};
  EXPECT_EQ(r.DistanceTo(Segment{{-1, 0.5}, {3, 0.5}}), 0);     // passes through
  EXPECT_DOUBLE_EQ(r.DistanceTo(Segment{{-1, 3}, {3, 3}}), 2);  // parallel above
  // Corner (2,1) to the line x + y = 6: 3 / sqrt(2), foot (3.5, 2.5) inside the segment.
  EXPECT_DOUBLE_EQ(r.DistanceTo(Segment{{3, 3}, {5, 1}}), 3 / std::sqrt(2.0));
}

// The corridor filter's fast test (squared distances) against the exact one:
// same answer for every box and segment, including segments that graze,
// touch or pass at exactly the threshold, and degenerate ones.
TEST(RectTest, WithinDistanceAgreesWithDistanceTo) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-20, 20), w(0, 6);
  int near_threshold = 0;
  for (int i = 0; i < 200000; ++i) {
    const Vec2 lo{u(rng), u(rng)};
    const Rect r{lo, lo + Vec2{w(rng), w(rng)}};
    Segment s{{u(rng), u(rng)}, {u(rng), u(rng)}};
    if (i % 7 == 0) s.b = s.a;     // a point
    if (i % 11 == 0) s.a = r.max;  // touches a corner
    if (i % 13 == 0) s = Segment{{r.min.x - 1, r.max.y}, {r.max.x + 1, r.max.y}};  // along an edge
    const double exact = r.DistanceTo(s);
    for (double d : {exact, std::nextafter(exact, 0.0), std::nextafter(exact, 1e9), exact * 0.5,
                     exact * 2, 0.0, 0.3, 2.0}) {
      if (std::abs(d - exact) < 1e-9 * (1 + exact)) ++near_threshold;
      ASSERT_EQ(r.WithinDistance(s, d), exact <= d)
          << "rect (" << r.min.x << ", " << r.min.y << ")-(" << r.max.x << ", " << r.max.y
          << "), segment (" << s.a.x << ", " << s.a.y << ")-(" << s.b.x << ", " << s.b.y << "), d "
          << d << ", exact " << exact;
    }
    EXPECT_NEAR(r.SquaredDistanceTo(s), exact * exact, 1e-9 * (1 + exact * exact));
  }
  EXPECT_GT(near_threshold, 100000);  // the thresholds at the boundary were exercised
}

TEST(CircleTest, PointQueries) {
  const Obstacle c = Obstacle::Circle({10, 15}, 3);
  EXPECT_TRUE(c.IsCircle());
  EXPECT_TRUE(c.Contains({12, 15}));
  EXPECT_TRUE(c.Contains({13, 15}));  // boundary is part of the obstacle
  EXPECT_FALSE(c.Contains({13.01, 15}));
  EXPECT_DOUBLE_EQ(c.Distance({10, 20}), 2);
  EXPECT_EQ(c.Distance({11, 15}), 0);
  EXPECT_DOUBLE_EQ(c.SignedDistance({11, 15}), -2);
  ExpectNear(c.ClosestPoint({14, 18}), {10 + 3 * 0.8, 15 + 3 * 0.6}, 1e-12);
  ExpectNear(c.DistanceGradient({14, 18}), {0.8, 0.6}, 1e-12);
  ExpectNear(c.DistanceGradient({9, 15}), {-1, 0}, 1e-12);
  EXPECT_EQ(c.Bounds(), (Rect{{7, 12}, {13, 18}}));
}

TEST(CircleTest, SegmentQueries) {
  const Obstacle c = Obstacle::Circle({10, 0.5}, 3);
  // Chord at distance 0.5 from the centre: 2 sqrt(9 - 0.25) = 5.9160798.
  EXPECT_NEAR(c.ChordLength({{0, 0}, {20, 0}}), 2 * std::sqrt(8.75), 1e-12);
  EXPECT_NEAR(c.ChordLength({{20, 0}, {0, 0}}), 2 * std::sqrt(8.75), 1e-12);
  // Starting at the centre: half the diameter.
  EXPECT_NEAR(c.ChordLength({{10, 0.5}, {20, 0.5}}), 3, 1e-12);
  EXPECT_EQ(c.ChordLength({{0, 4}, {20, 4}}), 0);
  EXPECT_TRUE(c.Intersects({{0, 0}, {20, 0}}));
  EXPECT_TRUE(c.Intersects({{0, 3.5}, {20, 3.5}}));  // tangent
  EXPECT_FALSE(c.Intersects({{0, 3.6}, {20, 3.6}}));
  EXPECT_FALSE(c.Intersects({{0, 0}, {5, 0}}));  // stops short
}

TEST(CircleTest, RejectsBadInput) {
  EXPECT_THROW(Obstacle::Circle({0, 0}, 0), std::invalid_argument);
  EXPECT_THROW(Obstacle::Circle({0, 0}, -1), std::invalid_argument);
  EXPECT_THROW(Obstacle::Circle({std::nan(""), 0}, 1), std::invalid_argument);
}

// An L: the 4 x 4 square minus [1,4] x [1,4]; given clockwise.
Obstacle MakeL() { return Obstacle::Polygon({{0, 0}, {0, 4}, {1, 4}, {1, 1}, {4, 1}, {4, 0}}); }

TEST(PolygonTest, StoredCounterClockwise) {
  const Obstacle l = MakeL();
  double area2 = 0;
  const auto v = l.Vertices();
  for (size_t i = 0; i < v.size(); ++i) area2 += Cross(v[i], v[(i + 1) % v.size()]);
  EXPECT_DOUBLE_EQ(area2, 2 * 7);  // area 7, positive: CCW
  EXPECT_EQ(l.Bounds(), (Rect{{0, 0}, {4, 4}}));
  // A closing vertex is accepted and dropped.
  EXPECT_EQ(Obstacle::Polygon({{0, 0}, {1, 0}, {0, 1}, {0, 0}}).Vertices().size(), 3u);
}

TEST(PolygonTest, PointQueries) {
  const Obstacle l = MakeL();
  EXPECT_TRUE(l.Contains({0.5, 3}));
  EXPECT_TRUE(l.Contains({3, 0.5}));
  EXPECT_FALSE(l.Contains({2, 2}));  // in the notch
  EXPECT_TRUE(l.Contains({1, 2}));   // on the boundary
  EXPECT_TRUE(l.Contains({0, 0}));
  EXPECT_DOUBLE_EQ(l.Distance({2, 2}), 1);
  EXPECT_DOUBLE_EQ(l.Distance({5, 2}), std::sqrt(2.0));  // to corner (4,1)
  EXPECT_DOUBLE_EQ(l.SignedDistance({0.5, 3}), -0.5);
  ExpectNear(l.ClosestPoint({5, 2}), {4, 1}, 1e-12);
  ExpectNear(l.DistanceGradient({5, 2}), {std::sqrt(0.5), std::sqrt(0.5)}, 1e-12);
  ExpectNear(l.DistanceGradient({-1, 2}), {-1, 0}, 1e-12);
  ExpectNear(l.DistanceGradient({0.25, 3}), {-1, 0}, 1e-12);  // inside: toward the near edge
  ExpectNear(l.DistanceGradient({2, 0}), {0, -1}, 1e-12);     // on the boundary: outward normal
}

TEST(PolygonTest, ChordThroughNotch) {
  const Obstacle l = MakeL();
  EXPECT_NEAR(l.ChordLength({{-1, 0.5}, {5, 0.5}}), 4, 1e-12);
  EXPECT_NEAR(l.ChordLength({{-1, 2}, {5, 2}}), 1, 1e-12);  // only the upright
  // Diagonal from (-1,-1) to (5,5) is inside from (0,0) to (1,1): sqrt(2).
  EXPECT_NEAR(l.ChordLength({{-1, -1}, {5, 5}}), std::sqrt(2.0), 1e-12);
  // x + y = 5.5 passes the notch corner: in the upright (x <= 1) it would need
  // y >= 4.5 > 4, in the foot (y <= 1) x >= 4.5 > 4, so it misses the L.
  EXPECT_EQ(l.ChordLength({{0.5, 5}, {5, 0.5}}), 0);
  EXPECT_FALSE(l.Intersects({{0.5, 5}, {5, 0.5}}));
  // x + y = 4 crosses the upright for y in [3, 4] and the foot for x in [3, 4]:
  // two pieces of sqrt(2).
  EXPECT_NEAR(l.ChordLength({{-1, 5}, {5, -1}}), 2 * std::sqrt(2.0), 1e-12);
  // Along an edge: boundary points belong to the obstacle.
  EXPECT_NEAR(l.ChordLength({{-1, 0}, {5, 0}}), 4, 1e-12);
  EXPECT_TRUE(l.Intersects({{2, 0.5}, {2, 0.6}}));  // wholly inside
}

TEST(PolygonTest, RejectsInvalidInput) {
  const auto expect_invalid = [](std::vector<Vec2> v, const char* what) {
    try {
      Obstacle::Polygon(std::move(v));
      ADD_FAILURE() << "accepted: " << what;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  expect_invalid({{0, 0}, {1, 0}}, "at least 3");
  expect_invalid({{0, 0}, {1, 1}, {2, 2}}, "self-intersecting");   // collinear: folds back
  expect_invalid({{0, 0}, {1, 0}, {0.5, 1e-14}}, "zero area");     // a sliver
  expect_invalid({{0, 0}, {2, 2}, {2, 0}, {0, 2}}, "not simple");  // bow tie
  expect_invalid({{0, 0}, {1, 0}, {1, 0}, {0, 1}}, "repeated");
  expect_invalid({{0, 0}, {std::nan(""), 0}, {0, 1}}, "not finite");
  expect_invalid({{0, 0}, {2, 0}, {1, 0}, {1, 1}}, "fold back");
  // A vertex touching a non-adjacent edge.
  expect_invalid({{0, 0}, {4, 0}, {4, 4}, {2, 0}, {0, 4}}, "not simple");
}

TEST(PolygonTest, AgreesWithBoostGeometry) {
  // Independent reference: Boost.Geometry's within() and distance() on a
  // concave polygon, over a grid of points.
  namespace bg = boost::geometry;
  using P = bg::model::d2::point_xy<double>;
  using Poly = bg::model::polygon<P, false>;  // counter-clockwise
  const std::vector<Vec2> pts = {{0, 0}, {6, 1}, {7, 5}, {4, 3}, {3, 7}, {-1, 4}};
  const Obstacle o = Obstacle::Polygon(pts);
  Poly ref;
  for (Vec2 p : pts) bg::append(ref.outer(), P(p.x, p.y));
  bg::correct(ref);
  bg::model::linestring<P> boundary(ref.outer().begin(), ref.outer().end());
  for (double x = -2.05; x < 8.5; x += 0.3) {
    for (double y = -1.05; y < 8.5; y += 0.3) {
      const P q(x, y);
      EXPECT_EQ(o.Contains({x, y}), bg::within(q, ref)) << x << "," << y;
      EXPECT_NEAR(o.Distance({x, y}), bg::distance(q, ref), 1e-12) << x << "," << y;
      const double to_boundary = bg::distance(q, boundary);
      EXPECT_NEAR(std::abs(o.SignedDistance({x, y})), to_boundary, 1e-12);
    }
  }
}

std::vector<Obstacle> RandomWorld(std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> pos(0, 40), rad(0.5, 5);
  std::vector<Obstacle> out;
  for (int i = 0; i < n; ++i) {
    const Vec2 c{pos(rng), pos(rng)};
    const double r = rad(rng);
    if (i % 3 == 0) {
      out.push_back(Obstacle::Polygon({c, c + Vec2{r, 0.3}, c + Vec2{0.5 * r, r}}));
    } else {
      out.push_back(Obstacle::Circle(c, r));
    }
  }
  return out;
}

TEST(ObstacleSetTest, IdsAreInsertionIndices) {
  ObstacleSet set;
  EXPECT_TRUE(set.empty());
  EXPECT_EQ(set.Add(Obstacle::Circle({6, 6}, 3)), 0);
  EXPECT_EQ(set.Add(Obstacle::Circle({10, 15}, 3)), 1);
  EXPECT_EQ(set.size(), 2);
  EXPECT_EQ(set[1].Center(), (Vec2{10, 15}));
  EXPECT_FALSE(ObstacleSet().FindNearest({0, 0}).has_value());
}

TEST(ObstacleSetTest, QueriesMatchBruteForce) {
  std::mt19937_64 rng(7);
  const std::vector<Obstacle> obstacles = RandomWorld(rng, 60);
  ObstacleSet incremental;
  for (const Obstacle& o : obstacles) incremental.Add(o);
  const ObstacleSet bulk(obstacles);
  std::uniform_real_distribution<double> pos(-5, 45);
  std::vector<int> got;
  for (int trial = 0; trial < 300; ++trial) {
    const Segment s{{pos(rng), pos(rng)}, {pos(rng), pos(rng)}};
    const Vec2 p{pos(rng), pos(rng)};
    const double w = trial % 2 ? 0.0 : 1.5;
    const ObstacleSet* const sets[] = {&incremental, &bulk};
    for (const ObstacleSet* set : sets) {
      got.clear();
      set->QueryCorridor(s, w, &got);
      std::sort(got.begin(), got.end());
      std::vector<int> want;
      for (int i = 0; i < set->size(); ++i) {
        if ((*set)[i].Bounds().DistanceTo(s) <= w) want.push_back(i);
        // Anything the segment actually hits must be among the candidates.
        if ((*set)[i].Intersects(s)) {
          EXPECT_TRUE(std::binary_search(got.begin(), got.end(), i));
        }
      }
      EXPECT_EQ(got, want);

      got.clear();
      set->QueryWithinRadius(p, 3, &got);
      std::sort(got.begin(), got.end());
      want.clear();
      for (int i = 0; i < set->size(); ++i) {
        if ((*set)[i].Distance(p) <= 3) want.push_back(i);
      }
      EXPECT_EQ(got, want);

      const auto nearest = set->FindNearest(p);
      ASSERT_TRUE(nearest.has_value());
      double best = 1e300;
      for (int i = 0; i < set->size(); ++i) best = std::min(best, (*set)[i].Distance(p));
      EXPECT_DOUBLE_EQ(nearest->distance, best);
      EXPECT_DOUBLE_EQ((*set)[nearest->id].Distance(p), best);
    }
  }
}

TEST(ObstacleSetTest, VisitorSeesEachCandidateOnce) {
  ObstacleSet set;
  set.Add(Obstacle::Circle({6, 6}, 3));
  set.Add(Obstacle::Circle({10, 15}, 3));
  set.Add(Obstacle::Circle({20, 20}, 3));
  set.Add(Obstacle::Circle({5, 20}, 2));
  int seen[4] = {0, 0, 0, 0};
  set.VisitCorridor(Segment{{0, 0}, {25, 25}}, 0.1, [&](int id) { ++seen[id]; });
  EXPECT_EQ(seen[0], 1);
  // The circle clears the diagonal by 5/sqrt(2) - 3 = 0.54 m but its box
  // [7,13]x[12,18] contains (12.5,12.5): candidates are box-based.
  EXPECT_EQ(seen[1], 1);
  EXPECT_EQ(seen[2], 1);
  EXPECT_EQ(seen[3], 0);  // box corner (7,18) is 11/sqrt(2) m away
}

}  // namespace
}  // namespace swarmnet
