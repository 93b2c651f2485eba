// An axis-aligned rectangle: the simulation area (the paper's 40 m x 40 m
// region A) and obstacle bounding boxes.
#pragma once

#include <algorithm>
#include <cmath>

#include "swarmnet/core/geometry/segment.h"
#include "swarmnet/core/geometry/vec2.h"

namespace swarmnet {

struct Rect {
  Vec2 min;
  Vec2 max;

  constexpr double Width() const { return max.x - min.x; }
  constexpr double Height() const { return max.y - min.y; }
  constexpr Vec2 Center() const { return 0.5 * (min + max); }
  constexpr bool IsEmpty() const { return !(min.x <= max.x && min.y <= max.y); }

  // Closed: points on the border are inside.
  constexpr bool Contains(Vec2 p) const {
    return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y;
  }
  constexpr bool Intersects(const Rect& o) const {
    return min.x <= o.max.x && o.min.x <= max.x && min.y <= o.max.y && o.min.y <= max.y;
  }
  constexpr Rect Inflated(double margin) const {
    return {{min.x - margin, min.y - margin}, {max.x + margin, max.y + margin}};
  }
  // Nearest point of the (closed) rectangle to p; p itself when inside.
  constexpr Vec2 ClampPoint(Vec2 p) const {
    return {std::clamp(p.x, min.x, max.x), std::clamp(p.y, min.y, max.y)};
  }
  double DistanceTo(Vec2 p) const { return Distance(p, ClampPoint(p)); }
  // Distance from the rectangle to a segment (0 when they meet).
  double DistanceTo(const Segment& s) const;
  // Squared distance from the rectangle to a segment (0 when they meet),
  // without square roots: the rectangle's corners to the segment and the
  // segment's ends to the rectangle, unless a clip test finds them meeting.
  double SquaredDistanceTo(const Segment& s) const;
  // DistanceTo(s) <= d, the same answer, decided from SquaredDistanceTo()
  // except within a relative 1e-7 of d, where DistanceTo() decides (the two
  // round differently; a filter must not change what passes it).
  bool WithinDistance(const Segment& s, double d) const;

  static constexpr Rect Bounding(const Segment& s) {
    return {{std::min(s.a.x, s.b.x), std::min(s.a.y, s.b.y)},
            {std::max(s.a.x, s.b.x), std::max(s.a.y, s.b.y)}};
  }

  friend constexpr bool operator==(const Rect&, const Rect&) = default;
};

}  // namespace swarmnet
