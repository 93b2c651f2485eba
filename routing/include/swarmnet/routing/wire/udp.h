// UDP header (RFC 768) over IPv4.
//
//    0      7 8     15 16    23 24    31
//   +--------+--------+--------+--------+
//   |   Source Port   |    Dest Port    |
//   |     Length      |    Checksum     |
//   +--------+--------+--------+--------+
//
// The checksum covers a pseudo-header (source and destination address, zero,
// protocol 17, UDP length), the header and the data (RFC 768 "Fields"). A
// transmitted checksum of 0 means "none"; a computed 0 is therefore sent as
// 0xFFFF, its ones' complement equivalent (RFC 768; RFC 1122 §4.1.3.4).
#pragma once

#include <cassert>
#include <cstddef>
#include <cstdint>
#include <span>
#include <type_traits>

#include "swarmnet/core/byte-order.h"
#include "swarmnet/core/ipv4-address.h"
#include "swarmnet/core/result.h"
#include "swarmnet/routing/wire/internet-checksum.h"

namespace swarmnet::wire {

// Octet offsets of the fields (the only place they are written).
namespace udp_field {
constexpr size_t kSourcePort = 0;
constexpr size_t kDestinationPort = 2;
constexpr size_t kLength = 4;  // header + data, octets
constexpr size_t kChecksum = 6;
constexpr size_t kPayload = 8;  // = the header length
}  // namespace udp_field

// Ones' complement sum of the RFC 768 pseudo-header (for other code that
// wants to checksum UDP data in pieces).
void AddUdpPseudoHeader(InternetChecksum& sum, Ipv4Address src, Ipv4Address dst,
                        uint16_t udp_length);

struct UdpRepr;

// A view over bytes that start with a UDP header. `B` is `const uint8_t`
// (read-only) or `uint8_t` (fields can also be written in place).
template <class B>
class BasicUdpView {
  static_assert(std::is_same_v<std::remove_const_t<B>, uint8_t>);

 public:
  static constexpr size_t kHeaderLen = udp_field::kPayload;

  // < 8 bytes -> kTruncated; Length field < 8 -> kMalformed; Length field >
  // buffer -> kTruncated. Bytes past Length are not part of the view.
  static Result<BasicUdpView> Check(std::span<B> bytes) {
    if (bytes.size() < kHeaderLen) return Unexpected{ParseError::kTruncated};
    const size_t length = BasicUdpView(bytes).Length();
    if (length < kHeaderLen) return Unexpected{ParseError::kMalformed};
    if (length > bytes.size()) return Unexpected{ParseError::kTruncated};
    return BasicUdpView(bytes.first(length));
  }

  uint16_t SourcePort() const { return Load16(udp_field::kSourcePort); }
  uint16_t DestinationPort() const { return Load16(udp_field::kDestinationPort); }
  uint16_t Length() const { return Load16(udp_field::kLength); }
  uint16_t Checksum() const { return Load16(udp_field::kChecksum); }
  // True when the checksum field is 0 (sender computed none) or verifies.
  bool ChecksumValid(Ipv4Address src, Ipv4Address dst) const {
    if (Checksum() == 0) return true;  // RFC 768: "all zero ... no checksum"
    return Sum(src, dst) == 0;
  }

  std::span<B> Payload() const { return bytes_.subspan(udp_field::kPayload); }
  std::span<B> Bytes() const { return bytes_; }

  // In-place writers (mutable views only).
  void SetSourcePort(uint16_t v) requires(!std::is_const_v<B>) {
    Store16(udp_field::kSourcePort, v);
  }
  void SetDestinationPort(uint16_t v) requires(!std::is_const_v<B>) {
    Store16(udp_field::kDestinationPort, v);
  }
  void SetLength(uint16_t v) requires(!std::is_const_v<B>) { Store16(udp_field::kLength, v); }
  void SetChecksum(uint16_t v) requires(!std::is_const_v<B>) { Store16(udp_field::kChecksum, v); }
  // Computes the checksum over the pseudo-header and the octets of the view
  // (header and data, which must be in place) and writes it; a computed 0 is
  // sent as 0xFFFF.
  void FillChecksum(Ipv4Address src, Ipv4Address dst) requires(!std::is_const_v<B>) {
    SetChecksum(0);
    const uint16_t c = Sum(src, dst);
    SetChecksum(c == 0 ? 0xFFFF : c);
  }

 private:
  friend struct UdpRepr;  // Emit writes a header into bytes that do not hold one yet
  explicit BasicUdpView(std::span<B> b) : bytes_(b) {}
  uint16_t Load16(size_t at) const { return LoadBe16(bytes_.data() + at); }
  void Store16(size_t at, uint16_t v) requires(!std::is_const_v<B>) {
    StoreBe16(bytes_.data() + at, v);
  }
  uint16_t Sum(Ipv4Address src, Ipv4Address dst) const {
    InternetChecksum sum;
    AddUdpPseudoHeader(sum, src, dst, Length());
    sum.Add(bytes_);
    return sum.Finish();
  }

  std::span<B> bytes_;  // exactly Length bytes (after Check)
};

using UdpView = BasicUdpView<const uint8_t>;
using UdpMutView = BasicUdpView<uint8_t>;

struct UdpRepr {
  uint16_t src_port = 0;
  uint16_t dst_port = 0;
  uint16_t payload_len = 0;

  static Result<UdpRepr> Parse(const UdpView& view, Ipv4Address src, Ipv4Address dst,
                               ChecksumMode mode = ChecksumMode::kVerify);

  static constexpr size_t kHeaderLen = udp_field::kPayload;
  size_t BufferLen() const { return kHeaderLen + payload_len; }  // header + payload

  // `out` is the whole datagram, out.size() >= BufferLen(); its payload
  // (out[8 .. 8+payload_len)) must already be in place, because the checksum
  // covers it. Writes the 8 header bytes, checksum included, through the
  // view's setters. Requires BufferLen() <= 65535.
  void Emit(std::span<uint8_t> out, Ipv4Address src, Ipv4Address dst) const;

  friend bool operator==(const UdpRepr&, const UdpRepr&) = default;
};

}  // namespace swarmnet::wire
