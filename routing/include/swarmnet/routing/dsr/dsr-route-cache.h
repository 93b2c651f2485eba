// The DSR Route Cache of one node as a *path cache* (RFC 4728 §4.1): each
// entry is a complete source route from this node, [self, hop 1, ..., last],
// learnt from a Route Reply, a forwarded or overheard source route, or a
// Route Request's recorded route (reversed by the caller).
//
// Every prefix of a cached route is itself a route (§4.1: a path cache "can
// also use any prefix"), so a lookup for a node in the middle of a cached
// route succeeds without storing the prefix separately.
//
// Why a path cache rather than a link cache (§4.1 allows either): a path
// cache needs no graph search, every route it returns was once seen working
// end to end, and loop freedom is checked once, on insertion. It is what
// ns-2's DSR uses by default (MobiCache, dsr/mobicache.cc, the one
// makeRouteCache() builds); ns-3's DsrRouting defaults to its link cache
// (attribute CacheType = "LinkCache") and offers a path cache as the option.
//
// Times are passed in, so the cache runs without a simulation. A route's
// lifetime is [last learnt or used, + route_cache_timeout): at exactly the
// timeout it is gone.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "swarmnet/core/counter-fields.h"
#include "swarmnet/core/ipv4-address.h"
#include "swarmnet/core/time.h"
#include "swarmnet/routing/dsr/dsr-config.h"

namespace swarmnet {

// A source route including both ends: [source, intermediate..., destination].
using DsrRoute = std::vector<Ipv4Address>;

// True if a node appears twice in `route`.
bool DsrRouteHasLoop(const DsrRoute& route);

// Route for a Route Reply sent from this node's cache (RFC 4728 §3.3.2,
// §8.2.3): the route recorded in the Request, [initiator, ..., self], joined
// to the cached route [self, ..., target]. Empty optional if either is empty,
// they do not meet at `self` (recorded.back() != cached.front()), or the
// joined route would visit a node twice: not a simple path, so no cached
// reply may carry it (RFC 4728 §3.3.2, §8.2.2-§8.2.3).
std::optional<DsrRoute> CombineForReply(const DsrRoute& recorded, const DsrRoute& cached);

class DsrRouteCache {
 public:
  // Uses config.route_cache_timeout and config.route_cache_capacity; throws
  // std::invalid_argument if `config` fails Validate().
  DsrRouteCache(Ipv4Address self, const DsrConfig& config);

  enum class AddResult : uint8_t {
    kAdded,      // new entry
    kRefreshed,  // an identical route was already cached; its lifetime restarts
    kRejected,   // does not start at self, fewer than 2 nodes, or repeats a node
  };
  // Learns `route` ([self, ..., dst]). An existing route that is a strict
  // prefix of `route` is replaced by it (the longer one covers its prefixes).
  // When full, expired entries go first, then the least recently used one.
  AddResult Add(const DsrRoute& route, Time now);

  // The shortest unexpired route to `dst` ([self, ..., dst], a prefix of a
  // cached route); between equal hop counts, the one most recently learnt or
  // used. A hit counts as a use: the entry's lifetime restarts at `now`.
  std::optional<DsrRoute> Lookup(Ipv4Address dst, Time now);
  // The same without counting as a use.
  std::optional<DsrRoute> Peek(Ipv4Address dst, Time now) const;

  // The link a-b broke (Route Error, §8.3.3, or failed retransmission). Links
  // are bidirectional on 802.11 (every unicast needs the ACK back, so a link
  // that fails one way is treated as failed both ways, §3.3.1): every route
  // using a->b or b->a is truncated just before the link, keeping
  // [self, ..., a]; one left with fewer than 2 nodes, or identical to another
  // entry, is removed. Returns how many entries changed or went.
  size_t RemoveLink(Ipv4Address a, Ipv4Address b, Time now);

  // Drops expired entries; returns how many.
  size_t Purge(Time now);

  // Entries held, expired or not (call Purge first for the live count).
  size_t Size() const { return entries_.size(); }
  // Cached routes, for traces and tests.
  std::vector<DsrRoute> Routes() const;
  // Calls f(const DsrRoute&) for every entry, expired or not, in cache
  // order, without copying (the protocol's per-packet send-buffer check).
  template <class F>
  void ForEachRoute(F&& f) const {
    for (const Entry& e : entries_) f(e.route);
  }

  struct Counters {
    uint64_t added = 0;
    uint64_t refreshed = 0;
    uint64_t rejected = 0;
    uint64_t evicted = 0;    // pushed out by capacity
    uint64_t expired = 0;    // removed by timeout
    uint64_t truncated = 0;  // shortened by RemoveLink
    uint64_t removed = 0;    // deleted by RemoveLink
    uint64_t hits = 0;
    uint64_t misses = 0;
    static constexpr std::array<CounterField<Counters>, 9> kFields{{
        {"added", &Counters::added},
        {"refreshed", &Counters::refreshed},
        {"rejected", &Counters::rejected},
        {"evicted", &Counters::evicted},
        {"expired", &Counters::expired},
        {"truncated", &Counters::truncated},
        {"removed", &Counters::removed},
        {"hits", &Counters::hits},
        {"misses", &Counters::misses},
    }};
  };
  const Counters& GetCounters() const { return counters_; }

  Ipv4Address Self() const { return self_; }

 private:
  // A relay re-learns the route of every packet it forwards and looks up
  // routes for every packet it sends: both scan every entry. The fingerprint
  // and the member mask let a scan skip an entry from the entry alone,
  // without reading its route's heap array (docs/PERFORMANCE.md).
  struct Entry {
    DsrRoute route;
    Time last_used;            // learnt or used; expires at last_used + timeout
    uint64_t seq;              // order of last_used updates, breaks ties between equal times
    uint64_t fingerprint = 0;  // RouteFingerprint(route): equal routes, equal fingerprints
    uint64_t members = 0;      // bit MemberBit(a) set for each address a of the route
  };
  static uint64_t RouteFingerprint(const DsrRoute& route);
  static uint64_t MemberBit(Ipv4Address a);
  // Recomputes the fingerprint and mask after the route changed.
  static void Summarize(Entry& e);
  bool Expired(const Entry& e, Time now) const { return now >= e.last_used + timeout_; }
  // Index of the best entry for dst and the hop count to it, or -1.
  std::ptrdiff_t Best(Ipv4Address dst, Time now, size_t* hops) const;
  void Touch(Entry& e, Time now) {
    e.last_used = now;
    e.seq = next_seq_++;
  }
  void MakeRoom(Time now);

  Ipv4Address self_;
  Time timeout_;
  size_t capacity_;
  std::vector<Entry> entries_;
  uint64_t next_seq_ = 0;
  Counters counters_;
};

static_assert(CountersCovered<DsrRouteCache::Counters>(), "every counter must be in kFields");

}  // namespace swarmnet
