// IPv4 header (RFC 791 §3.1): view over the bytes and parsed representation.
//
//    0                   1                   2                   3
//    0 1 2 3 4 5 6 7 8 9 0 1 2 3 4 5 6 7 8 9 0 1 2 3 4 5 6 7 8 9 0 1
//   +-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+-+
//   |Version|  IHL  |   DSCP    |ECN|          Total Length         |
//   |         Identification        |Flags|      Fragment Offset    |
//   |  Time to Live |    Protocol   |         Header Checksum       |
//   |                       Source Address                          |
//   |                    Destination Address                        |
//   |                    Options (IHL > 5)                          |
//
// DSCP/ECN replace the old TOS octet (RFC 2474 §3, RFC 3168 §5). swarmnet never
// fragments: a fragment (MF set or offset != 0) parses as kUnsupported. Options
// are skipped on parse and never emitted.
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

// IANA "Assigned Internet Protocol Numbers" for the Protocol field.
namespace ip_protocol {
constexpr uint8_t kIcmp = 1;
constexpr uint8_t kTcp = 6;
constexpr uint8_t kUdp = 17;
constexpr uint8_t kDsr = 48;  // RFC 4728 §6.1 ("MANET protocols" 138 is not DSR)
}  // namespace ip_protocol

// Where each field sits (octet offsets from the start of the header) and the
// masks of the fields that share an octet or a word. The only place these
// numbers are written; the view reads and writes through them.
namespace ipv4_field {
constexpr size_t kVersionIhl = 0;  // Version (high nibble), IHL (low nibble)
constexpr unsigned kVersionShift = 4;
constexpr uint8_t kIhlMask = 0x0F;
constexpr size_t kIhlUnit = 4;  // IHL counts 32-bit words
constexpr size_t kDscpEcn = 1;  // DSCP (high 6 bits), ECN (low 2 bits)
constexpr unsigned kDscpShift = 2;
constexpr uint8_t kEcnMask = 0x03;
constexpr size_t kTotalLength = 2;
constexpr size_t kIdentification = 4;
constexpr size_t kFlagsFragment = 6;  // 16 bits: Flags (3), Fragment Offset (13)
constexpr size_t kTtl = 8;
constexpr size_t kProtocol = 9;
constexpr size_t kChecksum = 10;
constexpr size_t kSource = 12;
constexpr size_t kDestination = 16;
constexpr size_t kOptions = 20;  // = the header length without options

constexpr uint16_t kReservedFlag = 0x8000;  // "must be zero"
constexpr uint16_t kDontFragment = 0x4000;
constexpr uint16_t kMoreFragments = 0x2000;
constexpr uint16_t kFragmentOffsetMask = 0x1FFF;  // in 8-octet units
}  // namespace ipv4_field

struct Ipv4Repr;

// A view over bytes that start with an IPv4 header. `B` is `const uint8_t`
// (read-only) or `uint8_t` (fields can also be written in place: a router's
// TTL decrement, or Ipv4Repr::Emit).
template <class B>
class BasicIpv4View {
  static_assert(std::is_same_v<std::remove_const_t<B>, uint8_t>);

 public:
  static constexpr size_t kMinHeaderLen = ipv4_field::kOptions;

  // Up-front check, in this order:
  //   < 20 bytes                       -> kTruncated
  //   version != 4                     -> kUnsupported
  //   IHL < 5 or IHL*4 > total length  -> kMalformed
  //   total length > buffer            -> kTruncated
  // Bytes past Total Length (link-layer padding) are not part of the view.
  static Result<BasicIpv4View> Check(std::span<B> bytes) {
    if (bytes.size() < kMinHeaderLen) return Unexpected{ParseError::kTruncated};
    const BasicIpv4View v(bytes);
    if (v.Version() != 4) return Unexpected{ParseError::kUnsupported};
    const size_t header_len = v.HeaderLen();
    const size_t total_len = v.TotalLen();
    if (header_len < kMinHeaderLen || header_len > total_len) {
      return Unexpected{ParseError::kMalformed};
    }
    if (total_len > bytes.size()) return Unexpected{ParseError::kTruncated};
    return BasicIpv4View(bytes.first(total_len));
  }

