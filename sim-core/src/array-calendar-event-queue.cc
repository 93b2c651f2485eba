#include "swarmnet/core/array-calendar-event-queue.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <new>
#include <stdexcept>

namespace swarmnet {

namespace {
constexpr std::align_val_t kLine{64};
}  // namespace

void ArrayCalendarEventQueue::FreeBuckets::operator()(Bucket* b) const {
  ::operator delete(b, kLine);
}

ArrayCalendarEventQueue::ArrayCalendarEventQueue() { Rebuild(shift_, 16); }

bool ArrayCalendarEventQueue::Cancel(EventId id) {
  if (!pool_.Cancel(id)) return false;
  ++stale_;
  if (stale_ > 1024 && stale_ > Size()) Rebuild(shift_, bucket_count_);
  return true;
}

void ArrayCalendarEventQueue::InsertCurrent(const Entry& e) {
  // Descending: the first key smaller than e is where e goes. Keys are
  // unique (the insertion counter is part of them), so there are no ties.
  current_.insert(std::upper_bound(current_.begin(), current_.end(), e, Greater), e);
}

void ArrayCalendarEventQueue::PushHeap(std::vector<Entry>& heap, const Entry& e) {
  heap.push_back(e);
  std::push_heap(heap.begin(), heap.end(), Greater);
}

ArrayCalendarEventQueue::Entry ArrayCalendarEventQueue::PopHeap(std::vector<Entry>& heap) {
  const Entry e = heap.front();
  std::pop_heap(heap.begin(), heap.end(), Greater);
  heap.pop_back();
  return e;
}

void ArrayCalendarEventQueue::Refill() {
  // current_ is empty, so every pending key's day is after today_. The next
  // day to gather is the earliest of the next non-empty bucket's, the
  // earliest overflow key's and the earliest far key's.
  constexpr uint64_t kNone = std::numeric_limits<uint64_t>::max();
  const uint64_t limit = std::min(overflow_.empty() ? kNone : Day(overflow_.front().time),
                                  far_.empty() ? kNone : Day(far_.front().time));
  uint64_t d;
  if (ring_keys_ == 0) {
    if (limit == kNone) throw std::logic_error("ArrayCalendarEventQueue: no event pending");
    d = limit;  // no bucket holds a key: jump
    ++days_visited_;
  } else {
    // A bucket holds a key, so this stops inside the ring.
    d = today_ + 1;
    while (d < limit && count_[static_cast<size_t>(d) & mask_] == 0) ++d;
    days_visited_ += d - today_;
  }
  today_ = d;
  auto take = [this](const Entry& e) {
    ++keys_gathered_;
    if (IsStale(e)) {
      --stale_;
    } else {
      current_.push_back(e);
    }
  };
  // Every key in a bucket has that bucket's one day in (old today_, old
  // today_ + ring), so bucket d holds day d's keys (none if the ring was
  // empty); the rest of day d is in overflow_ or (after a jump) far_.
  const size_t b = static_cast<size_t>(d) & mask_;
  const uint32_t c = count_[b];
  for (uint32_t i = 0; i < c; ++i) take(ring_[b].keys[i]);
  ring_keys_ -= c;
  count_[b] = 0;
  while (!overflow_.empty() && Day(overflow_.front().time) <= today_) take(PopHeap(overflow_));
  while (!far_.empty() && Day(far_.front().time) <= today_) take(PopHeap(far_));
  // The ring's end moved: far keys whose day it now covers move in.
  while (!far_.empty() && Day(far_.front().time) - today_ < bucket_count_) {
    const Entry e = PopHeap(far_);
    if (IsStale(e)) {
      --stale_;
    } else {
      PlaceInRing(Day(e.time), e);
    }
  }
  // Sort descending: by insertion for a few keys (a day holds one or two
  // once adapted), std::sort beyond.
  const size_t n = current_.size();
  if (n <= 16) {
    for (size_t i = 1; i < n; ++i) {
      const Entry e = current_[i];
      size_t j = i;
      for (; j > 0 && Greater(e, current_[j - 1]); --j) current_[j] = current_[j - 1];
      current_[j] = e;
    }
  } else {
    std::sort(current_.begin(), current_.end(), Greater);
  }
}

void ArrayCalendarEventQueue::Adapt(size_t pending) {
  next_check_ = pops_ + std::max<uint64_t>(4096, 2 * static_cast<uint64_t>(pending));
  int shift = static_cast<int>(shift_);
  if (days_visited_ > 0) {
    // Keys per visited day: aim at about 1.5, act when off by 2x.
    const double r = static_cast<double>(keys_gathered_) / static_cast<double>(days_visited_);
    if (r > 3.0) {
      shift -= static_cast<int>(std::ceil(std::log2(r / 1.5)));
    } else if (r < 0.75) {
      shift += r > 0 ? static_cast<int>(std::ceil(std::log2(1.5 / r))) : 4;
    }
    shift = std::clamp(shift, 0, 62);
  }
  days_visited_ = 0;
  keys_gathered_ = 0;
  // Two buckets per pending event: the ring then spans about three mean
  // lead times at the target day length, so few keys wait in far_.
  const size_t want = std::bit_ceil(std::clamp<size_t>(2 * pending, 16, size_t{1} << 24));
  size_t ring = bucket_count_;
  if (want > ring || 4 * want < ring) ring = want;
  if (static_cast<unsigned>(shift) != shift_ || ring != bucket_count_) {
    Rebuild(static_cast<unsigned>(shift), ring);
  }
}

void ArrayCalendarEventQueue::Rebuild(unsigned shift, size_t buckets) {
  scratch_.clear();
  auto keep = [this](const Entry& e) {
    if (!IsStale(e)) scratch_.push_back(e);
  };
  for (const Entry& e : current_) keep(e);
  for (size_t b = 0; b < bucket_count_; ++b) {
    for (uint32_t i = 0; i < count_[b]; ++i) keep(ring_[b].keys[i]);
  }
  for (const Entry& e : overflow_) keep(e);
  for (const Entry& e : far_) keep(e);
  current_.clear();
  overflow_.clear();
  far_.clear();
  ring_keys_ = 0;
  stale_ = 0;
  shift_ = shift;
  if (buckets != bucket_count_) {
    ring_.reset();  // free the old ring before the new one is allocated
    ring_.reset(static_cast<Bucket*>(::operator new(buckets * sizeof(Bucket), kLine)));
    bucket_count_ = buckets;
    mask_ = buckets - 1;
  }
  count_.assign(buckets, 0);
  if (scratch_.empty()) {
    today_ = 0;
    return;
  }
  int64_t earliest = scratch_.front().time;
  for (const Entry& e : scratch_) earliest = std::min(earliest, e.time);
  today_ = Day(earliest);
  for (const Entry& e : scratch_) {
    if (Day(e.time) == today_) {
      current_.push_back(e);
    } else {
      Place(e);
    }
  }
  std::sort(current_.begin(), current_.end(), Greater);
}

void ArrayCalendarEventQueue::Clear() {
  for (const Entry& e : current_) pool_.Discard(e);
  for (size_t b = 0; b < bucket_count_; ++b) {
    for (uint32_t i = 0; i < count_[b]; ++i) pool_.Discard(ring_[b].keys[i]);
  }
  for (const Entry& e : overflow_) pool_.Discard(e);
  for (const Entry& e : far_) pool_.Discard(e);
  current_.clear();
  overflow_.clear();
  far_.clear();
  ring_keys_ = 0;
  std::fill(count_.begin(), count_.end(), uint8_t{0});
  stale_ = 0;
}

}  // namespace swarmnet
