// A uniform grid over points (node positions) for "who is within r of p"
// queries whose cost grows with the number of points nearby, not with all
// points. Cells are hashed, so the world needs no fixed bounds.
#pragma once

#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "swarmnet/core/geometry/vec2.h"

namespace swarmnet {

class SpatialGrid {
 public:
  explicit SpatialGrid(double cell_size) : cell_(cell_size > 0 ? cell_size : 1.0) {}

  double CellSize() const { return cell_; }
  // Rebuilds for a new cell size, keeping the points.
  void SetCellSize(double cell_size);

  // Inserts or moves point `id` (ids are dense small integers).
  void Update(uint32_t id, Vec2 p);
  void Remove(uint32_t id);
  size_t Size() const { return count_; }

  // Calls f(id) for every point whose stored position may lie within r of p
  // (every cell the disc touches; callers check the exact distance).
  template <class F>
  void VisitCandidates(Vec2 p, double r, F&& f) const {
    VisitStored(p, r, [&f](uint32_t id, Vec2) { f(id); });
  }
  // The same points, each with the position it was stored at. The position
  // sits beside the id in the cell, so a caller can reject far points
  // without touching anything else of theirs.
  template <class F>
  void VisitStored(Vec2 p, double r, F&& f) const {
    const int64_t x0 = CellOf(p.x - r), x1 = CellOf(p.x + r);
    const int64_t y0 = CellOf(p.y - r), y1 = CellOf(p.y + r);
    for (int64_t cx = x0; cx <= x1; ++cx) {
      for (int64_t cy = y0; cy <= y1; ++cy) {
        auto it = cells_.find(Key(cx, cy));
        if (it == cells_.end()) continue;
        for (const Member& m : it->second) f(m.id, m.p);
      }
    }
  }

 private:
  int64_t CellOf(double v) const { return static_cast<int64_t>(std::floor(v / cell_)); }
  static uint64_t Key(int64_t cx, int64_t cy) {
    return (static_cast<uint64_t>(cx) << 32) ^ (static_cast<uint64_t>(cy) & 0xffffffffu);
  }
  struct Where {
    bool present = false;
    uint64_t key = 0;
    Vec2 p;
  };
  struct Member {
    uint32_t id;
    Vec2 p;
  };
  // The cell's member `id`, which must be there.
  static std::vector<Member>::iterator FindIn(std::vector<Member>& cell, uint32_t id);

  double cell_;
  std::unordered_map<uint64_t, std::vector<Member>> cells_;
  std::vector<Where> where_;
  size_t count_ = 0;
};

}  // namespace swarmnet
