// The DSR Send Buffer (RFC 4728 §4.2): packets originated here that wait for
// Route Discovery to find a route to their destination. An entry is dropped
// when it has waited SendBufferTimeout (§4.2: "SHOULD ... after
// SendBufferTimeout"), when the buffer is full and a new packet arrives
// (§4.2 leaves the policy open; like ns-3's DsrSendBuffer the oldest entry
// goes, so the buffer holds the freshest traffic), or when the owner gives up
// on the destination (DropFor).
//
// An entry waits [enqueued, enqueued + send_buffer_timeout): at exactly the
// timeout it is dropped. Times are passed in; the owner runs the timer
// (NextExpiry tells it when).
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <optional>
#include <vector>

#include "swarmnet/core/counter-fields.h"
#include "swarmnet/core/ipv4-address.h"
#include "swarmnet/core/packet.h"
#include "swarmnet/core/time.h"
#include "swarmnet/routing/dsr/dsr-config.h"

namespace swarmnet {

struct DsrSendBufferEntry {
  Packet packet;            // what the owner will send once a route exists
  Ipv4Address destination;  // final destination (the Route Discovery target)
  uint8_t protocol = 0;     // IP protocol number of `packet`
  Time enqueued;            // set by Enqueue
};

enum class DsrSendBufferDrop : uint8_t {
  kBufferFull,  // pushed out by a newer packet
  kTimeout,     // waited send_buffer_timeout
  kNoRoute,     // DropFor: Route Discovery gave up
};

class DsrSendBuffer {
 public:
  using DropCallback = std::function<void(const DsrSendBufferEntry&, DsrSendBufferDrop)>;

  // Uses config.send_buffer_capacity and config.send_buffer_timeout; throws
  // std::invalid_argument if `config` fails Validate().
  explicit DsrSendBuffer(const DsrConfig& config);

  // Called for every dropped entry, before it is destroyed.
  void SetDropCallback(DropCallback cb) { on_drop_ = std::move(cb); }

  // Expires old entries, then appends `entry` (its `enqueued` set to `now`);
  // if the buffer is still full, the oldest entry is dropped (kBufferFull).
  void Enqueue(DsrSendBufferEntry entry, Time now);

  // Removes and returns every entry for `dst`, oldest first.
  std::vector<DsrSendBufferEntry> TakeFor(Ipv4Address dst);
  // Drops every entry for `dst` as kNoRoute; returns how many.
  size_t DropFor(Ipv4Address dst);
  // Drops entries that have waited send_buffer_timeout (kTimeout).
  size_t Expire(Time now);

  bool HasFor(Ipv4Address dst) const;
  size_t CountFor(Ipv4Address dst) const;
  size_t Size() const { return entries_.size(); }
  // When the oldest entry times out (for the owner's timer), if any.
  std::optional<Time> NextExpiry() const;

  struct Counters {
    uint64_t enqueued = 0;
    uint64_t taken = 0;
    uint64_t dropped_full = 0;
    uint64_t dropped_timeout = 0;
    uint64_t dropped_no_route = 0;
    static constexpr std::array<CounterField<Counters>, 5> kFields{{
        {"enqueued", &Counters::enqueued},
        {"taken", &Counters::taken},
        {"dropped_full", &Counters::dropped_full},
        {"dropped_timeout", &Counters::dropped_timeout},
        {"dropped_no_route", &Counters::dropped_no_route},
    }};
  };
  const Counters& GetCounters() const { return counters_; }

 private:
  void Drop(const DsrSendBufferEntry& e, DsrSendBufferDrop why);

  size_t capacity_;
  Time timeout_;
  // Arrival order (Enqueue appends); with the simulation clock that is also
  // enqueue-time order, so the front is the oldest.
  std::deque<DsrSendBufferEntry> entries_;
  DropCallback on_drop_;
  Counters counters_;
};

static_assert(CountersCovered<DsrSendBuffer::Counters>(), "every counter must be in kFields");

}  // namespace swarmnet
