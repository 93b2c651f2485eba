#include "swarmnet/core/geometry/spatial-grid.h"

#include <algorithm>

namespace swarmnet {

void SpatialGrid::Update(uint32_t id, Vec2 p) {
  if (id >= where_.size()) where_.resize(id + 1);
  Where& w = where_[id];
  const uint64_t key = Key(CellOf(p.x), CellOf(p.y));
  if (w.present && w.key == key) {
    w.p = p;
    FindIn(cells_[key], id)->p = p;
    return;
  }
  if (w.present) {
    auto& v = cells_[w.key];
    v.erase(FindIn(v, id));  // keeps the others' order: visits stay in insertion order
  } else {
    ++count_;
  }
  cells_[key].push_back(Member{id, p});
  w = Where{true, key, p};
}

std::vector<SpatialGrid::Member>::iterator SpatialGrid::FindIn(std::vector<Member>& cell,
                                                               uint32_t id) {
  return std::find_if(cell.begin(), cell.end(), [id](const Member& m) { return m.id == id; });
}

void SpatialGrid::Remove(uint32_t id) {
  if (id >= where_.size() || !where_[id].present) return;
  auto& v = cells_[where_[id].key];
  v.erase(FindIn(v, id));
  where_[id].present = false;
  --count_;
}

void SpatialGrid::SetCellSize(double cell_size) {
  cell_ = cell_size > 0 ? cell_size : 1.0;
  std::vector<Where> old = std::move(where_);
  where_.clear();
  cells_.clear();
  count_ = 0;
  for (uint32_t id = 0; id < old.size(); ++id)
    if (old[id].present) Update(id, old[id].p);
}

}  // namespace swarmnet
