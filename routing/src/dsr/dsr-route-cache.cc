#include "swarmnet/routing/dsr/dsr-route-cache.h"

#include <algorithm>

namespace swarmnet {

bool DsrRouteHasLoop(const DsrRoute& route) {
  // Routes are short (a Route Request records at most 62 hops, real ones a
  // handful): the quadratic scan beats hashing and allocates nothing. It runs
  // on every route a relay learns, i.e. per forwarded packet.
  for (size_t i = 1; i < route.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      if (route[i] == route[j]) return true;
    }
  }
  return false;
}

std::optional<DsrRoute> CombineForReply(const DsrRoute& recorded, const DsrRoute& cached) {
  if (recorded.empty() || cached.empty() || recorded.back() != cached.front()) {
    return std::nullopt;
  }
  DsrRoute joined = recorded;
  joined.insert(joined.end(), cached.begin() + 1, cached.end());
  if (DsrRouteHasLoop(joined)) return std::nullopt;
  return joined;
}

DsrRouteCache::DsrRouteCache(Ipv4Address self, const DsrConfig& config)
    : self_(self),
      timeout_(config.route_cache_timeout),
      capacity_(std::max<size_t>(config.route_cache_capacity, 1)) {
  config.Validate();
}

uint64_t DsrRouteCache::RouteFingerprint(const DsrRoute& route) {
  uint64_t h = 0x9e3779b97f4a7c15ull ^ route.size();
  for (Ipv4Address a : route) {
    h ^= a.ToUint32();
    h *= 0xff51afd7ed558ccdull;
    h ^= h >> 32;
  }
  return h;
}

uint64_t DsrRouteCache::MemberBit(Ipv4Address a) {
  return uint64_t{1} << ((a.ToUint32() * 0x9e3779b1u) >> 26);
}

void DsrRouteCache::Summarize(Entry& e) {
  e.fingerprint = RouteFingerprint(e.route);
  e.members = 0;
  for (Ipv4Address a : e.route) e.members |= MemberBit(a);
}

namespace {
bool IsStrictPrefix(const DsrRoute& shorter, const DsrRoute& longer) {
  return shorter.size() < longer.size() &&
         std::equal(shorter.begin(), shorter.end(), longer.begin());
}
}  // namespace

DsrRouteCache::AddResult DsrRouteCache::Add(const DsrRoute& route, Time now) {
  if (route.size() < 2 || route.front() != self_) {
    ++counters_.rejected;
    return AddResult::kRejected;
  }
  // The common case first: a relay re-learns the route of every packet it
  // forwards. A cached route was loop-free when it went in.
  const uint64_t fingerprint = RouteFingerprint(route);
  for (Entry& e : entries_) {
    if (e.fingerprint == fingerprint && e.route == route) {
      Touch(e, now);
      ++counters_.refreshed;
      return AddResult::kRefreshed;
    }
  }
  if (DsrRouteHasLoop(route)) {
    ++counters_.rejected;
    return AddResult::kRejected;
  }
  // A cached strict prefix is covered by the new route and would only take a
  // slot; the new route carries the fresher time for those hops too.
  std::erase_if(entries_, [&](const Entry& e) { return IsStrictPrefix(e.route, route); });
  MakeRoom(now);
  entries_.push_back(Entry{route, now, next_seq_++});
  Summarize(entries_.back());
  ++counters_.added;
  return AddResult::kAdded;
}

void DsrRouteCache::MakeRoom(Time now) {
  if (entries_.size() < capacity_) return;
  Purge(now);  // expired entries go before any live one
  while (entries_.size() >= capacity_) {
    auto oldest = std::min_element(entries_.begin(), entries_.end(),
                                   [](const Entry& x, const Entry& y) { return x.seq < y.seq; });
    entries_.erase(oldest);
    ++counters_.evicted;
  }
}

