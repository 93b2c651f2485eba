// A 48-bit IEEE MAC address (EUI-48), as carried in 802.11 Address fields.
//
// Bit conventions follow IEEE Std 802-2014 §8.2: in the first octet as
// transmitted, bit 0 (the least significant bit) is the Individual/Group bit
// and bit 1 the Universal/Local bit. Addresses print in the canonical
// hexadecimal form "00:00:00:00:00:01" (IEEE 802 §9.2.1, colon-separated as
// Wireshark and ns-3 print them).
#pragma once

#include <array>
#include <compare>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "swarmnet/core/result.h"

namespace swarmnet {

class Mac48Address {
 public:
  static constexpr size_t kLen = 6;

  constexpr Mac48Address() = default;  // 00:00:00:00:00:00
  constexpr explicit Mac48Address(const std::array<uint8_t, kLen>& bytes) : bytes_(bytes) {}

  // Reads the 6 octets at `p` (the caller has checked the length).
  static constexpr Mac48Address FromBytes(const uint8_t* p) {
    Mac48Address a;
    for (size_t i = 0; i < kLen; ++i) a.bytes_[i] = p[i];
    return a;
  }
  static constexpr Mac48Address Broadcast() {
    return Mac48Address({0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF});
  }
  // Node 0 gets 00:00:00:00:00:01, node 1 00:00:00:00:00:02, ...: the same
  // sequence ns-3's Mac48Address::Allocate() hands out, so traces of the two
  // simulators line up and the all-zero address never appears on the air. The
  // results are individual (group bit 0) and never broadcast.
  static constexpr Mac48Address FromNodeIndex(uint32_t index) {
    const uint64_t v = uint64_t{index} + 1;
    Mac48Address a;
    for (size_t i = 0; i < kLen; ++i) a.bytes_[kLen - 1 - i] = static_cast<uint8_t>(v >> (8 * i));
    return a;
  }
  // Inverse of FromNodeIndex; nullopt for addresses it does not produce.
  constexpr std::optional<uint32_t> ToNodeIndex() const {
    uint64_t v = 0;
    for (uint8_t b : bytes_) v = (v << 8) | b;
    if (v == 0 || v > uint64_t{UINT32_MAX} + 1) return std::nullopt;
    return static_cast<uint32_t>(v - 1);
  }
  // Accepts exactly six two-digit hex octets separated by ':' (either case).
  static Result<Mac48Address> Parse(std::string_view text);

  constexpr void CopyTo(uint8_t* out) const {
    for (size_t i = 0; i < kLen; ++i) out[i] = bytes_[i];
  }
  constexpr const std::array<uint8_t, kLen>& Bytes() const { return bytes_; }

  constexpr bool IsBroadcast() const { return *this == Broadcast(); }
  // Group (multicast or broadcast) addresses have the I/G bit set.
  constexpr bool IsGroup() const { return (bytes_[0] & 0x01) != 0; }
  constexpr bool IsLocallyAdministered() const { return (bytes_[0] & 0x02) != 0; }

  std::string ToString() const;

  friend constexpr auto operator<=>(const Mac48Address&, const Mac48Address&) = default;

 private:
  std::array<uint8_t, kLen> bytes_{};
};

std::ostream& operator<<(std::ostream& os, const Mac48Address& a);

}  // namespace swarmnet

template <>
struct std::hash<swarmnet::Mac48Address> {
  size_t operator()(const swarmnet::Mac48Address& a) const noexcept {
    uint64_t v = 0;
    for (uint8_t b : a.Bytes()) v = (v << 8) | b;
    return std::hash<uint64_t>{}(v);
  }
};
