// Memoised chunk success rates. The error formulas (CCK's numerical
// integral, erfc, exp) dominated saturation runs, yet a receiver meets the
// same few (mode, SINR, bits) triples over and over: one per transmitter
// while nodes stand still. A small direct-mapped cache returns the exact
// value computed before, so results are bit-identical with or without it.
#pragma once

#include <array>
#include <bit>
#include <cstdint>
#include <memory>

#include "swarmnet/wifi/phy/error-rate.h"

namespace swarmnet {

class ErrorRateCache {
 public:
  double ChunkSuccessRate(const WifiMode& mode, double sinr, uint64_t nbits) {
    const uint64_t s = std::bit_cast<uint64_t>(sinr);
    // Hashed by what the mode is, not where it lives: an address-keyed slot
    // choice moved with every build's layout, and whole-stack instruction
    // counts with it (the values returned are exact either way).
    const uint64_t m = mode.data_rate_bps ^ (static_cast<uint64_t>(mode.standard) << 56) ^
                       (static_cast<uint64_t>(mode.modulation_class) << 48);
    uint64_t h = s * 0x9e3779b97f4a7c15ull ^
                 (nbits + 0x632be59bd9b4e019ull) * 0xbf58476d1ce4e5b9ull ^
                 m * 0x94d049bb133111ebull;
    h ^= h >> 29;
    // Allocated on first use: most PHYs of a large network rarely decode,
    // and a small WifiPhy keeps the channel's per-receiver work in cache.
    if (!entries_) entries_ = std::make_unique<std::array<Entry, kSize>>();
    Entry& e = (*entries_)[h & (kSize - 1)];
    if (e.mode == &mode && e.sinr_bits == s && e.nbits == nbits) {
      ++hits_;
      return e.value;
    }
    ++misses_;
    e = Entry{&mode, s, nbits, swarmnet::ChunkSuccessRate(mode, sinr, nbits)};
    return e.value;
  }
  uint64_t Hits() const { return hits_; }
  uint64_t Misses() const { return misses_; }

 private:
  static constexpr size_t kSize = 128;  // 4 KiB per PHY
  struct Entry {
    const WifiMode* mode = nullptr;
    uint64_t sinr_bits = 0;
    uint64_t nbits = 0;
    double value = 0;
  };
  std::unique_ptr<std::array<Entry, kSize>> entries_;
  uint64_t hits_ = 0, misses_ = 0;
};

}  // namespace swarmnet
