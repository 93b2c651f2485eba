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
  static constexpr uint32_t kEmpty = ~uint32_t{0};

 public:
  // 48 bytes: one number serves both modes, since neither reads the other's.
  struct Entry {
    uint32_t key = kEmpty;  // the receiver's index
    // The value is only a lower bound, enough to know the link was below
    // the delivery floor (PropagationLossModel::LossBoundDb).
    bool lower_bound = false;
    // Set once `value` holds the reusable terms (obstruction reuse on).
    bool has_reusable = false;
    Vec2 tx_at, rx_at;  // where the ends were
    // Without obstruction reuse: the link's loss (dB). With it
    // (WirelessChannelConfig::obstruction_reuse_m): the reusable terms' sum
    // at tx_at, rx_at; the loss itself is formed afresh on every use.
    double value = 0;
  };

  // The entry for (tx, rx), inserted empty-valued if absent; `*found` says
  // which.
  Entry& Find(uint32_t tx, uint32_t rx, bool* found) {
    if (tx >= tables_.size()) tables_.resize(tx + 1);
    return tables_[tx].Find(rx, found, &size_);
  }
  // Makes tx's table exist with its slots, so that Prefetch(tx, .) may be
  // called.
  void Prepare(uint32_t tx) {
    if (tx >= tables_.size()) tables_.resize(tx + 1);
    tables_[tx].Prepare();
  }
  // Starts loading (tx, rx)'s home slot, so that its Find, a few hundred
  // links later, does not wait for memory: a transmitter's table is cold
  // when it next transmits (docs/PERFORMANCE.md). Needs Prepare(tx) first.
  void Prefetch(uint32_t tx, uint32_t rx) const { tables_[tx].Prefetch(rx); }
  size_t Size() const { return size_; }
  // Forgets every entry, keeping the tables' capacity.
  void Clear() {
    for (Table& t : tables_) t.Clear();
    size_ = 0;
  }

 private:
  class Table {
   public:
    Entry& Find(uint32_t rx, bool* found, size_t* total) {
      // Doubles at 3/4 full (it was at 1/2): linear probing still finds most
      // keys in or next to their home slot, and a table holds 3/8 to 3/4 of
      // its slots instead of 1/4 to 1/2. Growing by half instead (any size,
      // 1/2 to 3/4 full) took 20 % less peak memory in a 1-s N = 1 000 run
      // but 7.5 % more time (docs/PERFORMANCE.md, "Where the memory goes").
      if ((size_ + 1) * 4 > slots_.size() * 3) Grow();
      size_t i = Home(rx);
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
        i = (i + 1) & mask_;
      }
    }
    void Prepare() {
      if (slots_.empty()) Grow();
    }
    void Prefetch(uint32_t rx) const {
      const Entry* p = &slots_[Home(rx)];
      // Both lines an entry may straddle (48 bytes, 16-byte aligned).
      const char* last = reinterpret_cast<const char*>(p) + sizeof(Entry) - 1;
#if defined(__x86_64__)
      // GCC 12 (-O2) deleted a __builtin_prefetch here as dead code once
      // inlined into the channel's candidate loop; the asm cannot be.
      asm volatile("prefetcht0 %0" : : "m"(*p));
      asm volatile("prefetcht0 %0" : : "m"(*last));
#else
      __builtin_prefetch(p);
      __builtin_prefetch(last);
#endif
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
    size_t Home(uint32_t rx) const { return Hash(rx) & mask_; }
    void Grow() {
      std::vector<Entry> old = std::move(slots_);
      slots_.assign(old.empty() ? 16 : old.size() * 2, Entry{});
      mask_ = slots_.size() - 1;
      size_ = 0;
      size_t ignored = 0;
      for (const Entry& e : old) {
        if (e.key == kEmpty) continue;
        bool found;
        Find(e.key, &found, &ignored) = e;
      }
    }
    std::vector<Entry> slots_;  // a power of two of them
    size_t mask_ = 0;           // slots_.size() - 1
    size_t size_ = 0;
  };
  std::vector<Table> tables_;
  size_t size_ = 0;
};

static_assert(sizeof(LinkLossCache::Entry) == 48, "the memory figures assume 48-byte entries");

}  // namespace swarmnet
