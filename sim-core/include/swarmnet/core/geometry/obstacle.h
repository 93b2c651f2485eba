// A static obstacle of the world: a closed region that no vehicle may enter
// (paper, Sec. II) and that shadows the radio links passing near it.
//
// Two shapes: a circle, which is what the paper's scenarios use (radius 3-5 m),
// and a simple polygon for walls and buildings. The queries are the ones the
// potential-field controller (distance and its gradient) and the obstruction
// loss model (segment intersection and chord length) need.
#pragma once

#include <algorithm>
#include <span>
#include <vector>

#include "swarmnet/core/geometry/rect.h"
#include "swarmnet/core/geometry/segment.h"
#include "swarmnet/core/geometry/vec2.h"

namespace swarmnet {

class Obstacle {
 public:
  enum class Shape { kCircle, kPolygon };

  // Throws std::invalid_argument unless the centre is finite and the radius is
  // finite and > 0.
  static Obstacle Circle(Vec2 center, double radius);

  // A simple polygon given by its vertices in either winding order (stored
  // counter-clockwise). A closing vertex equal to the first is dropped. Throws
  // std::invalid_argument for fewer than 3 vertices, non-finite coordinates,
  // repeated consecutive vertices, self-intersection (including touching or
  // folding-back edges) or zero area.
  static Obstacle Polygon(std::vector<Vec2> vertices);

  Shape GetShape() const { return shape_; }
  bool IsCircle() const { return shape_ == Shape::kCircle; }
  // Circle only (for a polygon: the bounding-box centre, and radius 0).
  Vec2 Center() const { return center_; }
  double Radius() const { return radius_; }
  // Polygon only (empty for a circle); counter-clockwise, not closed.
  std::span<const Vec2> Vertices() const { return vertices_; }
  const Rect& Bounds() const { return bounds_; }

  // Closed region: boundary points are contained.
  bool Contains(Vec2 p) const;
  // Euclidean distance from p to the region: 0 inside or on the boundary.
  double Distance(Vec2 p) const { return std::max(0.0, SignedDistance(p)); }
  // Distance to the boundary, negative inside.
  double SignedDistance(Vec2 p) const;
  // The boundary point nearest to p (for p inside too).
  Vec2 ClosestPoint(Vec2 p) const;
  // Unit gradient of SignedDistance at p: outside, the direction away from the
  // nearest boundary point (what a repulsive potential pushes along); on or
  // inside the boundary, the outward normal of the nearest boundary feature.
  // Undefined where the nearest point is not unique (circle centre, medial
  // axis of a polygon); one of the candidates is returned.
  Vec2 DistanceGradient(Vec2 p) const;

  // True when the closed segment meets the closed region.
  bool Intersects(const Segment& s) const;
  // Length of the part of s that lies inside the region (metres).
  double ChordLength(const Segment& s) const;

 private:
  Obstacle() = default;
  // Nearest boundary point and, for polygons, the index of its edge.
  Vec2 NearestBoundaryPoint(Vec2 p, int* edge) const;
  bool PolygonContains(Vec2 p) const;

  Shape shape_ = Shape::kCircle;
  Vec2 center_;
  double radius_ = 0;
  std::vector<Vec2> vertices_;
  Rect bounds_;
};

}  // namespace swarmnet
