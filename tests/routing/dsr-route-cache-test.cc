// The DSR path cache (RFC 4728 §4.1): prefix lookups, shortest route, expiry
// at exactly RouteCacheTimeout, link removal in both directions, loop
// rejection, capacity eviction, and the cached-reply route join (§8.2.3).
#include "swarmnet/routing/dsr/dsr-route-cache.h"

#include <gtest/gtest.h>

namespace swarmnet {
namespace {

Ipv4Address N(uint8_t i) { return Ipv4Address(10, 0, 0, i); }
DsrRoute R(std::initializer_list<uint8_t> hosts) {
  DsrRoute r;
  for (uint8_t h : hosts) r.push_back(N(h));
  return r;
}

TEST(DsrRouteCache, LookupFindsDestinationsAndEveryPrefixNode) {
  DsrRouteCache cache(N(1), DsrConfig{});
  EXPECT_EQ(cache.Add(R({1, 2, 3, 4}), Seconds(0)), DsrRouteCache::AddResult::kAdded);
  EXPECT_EQ(cache.Lookup(N(4), Seconds(1)), R({1, 2, 3, 4}));
  EXPECT_EQ(cache.Lookup(N(3), Seconds(1)), R({1, 2, 3}));
  EXPECT_EQ(cache.Lookup(N(2), Seconds(1)), R({1, 2}));
  EXPECT_FALSE(cache.Lookup(N(1), Seconds(1)));  // ourselves
  EXPECT_FALSE(cache.Lookup(N(9), Seconds(1)));
  EXPECT_EQ(cache.GetCounters().hits, 3u);
  EXPECT_EQ(cache.GetCounters().misses, 2u);
}

TEST(DsrRouteCache, RejectsRoutesNotFromSelfTooShortOrLooping) {
  DsrRouteCache cache(N(1), DsrConfig{});
  EXPECT_EQ(cache.Add(R({2, 3}), Seconds(0)), DsrRouteCache::AddResult::kRejected);
  EXPECT_EQ(cache.Add(R({1}), Seconds(0)), DsrRouteCache::AddResult::kRejected);
  EXPECT_EQ(cache.Add(R({}), Seconds(0)), DsrRouteCache::AddResult::kRejected);
  EXPECT_EQ(cache.Add(R({1, 2, 3, 2, 4}), Seconds(0)), DsrRouteCache::AddResult::kRejected);
  EXPECT_EQ(cache.Add(R({1, 2, 1}), Seconds(0)), DsrRouteCache::AddResult::kRejected);
  EXPECT_EQ(cache.Size(), 0u);
  EXPECT_EQ(cache.GetCounters().rejected, 5u);
}

TEST(DsrRouteCache, ShortestRouteWinsThenMostRecent) {
  DsrRouteCache cache(N(1), DsrConfig{});
  cache.Add(R({1, 2, 3, 4, 9}), Seconds(0));  // 4 hops to 9
  cache.Add(R({1, 5, 9}), Seconds(1));        // 2 hops to 9
  cache.Add(R({1, 6, 7, 9}), Seconds(2));     // 3 hops, newest
  EXPECT_EQ(cache.Lookup(N(9), Seconds(3)), R({1, 5, 9}));
  // Two 2-hop routes: the more recently learnt one.
  cache.Add(R({1, 8, 9}), Seconds(4));
  EXPECT_EQ(cache.Peek(N(9), Seconds(5)), R({1, 8, 9}));
  // Re-learning the older one makes it the most recent.
  cache.Add(R({1, 5, 9}), Seconds(6));
  EXPECT_EQ(cache.Peek(N(9), Seconds(7)), R({1, 5, 9}));
  // A prefix of a longer route counts with its own hop count.
  cache.Add(R({1, 10, 11, 12}), Seconds(8));
  EXPECT_EQ(cache.Peek(N(11), Seconds(8)), R({1, 10, 11}));
}

TEST(DsrRouteCache, ExpiresExactlyAtTimeoutSinceLastUse) {
  DsrConfig c;  // RouteCacheTimeout 300 s
  DsrRouteCache cache(N(1), c);
  cache.Add(R({1, 2, 3}), Seconds(10));
  EXPECT_TRUE(cache.Peek(N(3), Seconds(310) - NanoSeconds(1)));
  EXPECT_FALSE(cache.Peek(N(3), Seconds(310)));
  // A use restarts the lifetime.
  DsrRouteCache used(N(1), c);
  used.Add(R({1, 2, 3}), Seconds(0));
  EXPECT_TRUE(used.Lookup(N(2), Seconds(200)));  // a prefix hit is a use of the entry
  EXPECT_TRUE(used.Peek(N(3), Seconds(499)));
  EXPECT_FALSE(used.Peek(N(3), Seconds(500)));
  // Re-learning restarts it too.
  EXPECT_EQ(used.Add(R({1, 2, 3}), Seconds(450)), DsrRouteCache::AddResult::kRefreshed);
  EXPECT_TRUE(used.Peek(N(3), Seconds(749)));
  EXPECT_EQ(used.Purge(Seconds(750)), 1u);
  EXPECT_EQ(used.Size(), 0u);
  EXPECT_EQ(used.GetCounters().expired, 1u);
}

TEST(DsrRouteCache, ALongerRouteReplacesItsCachedPrefix) {
  DsrRouteCache cache(N(1), DsrConfig{});
  cache.Add(R({1, 2}), Seconds(0));
  cache.Add(R({1, 2, 3}), Seconds(1));
  EXPECT_EQ(cache.Routes(), std::vector<DsrRoute>{R({1, 2, 3})});
  // A shorter one is kept beside the longer (it is the fresher).
  cache.Add(R({1, 2}), Seconds(2));
  EXPECT_EQ(cache.Size(), 2u);
}

TEST(DsrRouteCache, RemoveLinkTruncatesAtTheBrokenLinkInBothDirections) {
  DsrRouteCache cache(N(1), DsrConfig{});
  cache.Add(R({1, 2, 3, 4, 5}), Seconds(0));  // uses 3->4
  cache.Add(R({1, 6, 4, 3, 7}), Seconds(0));  // uses 4->3 (reverse direction)
  cache.Add(R({1, 8, 9}), Seconds(0));        // does not use the link
  cache.Add(R({1, 3, 4}), Seconds(0));        // link 3-4 right after self's first hop
  EXPECT_EQ(cache.RemoveLink(N(3), N(4), Seconds(1)), 3u);
  EXPECT_EQ(cache.Peek(N(5), Seconds(1)), std::nullopt);
  EXPECT_EQ(cache.Peek(N(7), Seconds(1)), std::nullopt);
  EXPECT_EQ(cache.Peek(N(3), Seconds(1)), R({1, 3}));  // from [1,3,4] cut to [1,3]
  EXPECT_EQ(cache.Peek(N(2), Seconds(1)), R({1, 2}));
  EXPECT_EQ(cache.Peek(N(6), Seconds(1)), R({1, 6}));
  EXPECT_EQ(cache.Peek(N(9), Seconds(1)), R({1, 8, 9}));
  // [1,2,3,4,5] -> [1,2,3]; [1,6,4,3,7] -> [1,6,4]; [1,3,4] -> [1,3]
  const std::vector<DsrRoute> expected{R({1, 2, 3}), R({1, 6, 4}), R({1, 8, 9}), R({1, 3})};
  EXPECT_EQ(cache.Routes(), expected);
  EXPECT_EQ(cache.GetCounters().truncated, 3u);
  EXPECT_EQ(cache.GetCounters().removed, 0u);
}

TEST(DsrRouteCache, RemoveLinkAtTheFirstHopDropsTheRoute) {
  DsrRouteCache cache(N(1), DsrConfig{});
  cache.Add(R({1, 2, 3}), Seconds(0));
  cache.Add(R({1, 4, 3}), Seconds(0));
  EXPECT_EQ(cache.RemoveLink(N(2), N(1), Seconds(0)), 1u);  // reverse of 1->2
  EXPECT_EQ(cache.Routes(), std::vector<DsrRoute>{R({1, 4, 3})});
  EXPECT_EQ(cache.GetCounters().removed, 1u);
}

TEST(DsrRouteCache, RemoveLinkMergesRoutesThatBecomeIdentical) {
  DsrRouteCache cache(N(1), DsrConfig{});
  cache.Add(R({1, 2, 3, 4}), Seconds(0));
  cache.Add(R({1, 2, 3, 5}), Seconds(0));
  EXPECT_EQ(cache.RemoveLink(N(3), N(4), Seconds(0)), 1u);
  EXPECT_EQ(cache.RemoveLink(N(5), N(3), Seconds(0)), 1u);
  EXPECT_EQ(cache.Routes(), std::vector<DsrRoute>{R({1, 2, 3})});
}

// A route cut by RemoveLink is found again as the route it now is: the
// entry's fingerprint and member mask (what Add and Lookup scan first)
// follow the cut.
TEST(DsrRouteCache, ATruncatedRouteIsRelearntAndLookedUpAsItNowIs) {
  DsrRouteCache cache(N(1), DsrConfig{});
  cache.Add(R({1, 2, 3, 4}), Seconds(0));
  EXPECT_EQ(cache.RemoveLink(N(3), N(4), Seconds(1)), 1u);
  EXPECT_EQ(cache.Add(R({1, 2, 3}), Seconds(2)), DsrRouteCache::AddResult::kRefreshed);
  EXPECT_EQ(cache.Size(), 1u);
  EXPECT_FALSE(cache.Lookup(N(4), Seconds(2)));
  EXPECT_EQ(cache.Lookup(N(3), Seconds(2)), R({1, 2, 3}));
  // Many routes that share no destination: each lookup finds its own.
  for (uint8_t h = 10; h < 60; ++h) cache.Add(R({1, 2, h}), Seconds(3));
  for (uint8_t h = 10; h < 60; ++h) EXPECT_EQ(cache.Lookup(N(h), Seconds(3)), R({1, 2, h}));
}

TEST(DsrRouteCache, CapacityEvictsExpiredFirstThenLeastRecentlyUsed) {
  DsrConfig c;
  c.route_cache_capacity = 3;
  c.route_cache_timeout = Seconds(100);
  DsrRouteCache cache(N(1), c);
  cache.Add(R({1, 2}), Seconds(0));
  cache.Add(R({1, 3}), Seconds(50));
  cache.Add(R({1, 4}), Seconds(60));
  // Full; at t = 100 [1,2] has expired and goes, the live ones stay.
  cache.Add(R({1, 5}), Seconds(100));
  EXPECT_EQ(cache.Routes(), (std::vector<DsrRoute>{R({1, 3}), R({1, 4}), R({1, 5})}));
  EXPECT_EQ(cache.GetCounters().expired, 1u);
  EXPECT_EQ(cache.GetCounters().evicted, 0u);
  // Use [1,3]; then the least recently used live entry is [1,4].
  EXPECT_TRUE(cache.Lookup(N(3), Seconds(101)));
  cache.Add(R({1, 6}), Seconds(102));
  EXPECT_EQ(cache.Routes(), (std::vector<DsrRoute>{R({1, 3}), R({1, 5}), R({1, 6})}));
  EXPECT_EQ(cache.GetCounters().evicted, 1u);
  // Next out: [1,5] (learnt at 100; [1,3] was used at 101, [1,6] learnt at 102).
  cache.Add(R({1, 7}), Seconds(102));
  EXPECT_EQ(cache.Routes(), (std::vector<DsrRoute>{R({1, 3}), R({1, 6}), R({1, 7})}));
  EXPECT_EQ(cache.GetCounters().evicted, 2u);
}

TEST(DsrRouteCache, CombineForReplyJoinsAtSelfAndRejectsLoops) {
  // Initiator 1 via 2 reached us (3); our cache has 3 -> 4 -> 5 (target).
  EXPECT_EQ(CombineForReply(R({1, 2, 3}), R({3, 4, 5})), R({1, 2, 3, 4, 5}));
  // The cached part goes back through a node on the recorded part.
  EXPECT_EQ(CombineForReply(R({1, 2, 3}), R({3, 2, 5})), std::nullopt);
  EXPECT_EQ(CombineForReply(R({1, 2, 3}), R({3, 4, 1})), std::nullopt);
  // Must meet at us.
  EXPECT_EQ(CombineForReply(R({1, 2, 3}), R({4, 5})), std::nullopt);
  EXPECT_EQ(CombineForReply(R({}), R({3, 4})), std::nullopt);
  EXPECT_EQ(CombineForReply(R({1, 2, 3}), R({})), std::nullopt);
  // We are the initiator's neighbour and the cached route is one hop.
  EXPECT_EQ(CombineForReply(R({1, 3}), R({3, 5})), R({1, 3, 5}));
  EXPECT_TRUE(DsrRouteHasLoop(R({1, 2, 1})));
  EXPECT_FALSE(DsrRouteHasLoop(R({1, 2, 3})));
}

}  // namespace
}  // namespace swarmnet
