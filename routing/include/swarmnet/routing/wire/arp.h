// ARP (RFC 826) for Ethernet-style 48-bit hardware addresses and IPv4.
//
//   | Hardware Type (1) | Protocol Type (0x0800) | HLEN (6) | PLEN (4) |
//   | Operation (1 = request, 2 = reply)                               |
//   | Sender HW (6) | Sender IP (4) | Target HW (6) | Target IP (4)    |
//
// 28 octets. On 802.11 the packet travels in an LLC/SNAP frame with EtherType
// 0x0806 (IEEE 802.11-2016 §5.1.4 / RFC 1042); that is the wifi layer's job.
#pragma once

#include <cassert>
#include <cstddef>
#include <cstdint>
#include <span>
#include <type_traits>

#include "swarmnet/core/byte-order.h"
#include "swarmnet/core/ipv4-address.h"
#include "swarmnet/core/mac48-address.h"
#include "swarmnet/core/result.h"

namespace swarmnet::wire {

namespace ether_type {
constexpr uint16_t kIpv4 = 0x0800;
constexpr uint16_t kArp = 0x0806;
}  // namespace ether_type

enum class ArpOperation : uint16_t { kRequest = 1, kReply = 2 };

// Octet offsets of the fixed fields (the only place they are written). The
// four addresses follow at kAddresses, HLEN or PLEN octets each, in the order
// sender hardware, sender protocol, target hardware, target protocol; the
// view computes their positions from HLEN and PLEN.
namespace arp_field {
constexpr size_t kHardwareType = 0;
constexpr size_t kProtocolType = 2;
constexpr size_t kHardwareLen = 4;
constexpr size_t kProtocolLen = 5;
constexpr size_t kOperation = 6;
constexpr size_t kAddresses = 8;
}  // namespace arp_field

struct ArpRepr;

// A view over bytes that start with an ARP packet. `B` is `const uint8_t`
// (read-only) or `uint8_t` (fields can also be written in place).
template <class B>
class BasicArpView {
  static_assert(std::is_same_v<std::remove_const_t<B>, uint8_t>);

 public:
  static constexpr size_t kFixedLen = arp_field::kAddresses;

  // < 8 bytes, or fewer than 8 + 2*HLEN + 2*PLEN -> kTruncated. Any hardware
  // or protocol type passes the check (it only guarantees the fields fit).
  static Result<BasicArpView> Check(std::span<B> bytes) {
    if (bytes.size() < kFixedLen) return Unexpected{ParseError::kTruncated};
    const size_t needed = BasicArpView(bytes).Len();
    if (bytes.size() < needed) return Unexpected{ParseError::kTruncated};
    return BasicArpView(bytes.first(needed));
  }

  uint16_t HardwareType() const { return LoadBe16(bytes_.data() + arp_field::kHardwareType); }
  uint16_t ProtocolType() const { return LoadBe16(bytes_.data() + arp_field::kProtocolType); }
  uint8_t HardwareLen() const { return bytes_[arp_field::kHardwareLen]; }
  uint8_t ProtocolLen() const { return bytes_[arp_field::kProtocolLen]; }
  uint16_t Operation() const { return LoadBe16(bytes_.data() + arp_field::kOperation); }
  std::span<B> SenderHardwareAddress() const { return bytes_.subspan(SenderHwAt(), HardwareLen()); }
  std::span<B> SenderProtocolAddress() const {
    return bytes_.subspan(SenderProtocolAt(), ProtocolLen());
  }
  std::span<B> TargetHardwareAddress() const { return bytes_.subspan(TargetHwAt(), HardwareLen()); }
  std::span<B> TargetProtocolAddress() const {
    return bytes_.subspan(TargetProtocolAt(), ProtocolLen());
  }

  // In-place writers (mutable views only). HLEN and PLEN place the
  // addresses, so they are written first; the address setters require
  // HLEN = 6 and PLEN = 4.
  void SetHardwareType(uint16_t v) requires(!std::is_const_v<B>) {
    StoreBe16(bytes_.data() + arp_field::kHardwareType, v);
  }
  void SetProtocolType(uint16_t v) requires(!std::is_const_v<B>) {
    StoreBe16(bytes_.data() + arp_field::kProtocolType, v);
  }
  void SetHardwareLen(uint8_t v) requires(!std::is_const_v<B>) {
    bytes_[arp_field::kHardwareLen] = v;
  }
  void SetProtocolLen(uint8_t v) requires(!std::is_const_v<B>) {
    bytes_[arp_field::kProtocolLen] = v;
  }
  void SetOperation(uint16_t v) requires(!std::is_const_v<B>) {
    StoreBe16(bytes_.data() + arp_field::kOperation, v);
  }
  void SetSenderHardwareAddress(const Mac48Address& a) requires(!std::is_const_v<B>) {
    assert(HardwareLen() == Mac48Address::kLen);
    a.CopyTo(bytes_.data() + SenderHwAt());
  }
  void SetSenderProtocolAddress(Ipv4Address a) requires(!std::is_const_v<B>) {
    assert(ProtocolLen() == Ipv4Address::kLen);
    a.CopyTo(bytes_.data() + SenderProtocolAt());
  }
  void SetTargetHardwareAddress(const Mac48Address& a) requires(!std::is_const_v<B>) {
    assert(HardwareLen() == Mac48Address::kLen);
    a.CopyTo(bytes_.data() + TargetHwAt());
  }
  void SetTargetProtocolAddress(Ipv4Address a) requires(!std::is_const_v<B>) {
    assert(ProtocolLen() == Ipv4Address::kLen);
    a.CopyTo(bytes_.data() + TargetProtocolAt());
  }

 private:
  friend struct ArpRepr;  // Emit writes a packet into bytes that do not hold one yet
  explicit BasicArpView(std::span<B> b) : bytes_(b) {}
  size_t SenderHwAt() const { return arp_field::kAddresses; }
  size_t SenderProtocolAt() const { return SenderHwAt() + HardwareLen(); }
  size_t TargetHwAt() const { return SenderProtocolAt() + ProtocolLen(); }
  size_t TargetProtocolAt() const { return TargetHwAt() + HardwareLen(); }
  size_t Len() const { return TargetProtocolAt() + ProtocolLen(); }

  std::span<B> bytes_;
};

using ArpView = BasicArpView<const uint8_t>;
using ArpMutView = BasicArpView<uint8_t>;

struct ArpRepr {
  static constexpr uint16_t kHardwareTypeEthernet = 1;  // IANA ARP hardware type
  static constexpr size_t kLen =
      arp_field::kAddresses + 2 * (Mac48Address::kLen + Ipv4Address::kLen);

  ArpOperation operation = ArpOperation::kRequest;
  Mac48Address sender_hw{};
  Ipv4Address sender_ip{};
  Mac48Address target_hw{};  // ignored (conventionally zero) in a request
  Ipv4Address target_ip{};

  // kUnsupported unless htype 1, ptype 0x0800, hlen 6, plen 4 and op 1 or 2
  // (other operations, e.g. RARP's 3/4 of RFC 903, are valid but not ours).
  static Result<ArpRepr> Parse(const ArpView& view);

  size_t BufferLen() const { return kLen; }
  // Writes the 28 octets through the view's setters; out.size() >= 28.
  void Emit(std::span<uint8_t> out) const;

  friend bool operator==(const ArpRepr&, const ArpRepr&) = default;
};

}  // namespace swarmnet::wire
