#include "swarmnet/core/crc32.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string_view>
#include <vector>

namespace swarmnet {
namespace {

std::span<const uint8_t> AsBytes(std::string_view s) {
  return {reinterpret_cast<const uint8_t*>(s.data()), s.size()};
}

// An independent formulation of the same CRC: the textbook MSB-first shift
// register with the *unreflected* polynomial 0x04C11DB7, fed each input byte
// bit-reversed and reading the register out bit-reversed (which is what
// "reflected in/out" means in Williams' "A Painless Guide to CRC Error
// Detection Algorithms", 1993, §15). Shares no code or table with crc32.cc.
uint8_t Reverse8(uint8_t b) {
  uint8_t r = 0;
  for (int i = 0; i < 8; ++i) r = static_cast<uint8_t>(r | (((b >> i) & 1) << (7 - i)));
  return r;
}
uint32_t Reverse32(uint32_t v) {
  uint32_t r = 0;
  for (int i = 0; i < 32; ++i) r |= ((v >> i) & 1u) << (31 - i);
  return r;
}
uint32_t ReferenceCrc32(std::span<const uint8_t> data) {
  uint32_t reg = 0xFFFFFFFF;
  for (uint8_t byte : data) {
    reg ^= uint32_t{Reverse8(byte)} << 24;
    for (int k = 0; k < 8; ++k) reg = (reg & 0x80000000u) ? (reg << 1) ^ 0x04C11DB7u : reg << 1;
  }
  return Reverse32(reg) ^ 0xFFFFFFFF;
}

TEST(Crc32Test, CatalogueCheckValue) {
  // CRC-32/ISO-HDLC check value (Cook's CRC catalogue; also zlib's crc32()).
  EXPECT_EQ(Crc32(AsBytes("123456789")), 0xCBF43926u);
}

TEST(Crc32Test, PublishedVectors) {
  EXPECT_EQ(Crc32({}), 0x00000000u);
  // Values of zlib.crc32() (Python 3), a separate implementation.
  EXPECT_EQ(Crc32(AsBytes("a")), 0xE8B7BE43u);
  EXPECT_EQ(Crc32(AsBytes("The quick brown fox jumps over the lazy dog")), 0x414FA339u);
}

TEST(Crc32Test, MatchesBitwiseReferenceOnRandomInputs) {
  std::mt19937 rng(12345);
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<uint8_t> data(rng() % 200);  // covers every length mod 4
    for (auto& b : data) b = static_cast<uint8_t>(rng());
    ASSERT_EQ(Crc32(data), ReferenceCrc32(data)) << "length " << data.size();
  }
}

TEST(Crc32Test, UpdateEqualsOneShot) {
  std::mt19937 rng(7);
  std::vector<uint8_t> data(257);
  for (auto& b : data) b = static_cast<uint8_t>(rng());
  const std::span<const uint8_t> all(data);
  for (size_t split = 0; split <= data.size(); split += 13) {
    EXPECT_EQ(Crc32Update(Crc32(all.first(split)), all.subspan(split)), Crc32(all));
  }
}

TEST(Crc32Test, ResidueOfMessageWithItsCrc) {
  std::mt19937 rng(99);
  for (int trial = 0; trial < 100; ++trial) {
    std::vector<uint8_t> data(rng() % 64);
    for (auto& b : data) b = static_cast<uint8_t>(rng());
    const uint32_t crc = Crc32(data);
    for (int i = 0; i < 4; ++i) data.push_back(static_cast<uint8_t>(crc >> (8 * i)));
    EXPECT_EQ(Crc32(data), kCrc32Residue);
  }
}

TEST(Crc32Test, DetectsEverySingleBitError) {
  std::vector<uint8_t> data(40);
  for (size_t i = 0; i < data.size(); ++i) data[i] = static_cast<uint8_t>(i * 37);
  const uint32_t good = Crc32(data);
  for (size_t bit = 0; bit < data.size() * 8; ++bit) {
    data[bit / 8] ^= static_cast<uint8_t>(1u << (bit % 8));
    EXPECT_NE(Crc32(data), good) << "bit " << bit;
    data[bit / 8] ^= static_cast<uint8_t>(1u << (bit % 8));
  }
}

}  // namespace
}  // namespace swarmnet
