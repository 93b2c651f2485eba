// Per-link loss memo for the channel: (tx index, rx index) -> the loss last
// computed and the two positions it was computed at. An open-addressing
// table with linear probing in one flat array: a lookup is usually one cache
// line, where a node-based std::unordered_map costs two or three misses (it
// dominated broadcast delivery in 10 000-node networks; docs/PERFORMANCE.md).
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "swarmnet/core/geometry/vec2.h"

namespace swarmnet {

class LinkLossCache {
 public:
  struct Entry {
    uint64_t key = kEmpty;
    Vec2 tx, rx;
    double loss_db = 0;
    // loss_db is only a lower bound of the link's loss, enough to know the
    // link was below the delivery floor (PropagationLossModel::LossBoundDb).
    bool lower_bound = false;
  };

  // The entry for (tx, rx), inserted empty-valued (key set, positions NaN)
  // if absent; `*found` says which.
  Entry& Find(uint32_t tx, uint32_t rx, bool* found) {
    if ((size_ + 1) * 2 > slots_.size()) Grow();
    const uint64_t key = (static_cast<uint64_t>(tx) << 32) | rx;
    size_t i = Hash(key) & (slots_.size() - 1);
    for (;;) {
      Entry& e = slots_[i];
      if (e.key == key) {
        *found = true;
        return e;
      }
      if (e.key == kEmpty) {
        e.key = key;
        ++size_;
        *found = false;
        return e;
      }
      i = (i + 1) & (slots_.size() - 1);
    }
  }
  size_t Size() const { return size_; }
  // Forgets every entry, keeping the table's capacity.
  void Clear() {
    std::fill(slots_.begin(), slots_.end(), Entry{});
    size_ = 0;
  }

 private:
  static constexpr uint64_t kEmpty = ~uint64_t{0};
  static uint64_t Hash(uint64_t k) {
    k ^= k >> 33;
    k *= 0xff51afd7ed558ccdull;
    k ^= k >> 33;
    return k;
  }
  void Grow() {
    std::vector<Entry> old = std::move(slots_);
    slots_.assign(old.empty() ? 64 : old.size() * 2, Entry{});
    size_ = 0;
    for (const Entry& e : old) {
      if (e.key == kEmpty) continue;
      bool found;
      Entry& n = Find(static_cast<uint32_t>(e.key >> 32), static_cast<uint32_t>(e.key), &found);
      n = e;
    }
  }
  std::vector<Entry> slots_;
  size_t size_ = 0;
};

}  // namespace swarmnet
