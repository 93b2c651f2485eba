// The DSR Route Request Table (RFC 4728 §4.3), three independent parts:
//
// (a) Route Discovery state per target this node is looking for: when the
//     last Route Request went out and how many have been sent since the last
//     reply, driving the retransmission back-off of §3.3.3/§8.2.1. The first
//     request is non-propagating (hop limit 1, answered only by neighbours
//     and their caches) and waits NonpropRequestTimeout; then propagating
//     requests (hop limit DiscoveryHopLimit) wait RequestPeriod, doubling
//     each time, capped at MaxRequestPeriod. With the defaults the waits are
//     30 ms, 500 ms, 1 s, 2 s, 4 s, 8 s, 10 s, 10 s, ...; after the initial
//     request plus MaxRequestRexmt (16) propagating ones, 17 in all, the
//     owner gives up (and drops the target's packets from the send buffer).
// (b) Duplicate suppression per initiator (§4.3, §8.2.2): the last
//     RequestTableIds (identification, target) pairs seen, oldest forgotten
//     first; at most RequestTableSize initiators, least recently used
//     forgotten first.
// (c) The identification counter of our own requests (16-bit, §6.2: wraps).
//
// Times are passed in; the owner runs the timers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <list>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

#include "swarmnet/core/ipv4-address.h"
#include "swarmnet/core/time.h"
#include "swarmnet/routing/dsr/dsr-config.h"

namespace swarmnet {

class DsrRequestTable {
 public:
  // Uses the request_* and discovery fields of `config`; throws
  // std::invalid_argument if `config` fails Validate().
  explicit DsrRequestTable(const DsrConfig& config, uint16_t first_identification = 0);

  // --- (a) Route Discovery back-off, per target ---
  // Hop limit for the next request to `target`: 1 for the first of a
  // discovery (non-propagating), discovery_hop_limit after that.
  uint8_t NextHopLimit(Ipv4Address target) const;
  // How long the owner should wait after the next request to `target`
  // before retrying, without recording anything.
  Time NextTimeout(Ipv4Address target) const;
  // Records that a request to `target` went out at `now`; returns how long to
  // wait for a reply before retrying (the NextTimeout from before the call).
  Time OnRequestSent(Ipv4Address target, Time now);
  // When the current wait for `target` ends (last request + its timeout).
  std::optional<Time> RetryAt(Ipv4Address target) const;
  // Requests sent since the discovery started (0 if none under way).
  uint32_t RequestsSent(Ipv4Address target) const;
  // True once the initial request and max_request_rexmt retransmissions
  // have all been sent (call when the last wait has run out).
  bool ShouldGiveUp(Ipv4Address target) const;
  // A route to `target` was found, or the owner gave up: forget its state,
  // so the next discovery starts again with a non-propagating request.
  void Reset(Ipv4Address target);
  size_t DiscoveriesUnderWay() const { return discoveries_.size(); }

  // --- (b) Duplicate suppression, per initiator ---
  // True if (initiator, identification, target) was seen before; otherwise
  // records it and returns false. Either way `initiator` becomes the most
  // recently used.
  bool SeenBefore(Ipv4Address initiator, uint16_t identification, Ipv4Address target);
  size_t InitiatorCount() const { return initiators_.size(); }

  // --- (c) Our own identification values ---
  // The identification for our next request; successive calls count up by
  // one modulo 2^16.
  uint16_t NextIdentification() { return next_id_++; }

 private:
  struct Discovery {
    Time last_sent;
    Time timeout;       // wait after last_sent
    uint32_t sent = 0;  // requests since the discovery started
  };
  Time TimeoutAfter(uint32_t sent_before) const;

  // The last request_table_ids (identification, target) pairs as a ring:
  // a vector of at most that many, `next` the slot the next pair overwrites
  // once it is full. (A std::deque here took a 512-byte block per
  // initiator: 13 % of the heap of a 1 000-vehicle swarm, docs/PERFORMANCE.md.)
  struct Initiator {
    std::vector<std::pair<uint16_t, Ipv4Address>> seen;
    size_t next = 0;
    std::list<Ipv4Address>::iterator lru;  // position in lru_
  };

  DsrConfig config_;
  std::unordered_map<Ipv4Address, Discovery> discoveries_;
  std::unordered_map<Ipv4Address, Initiator> initiators_;
  std::list<Ipv4Address> lru_;  // most recently used first
  uint16_t next_id_;
};

}  // namespace swarmnet
