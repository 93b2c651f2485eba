// The half of a pending-event set that does not order anything: stable slots
// holding the callbacks, the (time, insertion order) keys that name them, and
// lazy cancellation. EventQueue (the 4-ary heap) and CalendarEventQueue keep
// one each and order only keys; sharing this class is what makes them pop in
// exactly the same order and hand out the same EventIds (issue #16, D3).
//
// - A key is 16 bytes: `order` = insertion counter << kSlotBits | slot, and
//   the time. Read as one little-endian signed 128-bit integer it compares as
//   (time, insertion order): equal times pop in scheduling order (FIFO).
// - Callbacks stay put in chunks of 1024 slots, so queues move keys only and
//   a callback runs in place. Freed slots are reused last in, first out.
// - A slot remembers the order key of the event using it (0 when free).
//   Cancel frees the slot at once; the queue's copy of the key is then stale
//   (the slot's order no longer matches) and is skipped where the queue
//   meets it. Insertion counters are never reused, so an EventId cannot
//   alias a later event in the same slot.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <memory>
#include <utility>
#include <vector>

#include "swarmnet/core/event-id.h"
#include "swarmnet/core/inline-function.h"
#include "swarmnet/core/time.h"

namespace swarmnet {

// One pending event as a queue sees it; field order matters (see Less).
struct EventKey {
  uint64_t order;
  int64_t time;

  static constexpr unsigned kSlotBits = 24;
  static constexpr uint64_t kSlotMask = (uint64_t{1} << kSlotBits) - 1;
  uint32_t Slot() const { return static_cast<uint32_t>(order & kSlotMask); }

  // (time, order) as one signed 128-bit integer: a branch-free comparison.
  static bool Less(const EventKey& a, const EventKey& b) {
    Int128 x, y;
    std::memcpy(&x, &a, sizeof x);
    std::memcpy(&y, &b, sizeof y);
    return x < y;
  }
  static bool Greater(const EventKey& a, const EventKey& b) { return Less(b, a); }

 private:
  __extension__ using Int128 = __int128;
  static_assert(std::endian::native == std::endian::little,
                "EventKey layout assumes little endian");
};
static_assert(sizeof(EventKey) == 16);

class EventSlotPool {
 public:
  // 48 bytes of captures inline: `this`, a Packet and a few scalars.
  using Callback = InlineFunction<void(), 48>;

  EventSlotPool() = default;
  EventSlotPool(const EventSlotPool&) = delete;
  EventSlotPool& operator=(const EventSlotPool&) = delete;

  // Stores the callback in a free slot and returns the new event's key.
  // Up to 2^24 (16.7 million) events pending at once and 2^40 (1.1e12)
  // insertions per pool; exceeding either throws std::length_error.
  template <class F>
  [[gnu::always_inline]] EventKey Acquire(Time t, F&& f) {
    if (last_seq_ == kMaxSeq) [[unlikely]]
      ThrowTooMany();
    const uint32_t slot = AllocSlot();
    Slot& s = SlotAt(slot);
    s.fn = Callback(std::forward<F>(f));
    s.order = (++last_seq_ << EventKey::kSlotBits) | slot;
    ++pending_;
    return EventKey{s.order, t.NanoSeconds()};
  }
  static EventId IdOf(const EventKey& k) { return EventId{k.Slot(), k.order}; }

  bool IsPending(EventId id) const {
    return id.seq != 0 && id.slot < slot_count_ && SlotAt(id.slot).order == id.seq;
  }
  // The key's event was cancelled (or has run): the queue should drop it.
  bool IsStale(const EventKey& k) const { return SlotAt(k.Slot()).order != k.order; }

  // Frees the slot of a pending event; false if it was not pending.
  bool Cancel(EventId id) {
    if (!IsPending(id)) return false;
    Free(id.slot);
    --pending_;
    return true;
  }

  // Runs the live event of `k` in its slot: not pending any more while it
  // runs (before_run first, with its time), the slot freed after it returns,
  // so the callback may schedule and cancel freely.
  template <class BeforeRun>
  [[gnu::always_inline]] void Run(const EventKey& k, BeforeRun&& before_run) {
    const uint32_t slot = k.Slot();
    Slot& s = SlotAt(slot);
    s.order = 0;
    --pending_;
    before_run(Time::FromNanoSeconds(k.time));
    s.fn();
    s.fn.Reset();
    free_.push_back(slot);
  }

  // Starts loading the slot of `k` (the event a queue will run next), so
  // that the cache miss of a slot last touched long ago overlaps with the
  // event running now instead of stalling the next pop.
  void Prefetch(const EventKey& k) const { __builtin_prefetch(&SlotAt(k.Slot())); }

  // Destroys the callback of `k` if it is live (for Clear).
  void Discard(const EventKey& k) {
    if (IsStale(k)) return;
    Free(k.Slot());
    --pending_;
  }

  size_t Pending() const { return pending_; }

 private:
  // One cache line per slot: the callback's 48 bytes, its operations
  // pointer and the order key are 64 bytes, and the chunks are allocated on
  // 64-byte boundaries, so running an event touches one line, not two.
  struct alignas(64) Slot {
    Callback fn;
    uint64_t order = 0;  // key order of the pending event using it, 0 when free
  };
  static constexpr uint64_t kMaxSeq = (uint64_t{1} << (64 - EventKey::kSlotBits)) - 1;
  static constexpr uint32_t kChunkBits = 10;  // 1024 slots per chunk
  static constexpr uint32_t kChunkSize = 1u << kChunkBits;

  Slot& SlotAt(uint32_t i) { return chunks_[i >> kChunkBits][i & (kChunkSize - 1)]; }
  const Slot& SlotAt(uint32_t i) const { return chunks_[i >> kChunkBits][i & (kChunkSize - 1)]; }

  // The hot path (a free slot) inline, the growth out of line: with the
  // growth inline GCC stopped inlining the insertion into callers.
  [[gnu::always_inline]] uint32_t AllocSlot() {
    if (!free_.empty()) [[likely]] {
      const uint32_t s = free_.back();
      free_.pop_back();
      return s;
    }
    return NewSlot();
  }
  uint32_t NewSlot();
  static_assert(sizeof(Callback) + sizeof(uint64_t) == 64, "a slot fills one cache line");
  void Free(uint32_t slot) {
    Slot& s = SlotAt(slot);
    s.order = 0;
    s.fn.Reset();
    free_.push_back(slot);
  }
  [[noreturn]] static void ThrowTooMany();

  std::vector<std::unique_ptr<Slot[]>> chunks_;
  std::vector<uint32_t> free_;
  uint32_t slot_count_ = 0;
  uint64_t last_seq_ = 0;
  size_t pending_ = 0;
};

}  // namespace swarmnet
