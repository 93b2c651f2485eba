// A calendar queue whose buckets are contiguous arrays of keys (issue #16,
// "The event engine at its limit"): the interface of EventQueue over the
// same EventSlotPool (slots, (time, insertion order) keys, lazy
// cancellation), so it pops in exactly the same order (earliest first, equal
// times FIFO) as the heap and CalendarEventQueue.
//
// Where CalendarEventQueue keeps a day's keys in a linked list of nodes
// spread over a pool (a dependent cache miss per key at N = 10^6), here:
// - Time is cut into days of 2^shift ns; a ring of `bucket_count` buckets
//   holds the days (today, today + bucket_count). A bucket is one 64-byte
//   cache line of up to four 16-byte keys, unsorted, and its fill count is
//   one byte in a separate array. The callbacks stay in the pool's slots.
//   Visiting the days walks the ring in address order; inserting writes
//   one line.
// - Today's keys are sorted (descending, popped from the back) in
//   `current_`; a key for today or earlier goes there by binary search.
// - A key whose bucket is full waits in a binary min-heap (`overflow_`), a
//   key whose day is beyond the ring in another (`far_`); far keys move
//   into the ring as its end advances. A day is gathered from its bucket
//   and from the overflow keys of that day.
// - Every max(4096, 2 x pending) pops the day length is set so that about
//   1.5 keys fall in a visited day (few buckets overflow at that fill), and
//   the ring to two buckets per pending event (about three mean lead times
//   of the hold model), rebuilding if either is off by 2x or more. Stale
//   keys of cancelled events are skipped where met and purged by a rebuild
//   when they outnumber live ones.
// Measurements: docs/PERFORMANCE.md, "Event queue: the hold model".
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "swarmnet/core/event-id.h"
#include "swarmnet/core/event-slot-pool.h"
#include "swarmnet/core/time.h"

namespace swarmnet {

class ArrayCalendarEventQueue {
 public:
  using Callback = EventSlotPool::Callback;

  ArrayCalendarEventQueue();
  ArrayCalendarEventQueue(const ArrayCalendarEventQueue&) = delete;
  ArrayCalendarEventQueue& operator=(const ArrayCalendarEventQueue&) = delete;

  template <class F>
  [[gnu::always_inline]] EventId Insert(Time t, F&& f) {
    const EventKey k = pool_.Acquire(t, std::forward<F>(f));
    Place(k);
    return EventSlotPool::IdOf(k);
  }

  bool Cancel(EventId id);
  bool IsPending(EventId id) const { return pool_.IsPending(id); }

  bool Empty() const { return pool_.Pending() == 0; }
  size_t Size() const { return pool_.Pending(); }

  // Time of the earliest live event; the queue must not be empty.
  Time NextTime() {
    EnsureCurrent();
    return Time::FromNanoSeconds(current_.back().time);
  }

  // As EventQueue::PopAndRun: the callback runs in its slot, which is
  // released after it returns.
  template <class BeforeRun>
  void PopAndRun(BeforeRun&& before_run) {
    EnsureCurrent();
    const Entry top = current_.back();
    current_.pop_back();
    if (++pops_ == next_check_) [[unlikely]]
      Adapt(Size() - 1);
    pool_.Run(top, before_run);
  }

  void Clear();

  // Keys held including stale ones, the day length and the ring size; for
  // tests and benchmarks.
  size_t KeyCountForTesting() const {
    return current_.size() + ring_keys_ + overflow_.size() + far_.size();
  }
  unsigned DayShiftForTesting() const { return shift_; }
  size_t BucketCountForTesting() const { return bucket_count_; }

 private:
  using Entry = EventKey;
  static bool Greater(const Entry& a, const Entry& b) { return EventKey::Less(b, a); }
  static constexpr uint32_t kPerBucket = 4;
  struct alignas(64) Bucket {
    Entry keys[kPerBucket];
  };
  static_assert(sizeof(Bucket) == 64);
  struct FreeBuckets {
    void operator()(Bucket* b) const;
  };
  bool IsStale(const Entry& e) const { return pool_.IsStale(e); }

  // Day number of a time: offset binary, so that negative times order too.
  uint64_t Day(int64_t t) const {
    return (static_cast<uint64_t>(t) ^ (uint64_t{1} << 63)) >> shift_;
  }

  [[gnu::always_inline]] void Place(const Entry& e) {
    const uint64_t d = Day(e.time);
    if (d <= today_) {
      InsertCurrent(e);
      return;
    }
    if (d - today_ < bucket_count_) {
      PlaceInRing(d, e);
    } else {
      PushHeap(far_, e);
    }
  }
  // A key of day d in (today_, today_ + ring): into its bucket, or into
  // overflow_ if the bucket is full.
  [[gnu::always_inline]] void PlaceInRing(uint64_t d, const Entry& e) {
    const size_t b = static_cast<size_t>(d) & mask_;
    const uint8_t c = count_[b];
    if (c < kPerBucket) [[likely]] {
      ring_[b].keys[c] = e;
      count_[b] = static_cast<uint8_t>(c + 1);
      ++ring_keys_;
      return;
    }
    PushHeap(overflow_, e);
  }
  void EnsureCurrent() {
    for (;;) {
      if (current_.empty()) {
        Refill();
      } else if (IsStale(current_.back())) {
        current_.pop_back();
        --stale_;
      } else {
        return;
      }
    }
  }
  void InsertCurrent(const Entry& e);
  static void PushHeap(std::vector<Entry>& heap, const Entry& e);
  static Entry PopHeap(std::vector<Entry>& heap);
  void Refill();
  // pending: live events not counting the one being popped.
  void Adapt(size_t pending);
  void Rebuild(unsigned shift, size_t buckets);

  EventSlotPool pool_;
  // Days [0, today_] are in current_, (today_, today_ + ring) in the ring
  // or in overflow_, later days in far_ (and, until the ring's end passes
  // them, some of the ring's days too).
  uint64_t today_ = 0;
  unsigned shift_ = 10;  // 1.024 us days until the first adaptation
  size_t bucket_count_ = 0;
  size_t mask_ = 0;
  std::unique_ptr<Bucket[], FreeBuckets> ring_;
  std::vector<uint8_t> count_;
  size_t ring_keys_ = 0;
  std::vector<Entry> current_;   // sorted descending
  std::vector<Entry> overflow_;  // min-heap
  std::vector<Entry> far_;       // min-heap
  std::vector<Entry> scratch_;   // for rebuilds
  // Adaptation statistics since the last check.
  uint64_t pops_ = 0;
  uint64_t next_check_ = 4096;
  uint64_t days_visited_ = 0;
  uint64_t keys_gathered_ = 0;
  size_t stale_ = 0;
};

}  // namespace swarmnet
