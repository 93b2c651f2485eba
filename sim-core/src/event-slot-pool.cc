#include "swarmnet/core/event-slot-pool.h"

#include <stdexcept>

namespace swarmnet {

uint32_t EventSlotPool::NewSlot() {
  if (slot_count_ > EventKey::kSlotMask) ThrowTooMany();
  if (slot_count_ == chunks_.size() * kChunkSize) {
    chunks_.push_back(std::make_unique<Slot[]>(kChunkSize));
  }
  return slot_count_++;
}

void EventSlotPool::ThrowTooMany() {
  throw std::length_error(
      "event queue: more than 2^24 events pending at once or 2^40 events scheduled in one "
      "simulation");
}

}  // namespace swarmnet
