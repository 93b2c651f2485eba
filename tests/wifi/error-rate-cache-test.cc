#include "swarmnet/wifi/detail/error-rate-cache.h"

#include <gtest/gtest.h>

#include <cmath>

namespace swarmnet {
namespace {

TEST(ErrorRateCache, ReturnsExactlyTheUncachedValues) {
  ErrorRateCache cache;
  const WifiMode& cck = *FindMode(WifiStandard::k80211b, 11);
  const WifiMode& ofdm = *FindMode(WifiStandard::k80211a, 54);
  for (int round = 0; round < 3; ++round) {
    for (double sinr_db = -5; sinr_db < 30; sinr_db += 0.37) {
      const double sinr = std::pow(10.0, sinr_db / 10);
      for (uint64_t bits : {48ull, 8000ull, 12288ull}) {
        EXPECT_EQ(cache.ChunkSuccessRate(cck, sinr, bits), ChunkSuccessRate(cck, sinr, bits));
        EXPECT_EQ(cache.ChunkSuccessRate(ofdm, sinr, bits), ChunkSuccessRate(ofdm, sinr, bits));
      }
    }
  }
  EXPECT_GT(cache.Misses(), 0u);
}

TEST(ErrorRateCache, RepeatedTriplesHit) {
  ErrorRateCache cache;
  const WifiMode& m = *FindMode(WifiStandard::k80211b, 2);
  for (int i = 0; i < 10; ++i) cache.ChunkSuccessRate(m, 3.5, 1000);
  EXPECT_EQ(cache.Misses(), 1u);
  EXPECT_EQ(cache.Hits(), 9u);
}

}  // namespace
}  // namespace swarmnet
