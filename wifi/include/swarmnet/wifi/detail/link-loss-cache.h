// Per-link loss memo for the channel: (tx index, rx index) -> the loss last
// computed and the two positions it was computed at.
//
// One small open-addressing table (linear probing, one flat array) per
// transmitter: a transmission looks up every candidate receiver of one
// transmitter, so its lookups stay in that transmitter's few kilobytes
// instead of jumping around one table of all N x neighbours links (tens of
// megabytes at 400 nodes, a cache miss per lookup; docs/PERFORMANCE.md). A
// node-based std::unordered_map was slower still (it dominated broadcast
// delivery in 10 000-node networks).
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "swarmnet/core/geometry/vec2.h"

namespace swarmnet {

class LinkLossCache {
 public:
  struct Entry {
    uint32_t key = kEmpty;  // the receiver's index
    // loss_db is only a lower bound of the link's loss, enough to know the
    // link was below the delivery floor (PropagationLossModel::LossBoundDb).
    bool lower_bound = false;
    // With obstruction reuse on (WirelessChannelConfig::obstruction_reuse_m):
    // reusable_db holds the reusable terms' sum at tx, rx.
    bool has_reusable = false;
    Vec2 tx_at, rx_at;  // where the ends were
    double loss_db = 0;
    double reusable_db = 0;
  };

  // The entry for (tx, rx), inserted empty-valued if absent; `*found` says
  // which.
  Entry& Find(uint32_t tx, uint32_t rx, bool* found) {
    if (tx >= tables_.size()) tables_.resize(tx + 1);
    return tables_[tx].Find(rx, found, &size_);
  }
  size_t Size() const { return size_; }
  // Forgets every entry, keeping the tables' capacity.
  void Clear() {
    for (Table& t : tables_) t.Clear();
    size_ = 0;
  }

 private:
  static constexpr uint32_t kEmpty = ~uint32_t{0};
  class Table {
   public:
    Entry& Find(uint32_t rx, bool* found, size_t* total) {
      if ((size_ + 1) * 2 > slots_.size()) Grow();
      size_t i = Hash(rx) & (slots_.size() - 1);
      for (;;) {
        Entry& e = slots_[i];
        if (e.key == rx) {
          *found = true;
          return e;
        }
        if (e.key == kEmpty) {
          e.key = rx;
          ++size_;
          ++*total;
          *found = false;
          return e;
        }
        i = (i + 1) & (slots_.size() - 1);
      }
    }
    void Clear() {
      std::fill(slots_.begin(), slots_.end(), Entry{});
      size_ = 0;
    }

   private:
    static uint32_t Hash(uint32_t k) {
      k ^= k >> 16;
      k *= 0x7feb352du;
      k ^= k >> 15;
      return k;
    }
    void Grow() {
      std::vector<Entry> old = std::move(slots_);
      slots_.assign(old.empty() ? 16 : old.size() * 2, Entry{});
      size_ = 0;
      size_t ignored = 0;
      for (const Entry& e : old) {
        if (e.key == kEmpty) continue;
        bool found;
        Find(e.key, &found, &ignored) = e;
      }
    }
    std::vector<Entry> slots_;
    size_t size_ = 0;
  };
  std::vector<Table> tables_;
  size_t size_ = 0;
};

}  // namespace swarmnet