  uint8_t Version() const { return bytes_[ipv4_field::kVersionIhl] >> ipv4_field::kVersionShift; }
  size_t HeaderLen() const {
    return size_t{static_cast<uint8_t>(bytes_[ipv4_field::kVersionIhl] & ipv4_field::kIhlMask)} *
           ipv4_field::kIhlUnit;
  }
  uint8_t Dscp() const { return bytes_[ipv4_field::kDscpEcn] >> ipv4_field::kDscpShift; }
  uint8_t Ecn() const { return bytes_[ipv4_field::kDscpEcn] & ipv4_field::kEcnMask; }
  uint16_t TotalLen() const { return Load16(ipv4_field::kTotalLength); }
  uint16_t Identification() const { return Load16(ipv4_field::kIdentification); }
  bool DontFragment() const {
    return (Load16(ipv4_field::kFlagsFragment) & ipv4_field::kDontFragment) != 0;
  }
  bool MoreFragments() const {
    return (Load16(ipv4_field::kFlagsFragment) & ipv4_field::kMoreFragments) != 0;
  }
  uint16_t FragmentOffset() const {
    return Load16(ipv4_field::kFlagsFragment) & ipv4_field::kFragmentOffsetMask;
  }
  uint8_t Ttl() const { return bytes_[ipv4_field::kTtl]; }
  uint8_t Protocol() const { return bytes_[ipv4_field::kProtocol]; }
  uint16_t HeaderChecksum() const { return Load16(ipv4_field::kChecksum); }
  Ipv4Address Source() const { return Ipv4Address::FromBytes(bytes_.data() + ipv4_field::kSource); }
  Ipv4Address Destination() const {
    return Ipv4Address::FromBytes(bytes_.data() + ipv4_field::kDestination);
  }
  // RFC 1071 §1: summing the header including its checksum gives all ones.
  bool ChecksumValid() const { return ComputeInternetChecksum(Header()) == 0; }

  std::span<B> Options() const {
    return bytes_.subspan(ipv4_field::kOptions, HeaderLen() - ipv4_field::kOptions);
  }
  std::span<B> Payload() const { return bytes_.subspan(HeaderLen()); }
  std::span<B> Bytes() const { return bytes_; }  // header + payload

  // In-place writers (mutable views only). Values wider than their field are
  // masked to it. A writer does not update the checksum: FillChecksum does.
  void SetVersion(uint8_t v) requires(!std::is_const_v<B>) {
    B& o = bytes_[ipv4_field::kVersionIhl];
    o = static_cast<uint8_t>((v << ipv4_field::kVersionShift) | (o & ipv4_field::kIhlMask));
  }
  // `len` in octets, a multiple of 4 up to 60.
  void SetHeaderLen(size_t len) requires(!std::is_const_v<B>) {
    assert(len % ipv4_field::kIhlUnit == 0 && len / ipv4_field::kIhlUnit <= ipv4_field::kIhlMask);
    B& o = bytes_[ipv4_field::kVersionIhl];
    o = static_cast<uint8_t>((o & ~ipv4_field::kIhlMask) |
                             ((len / ipv4_field::kIhlUnit) & ipv4_field::kIhlMask));
  }
  void SetDscp(uint8_t dscp) requires(!std::is_const_v<B>) {
    B& o = bytes_[ipv4_field::kDscpEcn];
    o = static_cast<uint8_t>(((dscp << ipv4_field::kDscpShift) & ~ipv4_field::kEcnMask) |
                             (o & ipv4_field::kEcnMask));
  }
  void SetEcn(uint8_t ecn) requires(!std::is_const_v<B>) {
    B& o = bytes_[ipv4_field::kDscpEcn];
    o = static_cast<uint8_t>((o & ~ipv4_field::kEcnMask) | (ecn & ipv4_field::kEcnMask));
  }
  void SetTotalLen(uint16_t v) requires(!std::is_const_v<B>) {
    Store16(ipv4_field::kTotalLength, v);
  }
  void SetIdentification(uint16_t v) requires(!std::is_const_v<B>) {
    Store16(ipv4_field::kIdentification, v);
  }
  // Clears the three flag bits (the reserved one included, RFC 791 "must be zero").
  void ClearFlags() requires(!std::is_const_v<B>) {
    Store16(ipv4_field::kFlagsFragment,
            Load16(ipv4_field::kFlagsFragment) & ipv4_field::kFragmentOffsetMask);
  }
  void SetDontFragment(bool df) requires(!std::is_const_v<B>) {
    SetFlag(ipv4_field::kDontFragment, df);
  }
  void SetMoreFragments(bool mf) requires(!std::is_const_v<B>) {
    SetFlag(ipv4_field::kMoreFragments, mf);
  }
  void SetFragmentOffset(uint16_t offset) requires(!std::is_const_v<B>) {
    const uint16_t w = Load16(ipv4_field::kFlagsFragment);
    Store16(ipv4_field::kFlagsFragment,
            static_cast<uint16_t>((w & ~ipv4_field::kFragmentOffsetMask) |
                                  (offset & ipv4_field::kFragmentOffsetMask)));
  }
  void SetTtl(uint8_t v) requires(!std::is_const_v<B>) { bytes_[ipv4_field::kTtl] = v; }
  void SetProtocol(uint8_t v) requires(!std::is_const_v<B>) { bytes_[ipv4_field::kProtocol] = v; }
  void SetHeaderChecksum(uint16_t v) requires(!std::is_const_v<B>) {
    Store16(ipv4_field::kChecksum, v);
  }
  void SetSource(Ipv4Address a) requires(!std::is_const_v<B>) {
    a.CopyTo(bytes_.data() + ipv4_field::kSource);
  }
  void SetDestination(Ipv4Address a) requires(!std::is_const_v<B>) {
    a.CopyTo(bytes_.data() + ipv4_field::kDestination);
  }
  // Computes the header checksum over HeaderLen() octets and writes it.
  void FillChecksum() requires(!std::is_const_v<B>) {
    SetHeaderChecksum(0);
    SetHeaderChecksum(ComputeInternetChecksum(Header()));
  }

