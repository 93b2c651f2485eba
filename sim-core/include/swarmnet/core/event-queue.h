// The pending-event set: a 4-ary implicit min-heap of (time, sequence) keys
// over a slab of callback slots, with lazy cancellation.
//
// Why this shape (measurements in docs/PERFORMANCE.md, alternatives kept in
// bench/event-queue-bench.cc):
// - Heap entries are 16-byte keys; callbacks stay put in stable slots, so
//   sifting moves small structs only and callbacks run in place.
// - A 4-ary heap is half as deep as a binary one, and its four children share
//   a cache line, which beats binary heaps and tree maps for the hold model.
//   The key array starts on a 64-byte boundary with three padding keys in
//   front, so that each group of four children is exactly one cache line
//   (without the padding every group straddled two).
// - Cancel frees the slot at once and leaves a stale key in the heap that is
//   skipped when popped (its order key no longer matches the slot's). Stale keys
//   are purged when they outnumber live ones, bounding memory.
// - The sequence number is a global insertion counter, so equal times pop in
//   scheduling order (FIFO) and an EventId can never alias a reused slot.
#pragma once

#include <bit>
#include <cassert>
#include <cstdint>
#include <cstring>
#include <memory>
#include <new>
#include <utility>
#include <vector>

#include "swarmnet/core/event-id.h"
#include "swarmnet/core/inline-function.h"
#include "swarmnet/core/time.h"

namespace swarmnet {

class EventQueue {
 public:
  // 48 bytes of captures inline: `this`, a Packet and a few scalars.
  using Callback = InlineFunction<void(), 48>;

  EventQueue() = default;
  EventQueue(const EventQueue&) = delete;
  EventQueue& operator=(const EventQueue&) = delete;

  template <class F>
  [[gnu::always_inline]] EventId Insert(Time t, F&& f) {
    if (last_seq_ == kMaxSeq) [[unlikely]]
      ThrowTooMany();
    const uint32_t slot = AllocSlot();
    Slot& s = SlotAt(slot);
    s.fn = Callback(std::forward<F>(f));
    s.order = (++last_seq_ << kSlotBits) | slot;
    HeapPush(Entry{s.order, t.NanoSeconds()});
    ++live_;
    return EventId{slot, s.order};
  }

  // Returns true if the event was pending and is now cancelled.
  bool Cancel(EventId id);
  bool IsPending(EventId id) const {
    return id.seq != 0 && id.slot < slot_count_ && SlotAt(id.slot).order == id.seq;
  }

  bool Empty() const { return live_ == 0; }
  size_t Size() const { return live_; }

  // Time of the earliest live event; the queue must not be empty.
  Time NextTime() {
    DropStaleTop();
    return Time::FromNanoSeconds(Top().time);
  }

  // Removes the earliest live event and runs it. The callback runs in its
  // slot (no move); the slot is released only after it returns, so the
  // callback may schedule or cancel freely. Returns its time.
  template <class BeforeRun>
  void PopAndRun(BeforeRun&& before_run) {
    DropStaleTop();
    const Entry top = Top();
    HeapPop();
    --live_;
    Slot& s = SlotAt(top.Slot());
    s.order = 0;  // no longer pending, even while it runs
    before_run(Time::FromNanoSeconds(top.time));
    s.fn();
    s.fn.Reset();
    free_.push_back(top.Slot());
  }

  // Destroys all pending callbacks (releasing what they capture).
  void Clear();

  // Heap keys including stale (cancelled) ones; for tests and benchmarks.
  size_t HeapSizeForTesting() const { return HeapSize(); }

 private:
  // 16 bytes: `order` = insertion counter << kSlotBits | slot. Laid out so
  // that, read as one little-endian signed 128-bit integer, the entry
  // compares as (time, insertion order): a single branch-free comparison.
  struct alignas(16) Entry {
    uint64_t order;
    int64_t time;
    uint32_t Slot() const { return static_cast<uint32_t>(order & kSlotMask); }
  };
  static bool Less(const Entry& a, const Entry& b) {
    Int128 x, y;
    std::memcpy(&x, &a, sizeof x);
    std::memcpy(&y, &b, sizeof y);
    return x < y;
  }
  struct Slot {
    Callback fn;
    uint64_t order = 0;  // heap order key of the pending event using it, 0 when free
  };
  __extension__ using Int128 = __int128;
  static_assert(std::endian::native == std::endian::little, "Entry layout assumes little endian");
  // Up to 2^24 (16.7 million) events pending at once and 2^40 (1.1e12)
  // insertions per simulation; exceeding either throws std::length_error.
  static constexpr unsigned kSlotBits = 24;
  static constexpr uint64_t kSlotMask = (uint64_t{1} << kSlotBits) - 1;
  static constexpr uint64_t kMaxSeq = (uint64_t{1} << (64 - kSlotBits)) - 1;
  static constexpr uint32_t kChunkBits = 10;  // 1024 slots per chunk
  static constexpr uint32_t kChunkSize = 1u << kChunkBits;
  static constexpr size_t kArity = 4;
  // Heap entry i is heap_[kPad + i]: the children of i, 4i+1..4i+4, are then
  // heap_[4(i+1)..4(i+1)+3], bytes 64(i+1).. of a 64-byte aligned buffer.
  static constexpr size_t kPad = kArity - 1;
  static_assert(sizeof(Entry) * kArity == 64, "a group of children fills one cache line");
  template <class T>
  struct CacheLineAllocator {
    using value_type = T;
    CacheLineAllocator() = default;
    template <class U>
    CacheLineAllocator(const CacheLineAllocator<U>&) {}
    T* allocate(size_t n) {
      return static_cast<T*>(::operator new (n * sizeof(T), std::align_val_t{64}));
    }
    void deallocate(T* p, size_t n) { ::operator delete (p, n * sizeof(T), std::align_val_t{64}); }
    friend bool operator==(const CacheLineAllocator&, const CacheLineAllocator&) { return true; }
  };
  Entry* Heap() { return heap_.data() + kPad; }
  size_t HeapSize() const { return heap_.size() - kPad; }
  const Entry& Top() const { return heap_[kPad]; }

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

  bool IsStale(const Entry& e) const { return SlotAt(e.Slot()).order != e.order; }
  void DropStaleTop() {
    while (IsStale(Top())) {
      HeapPop();
      --stale_;
    }
  }

  [[gnu::always_inline]] void HeapPush(Entry e) {
    size_t i = HeapSize();
    heap_.push_back(e);
    Entry* h = Heap();
    while (i > 0) {
      const size_t parent = (i - 1) / kArity;
      if (!Less(e, h[parent])) break;
      h[i] = h[parent];
      i = parent;
    }
    h[i] = e;
  }
  void HeapPop();
  [[noreturn]] static void ThrowTooMany();
  void SiftDown(size_t i);
  void PurgeStale();

  std::vector<Entry, CacheLineAllocator<Entry>> heap_ =
      std::vector<Entry, CacheLineAllocator<Entry>>(kPad);
  std::vector<std::unique_ptr<Slot[]>> chunks_;
  std::vector<uint32_t> free_;
  uint32_t slot_count_ = 0;
  uint64_t last_seq_ = 0;
  size_t live_ = 0;
  size_t stale_ = 0;
};

}  // namespace swarmnet
