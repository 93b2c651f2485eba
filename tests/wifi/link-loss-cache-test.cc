#include "swarmnet/wifi/detail/link-loss-cache.h"

#include <gtest/gtest.h>

#include <map>

namespace swarmnet {
namespace {

// Behaves like a map from (tx, rx) to a stored value, through many rehashes.
TEST(LinkLossCache, ActsAsAMapThroughGrowth) {
  LinkLossCache cache;
  std::map<std::pair<uint32_t, uint32_t>, double> ref;
  for (uint32_t tx = 0; tx < 300; ++tx) {
    for (uint32_t rx = 0; rx < 40; ++rx) {
      bool found = true;
      LinkLossCache::Entry& e = cache.Find(tx, rx * 7 + tx, &found);
      EXPECT_FALSE(found);
      e.value = tx * 1000.0 + rx;
      ref[{tx, rx * 7 + tx}] = e.value;
    }
  }
  EXPECT_EQ(cache.Size(), ref.size());
  for (const auto& [k, v] : ref) {
    bool found = false;
    EXPECT_EQ(cache.Find(k.first, k.second, &found).value, v);
    EXPECT_TRUE(found);
  }
  EXPECT_EQ(cache.Size(), ref.size());
}

// Prepare and Prefetch only warm memory: they add no entry and change none.
TEST(LinkLossCache, PrefetchChangesNothing) {
  LinkLossCache cache;
  bool found = true;
  cache.Find(3, 9, &found).value = 1.5;
  EXPECT_FALSE(found);
  cache.Prepare(7);  // a transmitter not seen before
  for (uint32_t rx = 0; rx < 100; ++rx) {
    cache.Prefetch(3, rx);
    cache.Prefetch(7, rx);
  }
  EXPECT_EQ(cache.Size(), 1u);
  EXPECT_EQ(cache.Find(3, 9, &found).value, 1.5);
  EXPECT_TRUE(found);
  cache.Find(7, 9, &found);
  EXPECT_FALSE(found);
}

}  // namespace
}  // namespace swarmnet
