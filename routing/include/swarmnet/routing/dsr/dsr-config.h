// DSR settings: every configuration variable and protocol constant of
// RFC 4728 §9 ("Protocol Constants and Configuration Variables"), with the
// RFC's default and unit, plus the few knobs RFC 4728 leaves to the
// implementation (buffer and cache capacities, optional features), whose
// defaults are ns-3's DsrRouting attributes (src/dsr/model/dsr-routing.cc:
// MaxSendBuffLen 64, MaxCacheLen 64).
//
// RFC 4728 §9 notes its defaults were chosen for 2 Mbit/s 802.11 DCF with
// RTS/CTS; they are the same values ns-3 uses (RequestPeriod 500 ms,
// MaxRequestPeriod 10 s, NonPropRequestTimeout 30 ms, RequestTableSize 64,
// RequestIdSize 16, RreqRetries 16, MaxSalvageCount 15, GratReplyHoldoff 1 s,
// PassiveAckTimeout 100 ms, TryPassiveAcks 1, MaintenanceRetries 2,
// MaxMaintLen 50, DiscoveryHopLimit 255, BroadcastJitter 10 ms,
// RouteCacheTimeout 300 s, MaxSendBuffTime 30 s).
#pragma once

#include <cstddef>
#include <cstdint>

#include <string>

#include "swarmnet/core/time.h"

namespace swarmnet {

class CommandLine;

struct DsrConfig {
  // --- RFC 4728 §9 configuration variables ---
  // Route Discovery hop limit of a propagating Route Request (§3.3.3, §8.2.1).
  uint8_t discovery_hop_limit = 255;  // hops
  // Upper bound of the uniform random delay before rebroadcasting a Route
  // Request or sending a Route Reply (§8.2.2, §8.2.4).
  Time broadcast_jitter = MilliSeconds(10);
  // MaxCacheLifeTime (called RouteCacheTimeout by ns-2/ns-3 and earlier
  // drafts): a cached route not learnt or used for this long is forgotten.
  Time route_cache_timeout = Seconds(300);
  // SendBufferTimeout: a packet waiting for a route is dropped after this long.
  Time send_buffer_timeout = Seconds(30);
  // Route Request Table (§4.3): at most this many nodes (initiators and our
  // discovery targets, each bounded separately), least recently used evicted.
  size_t request_table_size = 64;  // nodes
  // RequestTableIds: (identification, target) pairs remembered per initiator.
  size_t request_table_ids = 16;  // identifiers
  // MaxRequestRexmt: propagating Route Requests sent for one target after the
  // initial non-propagating one, before giving up (§8.2.1).
  uint32_t max_request_rexmt = 16;  // retransmissions
  // Exponential back-off of Route Request retransmission (§3.3.3, §8.2.1):
  // RequestPeriod, doubling each time, capped at MaxRequestPeriod.
  Time max_request_period = Seconds(10);
  Time request_period = MilliSeconds(500);
  // Wait after the first, non-propagating (hop limit 1) Route Request.
  Time nonprop_request_timeout = MilliSeconds(30);
  // RFC 4728's network-layer and passive acknowledgements (RexmtBufferSize,
  // MaxMaintHoldTime, MaxMaintRexmt, TryPassiveAcks, PassiveAckTimeout; §3.4,
  // §8.3) have no setting here: route maintenance uses the 802.11 MAC's
  // link-layer acknowledgements only (docs/models/dsr.md), so such settings
  // would change nothing.
  // GratReplyHoldoff: at most one gratuitous Route Reply per (originator,
  // last hop) in this time (§4.7, §8.4.3).
  Time grat_reply_holdoff = Seconds(1);

  // --- RFC 4728 §9 protocol constant ---
  // MAX_SALVAGE_COUNT: salvages of one packet (§8.3.4). The Salvage field of
  // the Source Route option is 4 bits (§6.7), so 15 is also the largest value.
  uint32_t max_salvage_count = 15;  // salvages

  // --- Implementation choices (RFC 4728 leaves these open) ---
  size_t send_buffer_capacity = 64;  // packets (ns-3 MaxSendBuffLen)
  size_t route_cache_capacity = 64;  // routes (ns-3 MaxCacheLen)
  // Promiscuous listening: learn routes from overheard packets (§3.4.2, §3.5).
  bool promiscuous_listening = true;
  // Automatic route shortening with gratuitous Route Replies (§3.4.3, §8.4.3).
  bool gratuitous_replies = true;
  // H of RFC 4728 §8.2.4: a reply from cache with an h-hop route waits
  // H * (h - 1 + r), r uniform in [0, 1), so shorter cached routes answer
  // first. §8.2.4 asks only that H be at least twice the largest one-hop
  // propagation delay; 1 ms is that many times over for 802.11 ranges.
  Time cached_reply_unit = MilliSeconds(1);
  // Piggyback the last Route Error on our next Route Request (§8.3.5).
  bool gratuitous_errors = true;

  // Adds --<prefix><name> options for every field above to `cmd`
  // (e.g. --dsr-request-period=500ms).
  void Bind(CommandLine& cmd, const std::string& prefix = "dsr-");

  // Throws std::invalid_argument naming the first bad field and its allowed
  // range.
  void Validate() const;
};

}  // namespace swarmnet