std::ptrdiff_t DsrRouteCache::Best(Ipv4Address dst, Time now, size_t* hops) const {
  std::ptrdiff_t best = -1;
  size_t best_hops = 0;
  const uint64_t dst_bit = MemberBit(dst);
  for (size_t i = 0; i < entries_.size(); ++i) {
    const Entry& e = entries_[i];
    if ((e.members & dst_bit) == 0 || Expired(e, now)) continue;
    // Index 0 is self: a route to ourselves is not a route.
    auto it = std::find(e.route.begin() + 1, e.route.end(), dst);
    if (it == e.route.end()) continue;
    const size_t h = static_cast<size_t>(it - e.route.begin());
    if (best < 0 || h < best_hops ||
        (h == best_hops && e.seq > entries_[static_cast<size_t>(best)].seq)) {
      best = static_cast<std::ptrdiff_t>(i);
      best_hops = h;
    }
  }
  if (hops != nullptr) *hops = best_hops;
  return best;
}

std::optional<DsrRoute> DsrRouteCache::Peek(Ipv4Address dst, Time now) const {
  size_t hops = 0;
  const std::ptrdiff_t i = Best(dst, now, &hops);
  if (i < 0) return std::nullopt;
  const DsrRoute& r = entries_[static_cast<size_t>(i)].route;
  return DsrRoute(r.begin(), r.begin() + static_cast<std::ptrdiff_t>(hops) + 1);
}

std::optional<DsrRoute> DsrRouteCache::Lookup(Ipv4Address dst, Time now) {
  size_t hops = 0;
  const std::ptrdiff_t i = Best(dst, now, &hops);
  if (i < 0) {
    ++counters_.misses;
    return std::nullopt;
  }
  ++counters_.hits;
  Entry& e = entries_[static_cast<size_t>(i)];
  Touch(e, now);
  return DsrRoute(e.route.begin(), e.route.begin() + static_cast<std::ptrdiff_t>(hops) + 1);
}

size_t DsrRouteCache::RemoveLink(Ipv4Address a, Ipv4Address b, Time now) {
  Purge(now);
  auto uses_link = [&](const Entry& e) {
    for (size_t i = 0; i + 1 < e.route.size(); ++i) {
      const Ipv4Address x = e.route[i], y = e.route[i + 1];
      if ((x == a && y == b) || (x == b && y == a)) return true;
    }
    return false;
  };
  // Usually nothing uses it any more (every packet that was in flight over
  // the link reports it again): no rebuild then.
  if (std::none_of(entries_.begin(), entries_.end(), uses_link)) return 0;
  size_t changed = 0;
  std::vector<Entry> kept;
  kept.reserve(entries_.size());
  for (Entry& e : entries_) {
    size_t cut = e.route.size();  // index of the first node to drop
    for (size_t i = 0; i + 1 < e.route.size(); ++i) {
      const Ipv4Address x = e.route[i];
      const Ipv4Address y = e.route[i + 1];
      if ((x == a && y == b) || (x == b && y == a)) {
        cut = i + 1;
        break;
      }
    }
    if (cut == e.route.size()) {
      kept.push_back(std::move(e));
      continue;
    }
    ++changed;
    e.route.resize(cut);
    if (e.route.size() < 2) {
      ++counters_.removed;
      continue;
    }
    ++counters_.truncated;
    Summarize(e);
    kept.push_back(std::move(e));
  }
  // Truncation can leave two entries with the same route: keep one, with the
  // later use time. (A truncated route that is now a prefix of another entry
  // is kept: it may be the more recently confirmed of the two.)
  std::vector<Entry> unique;
  unique.reserve(kept.size());
  for (Entry& e : kept) {
    bool covered = false;
    for (Entry& u : unique) {
      if (u.fingerprint == e.fingerprint && u.route == e.route) {
        if (e.seq > u.seq) {
          u.last_used = e.last_used;
          u.seq = e.seq;
        }
        covered = true;
        break;
      }
    }
    if (!covered) unique.push_back(std::move(e));
  }
  counters_.removed += kept.size() - unique.size();
  entries_ = std::move(unique);
  return changed;
}

size_t DsrRouteCache::Purge(Time now) {
  const size_t n = std::erase_if(entries_, [&](const Entry& e) { return Expired(e, now); });
  counters_.expired += n;
  return n;
}

std::vector<DsrRoute> DsrRouteCache::Routes() const {
  std::vector<DsrRoute> out;
  out.reserve(entries_.size());
  for (const Entry& e : entries_) out.push_back(e.route);
  return out;
}

}  // namespace swarmnet
