#include "swarmnet/core/event-queue.h"

namespace swarmnet {

template <size_t kArity>
bool HeapEventQueue<kArity>::Cancel(EventId id) {
  if (!pool_.Cancel(id)) return false;
  ++stale_;
  // Keep the heap from filling with dead keys under cancel-heavy loads
  // (MAC timeouts are cancelled far more often than they fire).
  if (stale_ > 1024 && stale_ > Size()) PurgeStale();
  return true;
}

template <size_t kArity>
void HeapEventQueue<kArity>::HeapPop() {
  // Floyd's bottom-up deletion: walk the hole at the root down to a leaf
  // along the smaller children (no comparison against the moved element on
  // the way), then sift the former last element up from there. It came from
  // the bottom, so it rarely climbs: fewer comparisons than a classic sift-down.
  const Entry last = heap_.back();
  heap_.pop_back();
  const size_t n = HeapSize();
  if (n == 0) return;
  Entry* h = Heap();
  size_t i = 0;
  for (;;) {
    const size_t first = i * kArity + 1;
    size_t best;
    if (first + kArity <= n) {
      // Branch-free min of four: with random times a branchy version
      // mispredicts about half the time.
      if constexpr (kArity == 4) {
        const size_t b01 = first + static_cast<size_t>(Less(h[first + 1], h[first]));
        const size_t b23 = first + 2 + static_cast<size_t>(Less(h[first + 3], h[first + 2]));
        best = Less(h[b23], h[b01]) ? b23 : b01;
      } else {
        best = MinOf<kArity>(h, first);
      }
    } else if (first < n) {
      best = first;
      for (size_t c = first + 1; c < n; ++c) best = Less(h[c], h[best]) ? c : best;
    } else {
      break;
    }
    h[i] = h[best];
    i = best;
  }
  while (i > 0) {
    const size_t parent = (i - 1) / kArity;
    if (!Less(last, h[parent])) break;
    h[i] = h[parent];
    i = parent;
  }
  h[i] = last;
}

template <size_t kArity>
void HeapEventQueue<kArity>::SiftDown(size_t i) {
  // Child selection is written without data-dependent branches: with random
  // event times a branchy min-of-four mispredicts about half the time, and
  // that, not memory, dominated the hold-model profile. It repeats HeapPop's
  // on purpose: one shared helper (tried, as a bool-returning inline
  // function) cost 1.2 % more instructions on the hold model (callgrind,
  // 572.4 M -> 579.0 M for 10^6 events at N = 10^4).
  const size_t n = HeapSize();
  Entry* h = Heap();
  const Entry e = h[i];
  for (;;) {
    const size_t first = i * kArity + 1;
    size_t best;
    if (first + kArity <= n) {
      if constexpr (kArity == 4) {
        const size_t b01 = first + static_cast<size_t>(Less(h[first + 1], h[first]));
        const size_t b23 = first + 2 + static_cast<size_t>(Less(h[first + 3], h[first + 2]));
        best = Less(h[b23], h[b01]) ? b23 : b01;
      } else {
        best = MinOf<kArity>(h, first);
      }
    } else if (first < n) {
      best = first;
      for (size_t c = first + 1; c < n; ++c) best = Less(h[c], h[best]) ? c : best;
    } else {
      break;
    }
    if (!Less(h[best], e)) break;
    h[i] = h[best];
    i = best;
  }
  h[i] = e;
}

template <size_t kArity>
void HeapEventQueue<kArity>::PurgeStale() {
  size_t out = kPad;
  for (size_t k = kPad; k < heap_.size(); ++k) {
    if (!pool_.IsStale(heap_[k])) heap_[out++] = heap_[k];
  }
  heap_.resize(out);
  stale_ = 0;
  if (HeapSize() < 2) return;
  for (size_t i = (HeapSize() - 2) / kArity + 1; i-- > 0;) SiftDown(i);
}

template <size_t kArity>
void HeapEventQueue<kArity>::Clear() {
  for (size_t k = kPad; k < heap_.size(); ++k) pool_.Discard(heap_[k]);
  heap_.resize(kPad);
  stale_ = 0;
}

template class HeapEventQueue<4>;
template class HeapEventQueue<8>;

}  // namespace swarmnet
