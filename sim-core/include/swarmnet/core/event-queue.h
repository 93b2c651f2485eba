// The pending-event set: a 4-ary implicit min-heap of (time, sequence) keys
// over the callback slots of an EventSlotPool, with lazy cancellation.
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
// - Slots, keys, the FIFO order of equal times and EventIds come from
//   EventSlotPool (event-slot-pool.h), shared with CalendarEventQueue.
#pragma once

#include <cstddef>
#include <cstdint>
#include <new>
#include <utility>
#include <vector>

#include "swarmnet/core/event-id.h"
#include "swarmnet/core/event-slot-pool.h"
#include "swarmnet/core/time.h"

namespace swarmnet {

// kArity children per node: 4 (EventQueue, the default) puts a node's
// children on one cache line; 8 (EightAryEventQueue, measured in
// docs/PERFORMANCE.md) on two, with a third fewer levels.
template <size_t kArity>
class HeapEventQueue {
 public:
  using Callback = EventSlotPool::Callback;

  HeapEventQueue() = default;
  HeapEventQueue(const HeapEventQueue&) = delete;
  HeapEventQueue& operator=(const HeapEventQueue&) = delete;

  template <class F>
  [[gnu::always_inline]] EventId Insert(Time t, F&& f) {
    const EventKey k = pool_.Acquire(t, std::forward<F>(f));
    HeapPush(Entry{k});
    return EventSlotPool::IdOf(k);
  }

  // Returns true if the event was pending and is now cancelled.
  bool Cancel(EventId id);
  bool IsPending(EventId id) const { return pool_.IsPending(id); }

  bool Empty() const { return pool_.Pending() == 0; }
  size_t Size() const { return pool_.Pending(); }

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
    pool_.Run(top, before_run);
  }

  // Destroys all pending callbacks (releasing what they capture).
  void Clear();

  // Heap keys including stale (cancelled) ones; for tests and benchmarks.
  size_t HeapSizeForTesting() const { return HeapSize(); }

 private:
  // The 16-byte key, aligned so that a group of four is one cache line.
  struct alignas(16) Entry : EventKey {};
  static bool Less(const Entry& a, const Entry& b) { return EventKey::Less(a, b); }
  // Heap entry i is heap_[kPad + i]: the children of i, 4i+1..4i+4, are then
  // heap_[4(i+1)..4(i+1)+3], bytes 64(i+1).. of a 64-byte aligned buffer
  // (8-ary: bytes 128(i+1).., two whole lines).
  static constexpr size_t kPad = kArity - 1;
  static_assert(sizeof(Entry) * kArity % 64 == 0, "a group of children fills whole cache lines");
  // Index of the least of h[first .. first + k), branch-free (a tree of
  // selects): with random times a branchy minimum mispredicts half the time.
  template <size_t k>
  [[gnu::always_inline]] static size_t MinOf(const Entry* h, size_t first) {
    if constexpr (k == 1) {
      return first;
    } else {
      const size_t a = MinOf<k / 2>(h, first);
      const size_t b = MinOf<k / 2>(h, first + k / 2);
      return Less(h[b], h[a]) ? b : a;
    }
  }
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

  void DropStaleTop() {
    while (pool_.IsStale(Top())) {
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
  void SiftDown(size_t i);
  void PurgeStale();

  EventSlotPool pool_;
  std::vector<Entry, CacheLineAllocator<Entry>> heap_ =
      std::vector<Entry, CacheLineAllocator<Entry>>(kPad);
  size_t stale_ = 0;
};

// The default: its children groups are one cache line each.
using EventQueue = HeapEventQueue<4>;
using EightAryEventQueue = HeapEventQueue<8>;
extern template class HeapEventQueue<4>;
extern template class HeapEventQueue<8>;

}  // namespace swarmnet
