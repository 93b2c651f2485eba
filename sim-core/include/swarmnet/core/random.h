// Reproducible, independent random-number streams.
//
// A stream is keyed by (global seed, run number, stream name[, index]), not by
// creation order, so adding a node or an extra draw in one component never
// shifts another component's sequence. The engine is xoshiro256++ (Blackman &
// Vigna 2019: 32 bytes of state, so thousands of streams are cheap, and it
// passes BigCrush); the distributions are Boost.Random's, whose algorithms are
// fixed in code, so the same key gives the same numbers on every platform and
// standard library (std:: distributions are implementation-defined).
//
// Independence: each stream's state is derived by SplitMix64 from a 64-bit
// hash of its key. Two streams overlap only if their start points fall within
// one sequence length of each other on the 2^256 cycle, which for any
// realistic number of streams and draws is vanishingly unlikely.
#pragma once

#include <boost/random/exponential_distribution.hpp>
#include <cstdint>
#include <limits>
#include <string_view>

namespace swarmnet {

class Xoshiro256pp {
 public:
  using result_type = uint64_t;
  explicit Xoshiro256pp(uint64_t seed);
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return std::numeric_limits<result_type>::max(); }
  result_type operator()() {
    const uint64_t result = Rotl(s_[0] + s_[3], 23) + s_[0];
    const uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = Rotl(s_[3], 45);
    return result;
  }

 private:
  static constexpr uint64_t Rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  uint64_t s_[4];
};

// Stable 64-bit key of a stream (FNV-1a over the name, mixed with the rest).
uint64_t StreamKey(uint64_t seed, uint64_t run, std::string_view name, uint64_t index);

class RandomStream {
 public:
  RandomStream(uint64_t seed, uint64_t run, std::string_view name, uint64_t index = 0)
      : engine_(StreamKey(seed, run, name, index)) {}

  double Uniform();                      // [0, 1)
  double Uniform(double lo, double hi);  // [lo, hi)
  // mean > 0. Inline: it is on the hold model's path (one draw per event)
  // and on every backoff; the distribution is Boost's, as before.
  double Exponential(double mean) {
    if (!(mean > 0)) [[unlikely]]
      ThrowBadMean();
    return boost::random::exponential_distribution<double>(1.0 / mean)(engine_);
  }
  double Normal(double mean, double stddev);
  int64_t Integer(int64_t lo, int64_t hi);  // inclusive [lo, hi]
  bool Bernoulli(double p);

  // For Boost.Random distributions not wrapped above.
  Xoshiro256pp& Engine() { return engine_; }

 private:
  [[noreturn]] static void ThrowBadMean();
  Xoshiro256pp engine_;
};

}  // namespace swarmnet
