// The world's static obstacles with a spatial index for the queries made on
// every link evaluation and every control step.
//
// The index is a Boost.Geometry R-tree over the obstacles' bounding boxes
// (boost::geometry::index::rtree, R*-tree insertion with at most 16 entries a
// node; see docs/models/geometry.md for why). It lives behind a pointer so that
// this header does not pull Boost.Geometry into every translation unit.
//
// Queries never allocate: they either call a visitor or append to a vector the
// caller owns and reuses. Concurrent const queries are safe.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <type_traits>
#include <vector>

#include "swarmnet/core/geometry/obstacle.h"
#include "swarmnet/core/geometry/rect.h"
#include "swarmnet/core/geometry/segment.h"
#include "swarmnet/core/geometry/vec2.h"

namespace swarmnet {

class ObstacleSet {
 public:
  ObstacleSet();
  // Bulk-loads the R-tree (packing algorithm), which gives better-shaped nodes
  // than inserting one at a time. Ids are the positions in the vector.
  explicit ObstacleSet(std::vector<Obstacle> obstacles);
  ObstacleSet(ObstacleSet&&) noexcept;
  ObstacleSet& operator=(ObstacleSet&&) noexcept;
  ObstacleSet(const ObstacleSet&) = delete;
  ObstacleSet& operator=(const ObstacleSet&) = delete;
  ~ObstacleSet();

  // Returns the new obstacle's id: its index, stable for the set's lifetime.
  int Add(Obstacle obstacle);

  // Counts the changes to the set (each Add is one). Whoever caches something
  // computed from the obstacles (a channel's link losses) compares versions
  // to know the cache is stale.
  uint64_t Version() const { return version_; }

  int size() const { return static_cast<int>(obstacles_.size()); }
  bool empty() const { return obstacles_.empty(); }
  const Obstacle& operator[](int id) const { return obstacles_[static_cast<size_t>(id)]; }
  std::span<const Obstacle> Obstacles() const { return obstacles_; }

  // Obstacles whose bounding box comes within half_width of the segment, i.e.
  // meets the capsule (segment swept by a disc of that radius). A superset of
  // the obstacles whose shape is that close: callers refine with the exact
  // shape. Visit order is unspecified.
  template <class F>
  void VisitCorridor(const Segment& s, double half_width, F&& visit) const {
    VisitCorridorImpl(s, half_width, &Thunk<std::remove_reference_t<F>>, Erase(visit));
  }
  // As VisitCorridor, but `visit` returns a bool: true stops the query (no
  // further id is visited; the rest of the tree walk only tests node boxes).
  template <class F>
  void VisitCorridorUntil(const Segment& s, double half_width, F&& visit) const {
    VisitCorridorUntilImpl(s, half_width, &StopThunk<std::remove_reference_t<F>>, Erase(visit));
  }
  // Whether VisitCorridor(s, half_width, ...) visits obstacle `id`: the same
  // two box tests, for one obstacle.
  bool InCorridor(int id, const Segment& s, double half_width) const;
  // Appends the ids to *out (not cleared first).
  void QueryCorridor(const Segment& s, double half_width, std::vector<int>* out) const;

  // Obstacles whose shape is within radius of p (Distance(p) <= radius),
  // exact, appended to *out.
  void QueryWithinRadius(Vec2 p, double radius, std::vector<int>* out) const;
  template <class F>
  void VisitWithinRadius(Vec2 p, double radius, F&& visit) const {
    VisitWithinRadiusImpl(p, radius, &Thunk<std::remove_reference_t<F>>, Erase(visit));
  }

  struct Nearest {
    int id;
    double distance;  // Obstacle::Distance(p)
  };
  // The obstacle nearest to p by exact shape distance; nullopt when empty.
  std::optional<Nearest> FindNearest(Vec2 p) const;

 private:
  using VisitFn = void (*)(void* ctx, int id);
  template <class F>
  static void Thunk(void* ctx, int id) {
    (*static_cast<F*>(ctx))(id);
  }
  using StopFn = bool (*)(void* ctx, int id);
  template <class F>
  static bool StopThunk(void* ctx, int id) {
    return (*static_cast<F*>(ctx))(id);
  }
  template <class F>
  static void* Erase(F& f) {
    return const_cast<void*>(static_cast<const void*>(&f));
  }
  void VisitCorridorImpl(const Segment& s, double half_width, VisitFn fn, void* ctx) const;
  void VisitCorridorUntilImpl(const Segment& s, double half_width, StopFn fn, void* ctx) const;
  void VisitWithinRadiusImpl(Vec2 p, double radius, VisitFn fn, void* ctx) const;

  struct Index;  // the Boost R-tree
  std::vector<Obstacle> obstacles_;
  std::unique_ptr<Index> index_;
  uint64_t version_ = 0;
};

}  // namespace swarmnet
