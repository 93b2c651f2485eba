// An alternative pending-event set with the interface of EventQueue: a
// calendar queue (after Brown 1988) over the same EventSlotPool (slots,
// (time, insertion order) keys, lazy cancellation), so it pops in exactly
// the same order (earliest first, equal times FIFO).
//
// Layout (measurements and the reason it is not the default in
// docs/PERFORMANCE.md, section "Event queue: the hold model"):
// - Time is cut into days of 2^shift ns. A ring of `bucket_count` buckets
//   holds the days (today, today + bucket_count): each bucket is an unsorted
//   singly linked list of 24-byte nodes in one pool, so an insertion is O(1)
//   and allocates nothing once the pool has grown to the population.
// - Today's keys are kept sorted (descending, popped from the back) in
//   `current_`; a key inserted for today or earlier goes there by binary
//   search. Keys beyond the ring wait in a binary min-heap (`far_`) and move
//   into the ring as its end advances.
// - When today is used up, the next non-empty day's list is gathered into
//   `current_` and sorted (empty days are stepped over in one loop; up to 16
//   keys by insertion). If the ring is empty, today jumps to the earliest
//   far key's day.
// - Every max(4096, 2 x pending) pops the queue compares the keys per visited
//   day with its target (about 1.5) and the ring with the population (two
//   buckets per pending event, rounded to a power of two) and rebuilds with
//   a new day length or ring size if they are off by 2x or more. Stale keys
//   of cancelled events are skipped where met and purged (by a rebuild) when
//   they outnumber live ones, as in EventQueue.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "swarmnet/core/event-id.h"
#include "swarmnet/core/event-slot-pool.h"
#include "swarmnet/core/time.h"

namespace swarmnet {

class CalendarEventQueue {
 public:
  using Callback = EventSlotPool::Callback;

  CalendarEventQueue();
  CalendarEventQueue(const CalendarEventQueue&) = delete;
  CalendarEventQueue& operator=(const CalendarEventQueue&) = delete;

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
  size_t KeyCountForTesting() const { return current_.size() + bucket_keys_ + far_.size(); }
  unsigned DayShiftForTesting() const { return shift_; }
  size_t BucketCountForTesting() const { return heads_.size(); }

 private:
  using Entry = EventKey;
  static bool Less(const Entry& a, const Entry& b) { return EventKey::Less(a, b); }
  static bool Greater(const Entry& a, const Entry& b) { return EventKey::Less(b, a); }
  struct Node {
    Entry e;
    uint32_t next;
  };
  static constexpr uint32_t kNil = 0xffffffffu;
  bool IsStale(const Entry& e) const { return pool_.IsStale(e); }

  // Day number of a time: offset binary, so that negative times order too.
  uint64_t Day(int64_t t) const {
    return (static_cast<uint64_t>(t) ^ (uint64_t{1} << 63)) >> shift_;
  }

  [[gnu::always_inline]] void Place(const Entry& e) {
    const uint64_t d = Day(e.time);
    if (d <= today_) {
      InsertCurrent(e);
    } else if (d - today_ < heads_.size()) {
      PushBucket(static_cast<size_t>(d) & mask_, e);
    } else {
      PushFar(e);
    }
  }
  void PushBucket(size_t b, const Entry& e) {
    uint32_t n = free_node_;
    if (n != kNil) {
      free_node_ = nodes_[n].next;
      nodes_[n] = Node{e, heads_[b]};
    } else {
      n = static_cast<uint32_t>(nodes_.size());
      nodes_.push_back(Node{e, heads_[b]});
    }
    heads_[b] = n;
    ++bucket_keys_;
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
  void PushFar(const Entry& e);
  void Refill();
  // pending: live events not counting the one being popped.
  void Adapt(size_t pending);
  void Rebuild(unsigned shift, size_t buckets);

  EventSlotPool pool_;
  // Days [0, today_] are in current_, (today_, today_ + ring) in the ring.
  uint64_t today_ = 0;
  unsigned shift_ = 10;  // 1.024 us days until the first adaptation
  size_t mask_ = 0;
  std::vector<Entry> current_;  // sorted descending
  std::vector<uint32_t> heads_;
  std::vector<Node> nodes_;
  uint32_t free_node_ = kNil;
  size_t bucket_keys_ = 0;
  std::vector<Entry> far_;      // min-heap
  std::vector<Entry> scratch_;  // for rebuilds
  // Adaptation statistics since the last check.
  uint64_t pops_ = 0;
  uint64_t next_check_ = 4096;
  uint64_t days_visited_ = 0;
  uint64_t keys_gathered_ = 0;
  size_t stale_ = 0;
};

}  // namespace swarmnet
