#include "swarmnet/core/geometry/rect.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace swarmnet {

double Rect::DistanceTo(const Segment& s) const {
  if (Contains(s.a) || Contains(s.b)) return 0;
  const Vec2 c[4] = {min, {max.x, min.y}, max, {min.x, max.y}};
  double best = std::min(DistanceTo(s.a), DistanceTo(s.b));
  for (int i = 0; i < 4; ++i) {
    best = std::min(best, SegmentDistance(s, Segment{c[i], c[(i + 1) % 4]}));
  }
  return best;
}

namespace {

double SquaredToSegment(Vec2 p, const Segment& s) {
  const Vec2 ab = s.b - s.a;
  const double len2 = Dot(ab, ab);
  double t = len2 > 0 ? Dot(p - s.a, ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const Vec2 q = s.a + ab * t;
  return DistanceSquared(p, q);
}

// Liang-Barsky: does the segment meet the closed rectangle?
bool ClipMeets(const Rect& r, const Segment& s) {
  const double dx = s.b.x - s.a.x, dy = s.b.y - s.a.y;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {s.a.x - r.min.x, r.max.x - s.a.x, s.a.y - r.min.y, r.max.y - s.a.y};
  double t0 = 0, t1 = 1;
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] < 0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

double Rect::SquaredDistanceTo(const Segment& s) const {
  if (ClipMeets(*this, s)) return 0;
  const Vec2 c[4] = {min, {max.x, min.y}, max, {min.x, max.y}};
  double best =
      std::min(DistanceSquared(s.a, ClampPoint(s.a)), DistanceSquared(s.b, ClampPoint(s.b)));
  for (const Vec2& corner : c) best = std::min(best, SquaredToSegment(corner, s));
  return best;
}

bool Rect::WithinDistance(const Segment& s, double d) const {
  if (!(d > 0) || !std::isfinite(d)) return DistanceTo(s) <= d;
  const double lo = d * (1 - 1e-7), hi = d * (1 + 1e-7);
  // The segment's line first: when all four corners lie on one side of it,
  // farther than d, so is the segment (most boxes of a corridor's hull).
  const Vec2 ab = s.b - s.a;
  const double len2 = Dot(ab, ab);
  if (len2 > 0) {
    const Vec2 c[4] = {min, {max.x, min.y}, max, {min.x, max.y}};
    double cmin = std::numeric_limits<double>::infinity(), cmax = -cmin;
    for (const Vec2& corner : c) {
      const Vec2 r = corner - s.a;
      const double cross = ab.x * r.y - ab.y * r.x;  // |ab| times the signed distance
      cmin = std::min(cmin, cross);
      cmax = std::max(cmax, cross);
    }
    const double m = cmin > 0 ? cmin : (cmax < 0 ? -cmax : 0.0);
    if (m * m > hi * hi * len2) return false;
  }
  const double d2 = SquaredDistanceTo(s);
  if (d2 <= lo * lo) return true;
  if (d2 > hi * hi) return false;
  return DistanceTo(s) <= d;
}

}  // namespace swarmnet
