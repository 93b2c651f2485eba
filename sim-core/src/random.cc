#include "swarmnet/core/random.h"

#include <boost/random/bernoulli_distribution.hpp>
#include <boost/random/normal_distribution.hpp>
#include <boost/random/uniform_01.hpp>
#include <boost/random/uniform_int_distribution.hpp>
#include <boost/random/uniform_real_distribution.hpp>
#include <stdexcept>

namespace swarmnet {
namespace {

constexpr uint64_t SplitMix64(uint64_t& x) {
  uint64_t z = (x += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

}  // namespace

Xoshiro256pp::Xoshiro256pp(uint64_t seed) {
  // SplitMix64 is the seeding procedure recommended by xoshiro's authors; it
  // never yields the all-zero state.
  for (uint64_t& w : s_) w = SplitMix64(seed);
}

uint64_t StreamKey(uint64_t seed, uint64_t run, std::string_view name, uint64_t index) {
  uint64_t h = 0xcbf29ce484222325ull;  // FNV-1a offset basis
  for (char c : name) {
    h ^= static_cast<uint8_t>(c);
    h *= 0x100000001b3ull;
  }
  uint64_t state = seed;
  uint64_t k = SplitMix64(state);
  state = k ^ run;
  k = SplitMix64(state);
  state = k ^ h;
  k = SplitMix64(state);
  state = k ^ index;
  return SplitMix64(state);
}

double RandomStream::Uniform() { return boost::random::uniform_01<double>()(engine_); }

double RandomStream::Uniform(double lo, double hi) {
  if (!(lo < hi)) throw std::invalid_argument("RandomStream::Uniform: need lo < hi");
  return boost::random::uniform_real_distribution<double>(lo, hi)(engine_);
}

void RandomStream::ThrowBadMean() {
  throw std::invalid_argument("RandomStream::Exponential: need mean > 0");
}

double RandomStream::Normal(double mean, double stddev) {
  if (!(stddev >= 0)) throw std::invalid_argument("RandomStream::Normal: need stddev >= 0");
  return boost::random::normal_distribution<double>(mean, stddev)(engine_);
}

int64_t RandomStream::Integer(int64_t lo, int64_t hi) {
  if (lo > hi) throw std::invalid_argument("RandomStream::Integer: need lo <= hi");
  return boost::random::uniform_int_distribution<int64_t>(lo, hi)(engine_);
}

bool RandomStream::Bernoulli(double p) {
  if (!(p >= 0 && p <= 1)) throw std::invalid_argument("RandomStream::Bernoulli: need 0 <= p <= 1");
  return boost::random::bernoulli_distribution<double>(p)(engine_);
}

}  // namespace swarmnet
