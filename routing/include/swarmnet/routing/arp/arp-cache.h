// The ARP cache of one interface as a small state machine per neighbour
// (RFC 826 "Packet Reception"; RFC 1122 §2.3.2.1 flooding limits and
// §2.3.2.2 queueing; ns-3's ArpCache::Entry states):
//
//   (none) --Lookup miss--> kWaitReply --reply--> kAlive --alive_timeout--> (none)
//   kWaitReply --wait_reply_timeout, retries left--> kWaitReply (request re-sent)
//   kWaitReply --retries exhausted--> kDead (queue dropped) --dead_timeout--> (none)
//
// The cache decides; its owner (Arp) sends the frames and runs the timers.
// Times are passed in, so the cache is testable without a simulation.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "swarmnet/core/ipv4-address.h"
#include "swarmnet/core/mac48-address.h"
#include "swarmnet/core/packet.h"
#include "swarmnet/core/time.h"
#include "swarmnet/routing/arp/arp-config.h"

namespace swarmnet {

enum class ArpState : uint8_t { kWaitReply, kAlive, kDead };

class ArpCache {
 public:
  explicit ArpCache(const ArpConfig& config) : config_(config) {}

  struct Entry {
    ArpState state = ArpState::kWaitReply;
    Mac48Address mac;
    Time expires;          // kAlive / kDead: when the entry goes; kWaitReply: next retry
    uint32_t retries = 0;  // requests re-sent so far
    // Datagrams waiting for the reply, oldest first. A vector, so that the
    // many entries with none hold no storage (an empty std::deque holds a
    // 512-byte block: 22 MB in a 1 000-vehicle swarm, docs/PERFORMANCE.md).
    std::vector<Packet> pending;
  };

  // Current entry, expired ones treated as absent.
  const Entry* Find(Ipv4Address ip, Time now) const;
  std::optional<Mac48Address> LookupAlive(Ipv4Address ip, Time now) const;

  enum class Queued : uint8_t { kNewRequest, kWaiting, kQueueFull, kDead };
  // A datagram for an unresolved `ip`: creates a kWaitReply entry (caller
  // sends the first request and arms the timer for Entry::expires) or adds to
  // the pending queue of one.
  Queued Enqueue(Ipv4Address ip, Packet datagram, Time now);

  // A mapping learnt from an ARP packet (RFC 826: sender address pair). Makes
  // or refreshes a kAlive entry; returns the datagrams that were waiting.
  std::vector<Packet> Learn(Ipv4Address ip, Mac48Address mac, Time now);
  // Refreshes an existing entry only (RFC 826 "merge_flag"); true if it existed.
  bool Update(Ipv4Address ip, Mac48Address mac, Time now, std::vector<Packet>* released);

  enum class Timeout : uint8_t { kNone, kRetry, kGiveUp };
  // The wait-reply timer of `ip` fired at `now`: kRetry (re-send the request;
  // expires re-armed), kGiveUp (entry now kDead; *dropped gets its queue) or
  // kNone (stale timer: the entry was resolved or removed meanwhile).
  Timeout OnWaitReplyTimeout(Ipv4Address ip, Time now, std::vector<Packet>* dropped);

  void Flush() { entries_.clear(); }
  size_t Size() const { return entries_.size(); }

 private:
  const ArpConfig& config_;
  std::unordered_map<Ipv4Address, Entry> entries_;
};

}  // namespace swarmnet