  // A router's forwarding step: decrements TTL and patches the header
  // checksum incrementally (RFC 1624 eqn. 3; RFC 1812 §5.3.1 / §4.2.2.6)
  // instead of summing the header again. Returns false (and changes nothing)
  // if TTL is already 0 or 1: the router must then discard the datagram
  // (RFC 1812 §5.3.1).
  bool DecrementTtl() requires(!std::is_const_v<B>) {
    if (Ttl() <= 1) return false;
    // TTL shares a 16-bit word with Protocol.
    static_assert(ipv4_field::kProtocol == ipv4_field::kTtl + 1 && ipv4_field::kTtl % 2 == 0);
    const uint16_t old_word = Load16(ipv4_field::kTtl);
    SetTtl(static_cast<uint8_t>(Ttl() - 1));
    SetHeaderChecksum(
        IncrementalChecksumUpdate(HeaderChecksum(), old_word, Load16(ipv4_field::kTtl)));
    return true;
  }

 private:
  friend struct Ipv4Repr;  // Emit writes a header into bytes that do not hold one yet
  explicit BasicIpv4View(std::span<B> b) : bytes_(b) {}
  uint16_t Load16(size_t at) const { return LoadBe16(bytes_.data() + at); }
  void Store16(size_t at, uint16_t v) requires(!std::is_const_v<B>) {
    StoreBe16(bytes_.data() + at, v);
  }
  void SetFlag(uint16_t mask, bool on) requires(!std::is_const_v<B>) {
    const uint16_t w = Load16(ipv4_field::kFlagsFragment);
    Store16(ipv4_field::kFlagsFragment, static_cast<uint16_t>(on ? (w | mask) : (w & ~mask)));
  }
  std::span<B> Header() const { return bytes_.first(HeaderLen()); }

  std::span<B> bytes_;  // exactly Total Length bytes (after Check)
};

using Ipv4View = BasicIpv4View<const uint8_t>;
using Ipv4MutView = BasicIpv4View<uint8_t>;

struct Ipv4Repr {
  Ipv4Address src{};
  Ipv4Address dst{};
  uint8_t protocol = 0;
  uint8_t ttl = 64;  // RFC 1700 / IANA recommended default
  uint8_t dscp = 0;
  uint8_t ecn = 0;
  uint16_t identification = 0;
  bool dont_fragment = false;
  uint16_t payload_len = 0;

  // kBadChecksum (if verifying) before kUnsupported for fragments: a corrupted
  // header's flags cannot be trusted.
  static Result<Ipv4Repr> Parse(const Ipv4View& view, ChecksumMode mode = ChecksumMode::kVerify);

  static constexpr size_t kHeaderLen = ipv4_field::kOptions;
  size_t BufferLen() const { return kHeaderLen; }  // header only; emitted without options
  size_t TotalLen() const { return kHeaderLen + payload_len; }

  // Writes the 20-byte header, checksum included, into out[0..20), through
  // the view's setters. The payload (payload_len bytes) is the caller's to
  // place after it. Requires out.size() >= BufferLen() and TotalLen() <= 65535.
  void Emit(std::span<uint8_t> out) const;

  friend bool operator==(const Ipv4Repr&, const Ipv4Repr&) = default;
};

}  // namespace swarmnet::wire
