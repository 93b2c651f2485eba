#include "swarmnet/core/calendar-event-queue.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>

namespace swarmnet {

CalendarEventQueue::CalendarEventQueue() : mask_(15), heads_(16, kNil) {}

bool CalendarEventQueue::Cancel(EventId id) {
  if (!pool_.Cancel(id)) return false;
  ++stale_;
  if (stale_ > 1024 && stale_ > Size()) Rebuild(shift_, heads_.size());
  return true;
}

void CalendarEventQueue::InsertCurrent(const Entry& e) {
  // Descending: the first key smaller than e is where e goes. Keys are
  // unique (the insertion counter is part of them), so there are no ties.
  current_.insert(std::upper_bound(current_.begin(), current_.end(), e, Greater), e);
}

void CalendarEventQueue::PushFar(const Entry& e) {
  far_.push_back(e);
  std::push_heap(far_.begin(), far_.end(), Greater);
}

void CalendarEventQueue::Refill() {
  if (bucket_keys_ == 0) {
    if (far_.empty()) throw std::logic_error("CalendarEventQueue: no event pending");
    today_ = Day(far_.front().time);  // the ring is empty: jump
    ++days_visited_;
  } else {
    // Step over empty days here rather than one call per day: the ring holds
    // a key, so the next non-empty day is inside it, before any far key's.
    do {
      ++today_;
      ++days_visited_;
    } while (heads_[static_cast<size_t>(today_) & mask_] == kNil);
  }
  // The ring's end moved: far keys whose day it now covers move in. Every
  // far key's day is >= today_ (it was >= the ring's end when it was placed).
  const size_t ring = heads_.size();
  while (!far_.empty() && Day(far_.front().time) - today_ < ring) {
    const Entry e = far_.front();
    std::pop_heap(far_.begin(), far_.end(), Greater);
    far_.pop_back();
    if (IsStale(e)) {
      --stale_;
      continue;
    }
    PushBucket(static_cast<size_t>(Day(e.time)) & mask_, e);
  }
  // Gather today's list into current_ and sort it descending: by insertion
  // for a few keys (a day holds one or two once adapted, where std::sort's
  // set-up cost more than the sorting), std::sort beyond.
  const size_t b = static_cast<size_t>(today_) & mask_;
  for (uint32_t n = heads_[b]; n != kNil;) {
    Node& x = nodes_[n];
    const uint32_t next = x.next;
    ++keys_gathered_;
    if (IsStale(x.e)) {
      --stale_;
    } else {
      current_.push_back(x.e);
    }
    x.next = free_node_;
    free_node_ = n;
    n = next;
    --bucket_keys_;
  }
  heads_[b] = kNil;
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

void CalendarEventQueue::Adapt(size_t pending) {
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
  size_t ring = heads_.size();
  if (want > ring || 4 * want < ring) ring = want;
  if (static_cast<unsigned>(shift) != shift_ || ring != heads_.size()) {
    Rebuild(static_cast<unsigned>(shift), ring);
  }
}

void CalendarEventQueue::Rebuild(unsigned shift, size_t buckets) {
  scratch_.clear();
  auto keep = [this](const Entry& e) {
    if (!IsStale(e)) scratch_.push_back(e);
  };
  for (const Entry& e : current_) keep(e);
  for (uint32_t head : heads_) {
    for (uint32_t n = head; n != kNil; n = nodes_[n].next) keep(nodes_[n].e);
  }
  for (const Entry& e : far_) keep(e);
  current_.clear();
  far_.clear();
  nodes_.clear();
  free_node_ = kNil;
  bucket_keys_ = 0;
  stale_ = 0;
  shift_ = shift;
  heads_.assign(buckets, kNil);
  mask_ = buckets - 1;
  if (scratch_.empty()) {
    today_ = 0;
    return;
  }
  int64_t earliest = scratch_.front().time;
  for (const Entry& e : scratch_) earliest = std::min(earliest, e.time);
  today_ = Day(earliest);
  for (const Entry& e : scratch_) {
    const uint64_t d = Day(e.time);
    if (d == today_) {
      current_.push_back(e);
    } else if (d - today_ < buckets) {
      PushBucket(static_cast<size_t>(d) & mask_, e);
    } else {
      far_.push_back(e);
    }
  }
  std::sort(current_.begin(), current_.end(), Greater);
  std::make_heap(far_.begin(), far_.end(), Greater);
}

void CalendarEventQueue::Clear() {
  for (const Entry& e : current_) pool_.Discard(e);
  for (uint32_t head : heads_) {
    for (uint32_t n = head; n != kNil; n = nodes_[n].next) pool_.Discard(nodes_[n].e);
  }
  for (const Entry& e : far_) pool_.Discard(e);
  current_.clear();
  far_.clear();
  nodes_.clear();
  free_node_ = kNil;
  bucket_keys_ = 0;
  std::fill(heads_.begin(), heads_.end(), kNil);
  stale_ = 0;
}

}  // namespace swarmnet
