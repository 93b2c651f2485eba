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
      e.loss_db = tx * 1000.0 + rx;
      ref[{tx, rx * 7 + tx}] = e.loss_db;
    }
  }
  EXPECT_EQ(cache.Size(), ref.size());
  for (const auto& [k, v] : ref) {
    bool found = false;
    EXPECT_EQ(cache.Find(k.first, k.second, &found).loss_db, v);
    EXPECT_TRUE(found);
  }
  EXPECT_EQ(cache.Size(), ref.size());
}

}  // namespace
}  // namespace swarmnet
