#include "swarmnet/core/geometry/obstacle-set.h"

// Boost 1.74 Geometry includes a Boost.Math header that is itself deprecated;
// silence that notice rather than every build log.
#define BOOST_ALLOW_DEPRECATED_HEADERS
#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <boost/iterator/function_output_iterator.hpp>
#include <limits>
#include <utility>

namespace swarmnet {
namespace {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using BPoint = bg::model::point<double, 2, bg::cs::cartesian>;
using BBox = bg::model::box<BPoint>;
using Value = std::pair<BBox, int>;

BBox ToBox(const Rect& r) { return {BPoint(r.min.x, r.min.y), BPoint(r.max.x, r.max.y)}; }
Rect ToRect(const BBox& b) {
  return {{b.min_corner().get<0>(), b.min_corner().get<1>()},
          {b.max_corner().get<0>(), b.max_corner().get<1>()}};
}

}  // namespace

// R*-tree insertion (Beckmann et al., SIGMOD 1990) with 16 entries a node: the
// obstacles are inserted once and queried on every link and control step, so
// the costlier insertion that yields less node overlap is the right trade.
struct ObstacleSet::Index {
  bgi::rtree<Value, bgi::rstar<16>> tree;
};

ObstacleSet::ObstacleSet() : index_(std::make_unique<Index>()) {}

ObstacleSet::ObstacleSet(std::vector<Obstacle> obstacles)
    : obstacles_(std::move(obstacles)), index_(std::make_unique<Index>()) {
  std::vector<Value> values;
  values.reserve(obstacles_.size());
  for (size_t i = 0; i < obstacles_.size(); ++i) {
    values.emplace_back(ToBox(obstacles_[i].Bounds()), static_cast<int>(i));
  }
  index_->tree = decltype(index_->tree)(values.begin(), values.end());  // packing
}

ObstacleSet::ObstacleSet(ObstacleSet&&) noexcept = default;
ObstacleSet& ObstacleSet::operator=(ObstacleSet&&) noexcept = default;
ObstacleSet::~ObstacleSet() = default;

int ObstacleSet::Add(Obstacle obstacle) {
  const int id = size();
  index_->tree.insert(Value(ToBox(obstacle.Bounds()), id));
  obstacles_.push_back(std::move(obstacle));
  ++version_;
  return id;
}

void ObstacleSet::VisitCorridorImpl(const Segment& s, double half_width, VisitFn fn,
                                    void* ctx) const {
  // The box test prunes R-tree nodes; the box-to-segment distance then
  // drops boxes that only meet the corridor's axis-aligned hull (matters for
  // diagonal links), from squared distances (Rect::WithinDistance: the same
  // boxes pass as with DistanceTo, without its hypot calls).
  const BBox hull = ToBox(Rect::Bounding(s).Inflated(half_width));
  index_->tree.query(
      bgi::intersects(hull) && bgi::satisfies([&](const Value& v) {
        return ToRect(v.first).WithinDistance(s, half_width);
      }),
      boost::make_function_output_iterator([&](const Value& v) { fn(ctx, v.second); }));
}

void ObstacleSet::VisitCorridorUntilImpl(const Segment& s, double half_width, StopFn fn,
                                         void* ctx) const {
  // Boost's callback query cannot be left early without query iterators
  // (which allocate their traversal stack): once stopped, every value is
  // refused before its box-to-segment test, so the rest of the walk costs
  // only the node boxes' intersection tests.
  bool stopped = false;
  const BBox hull = ToBox(Rect::Bounding(s).Inflated(half_width));
  index_->tree.query(bgi::intersects(hull) && bgi::satisfies([&](const Value& v) {
                       return !stopped && ToRect(v.first).WithinDistance(s, half_width);
                     }),
                     boost::make_function_output_iterator([&](const Value& v) {
                       if (!stopped) stopped = fn(ctx, v.second);
                     }));
}

bool ObstacleSet::InCorridor(int id, const Segment& s, double half_width) const {
  // The R-tree holds ToBox(Bounds()), which ToRect gives back exactly;
  // bgi::intersects of two boxes is "not disjoint", closed on every side.
  const Rect box = obstacles_[static_cast<size_t>(id)].Bounds();
  const Rect hull = Rect::Bounding(s).Inflated(half_width);
  if (box.max.x < hull.min.x || box.min.x > hull.max.x || box.max.y < hull.min.y ||
      box.min.y > hull.max.y) {
    return false;
  }
  return box.WithinDistance(s, half_width);
}

void ObstacleSet::QueryCorridor(const Segment& s, double half_width, std::vector<int>* out) const {
  VisitCorridor(s, half_width, [out](int id) { out->push_back(id); });
}

void ObstacleSet::VisitWithinRadiusImpl(Vec2 p, double radius, VisitFn fn, void* ctx) const {
  const BBox hull = ToBox(Rect{p, p}.Inflated(radius));
  index_->tree.query(bgi::intersects(hull) && bgi::satisfies([&](const Value& v) {
                       return ToRect(v.first).DistanceTo(p) <= radius;
                     }),
                     boost::make_function_output_iterator([&](const Value& v) {
                       if (obstacles_[static_cast<size_t>(v.second)].Distance(p) <= radius)
                         fn(ctx, v.second);
                     }));
}

void ObstacleSet::QueryWithinRadius(Vec2 p, double radius, std::vector<int>* out) const {
  VisitWithinRadius(p, radius, [out](int id) { out->push_back(id); });
}

std::optional<ObstacleSet::Nearest> ObstacleSet::FindNearest(Vec2 p) const {
  if (obstacles_.empty()) return std::nullopt;
  // Boxes come out in increasing box distance, which is a lower bound on the
  // shape distance: stop once it exceeds the best shape distance found.
  Nearest best{-1, std::numeric_limits<double>::infinity()};
  const BPoint q(p.x, p.y);
  for (auto it = index_->tree.qbegin(bgi::nearest(q, static_cast<unsigned>(obstacles_.size())));
       it != index_->tree.qend(); ++it) {
    if (ToRect(it->first).DistanceTo(p) > best.distance) break;
    const double d = obstacles_[static_cast<size_t>(it->second)].Distance(p);
    if (d < best.distance || (d == best.distance && it->second < best.id)) best = {it->second, d};
  }
  return best;
}

}  // namespace swarmnet
