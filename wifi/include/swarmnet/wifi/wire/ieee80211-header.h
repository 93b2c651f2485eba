// The 802.11 MAC header of the frames an IBSS DCF station sends
// (IEEE 802.11-2016 §9.2.3 general format, §9.3.1 control, §9.3.2 data).
//
//   Data (§9.3.2.1, ToDS = FromDS = 0, Table 9-26), 24 octets:
//     FC(2) Duration/ID(2) Address1 = DA(6) Address2 = SA(6) Address3 = BSSID(6)
//     SequenceControl(2)
//   RTS (§9.3.1.2), 16 octets:  FC(2) Duration(2) RA(6) TA(6)
//   CTS (§9.3.1.3), 10 octets:  FC(2) Duration(2) RA(6)
//   Ack (§9.3.1.4), 10 octets:  FC(2) Duration(2) RA(6)
// followed by the frame body (data only) and the 4-octet FCS (see fcs.h).
// In an IBSS, DA = RA and SA = TA (Table 9-26), so Address1/Address2 are both.
//
// All multi-octet fields are little-endian (§9.2.2).
#pragma once

#include <cassert>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <type_traits>

#include "swarmnet/core/byte-order.h"
#include "swarmnet/core/mac48-address.h"
#include "swarmnet/core/result.h"
#include "swarmnet/wifi/wire/frame-control.h"

namespace swarmnet::wire {

// Duration/ID (§9.2.4.2, Table 9-3): bit 15 = 0 means bits 0-14 are a
// duration in microseconds, so 32767 µs is the largest expressible NAV.
inline constexpr uint16_t kMaxDurationUs = 0x7FFF;
// Sequence Control (§9.2.4.4): 12-bit sequence number, 4-bit fragment number.
inline constexpr uint16_t kMaxSequenceNumber = 0x0FFF;
inline constexpr uint8_t kMaxFragmentNumber = 0x0F;

// MAC header length (without body or FCS) of each frame kind.
constexpr size_t HeaderLen(FrameKind kind) {
  switch (kind) {
    case FrameKind::kData:
      return 24;
    case FrameKind::kRts:
      return 16;
    case FrameKind::kCts:
    case FrameKind::kAck:
      return 10;
  }
  return 0;
}
constexpr bool HasAddr2(FrameKind k) { return k == FrameKind::kData || k == FrameKind::kRts; }
constexpr bool HasAddr3AndSequence(FrameKind k) { return k == FrameKind::kData; }

// A view over bytes that start with an 802.11 MAC header. `B` is `const
// uint8_t` (read-only) or `uint8_t` (fields can also be rewritten in place, e.g.
// the Retry bit on a retransmission; the FCS must then be rewritten).
template <class B>
class BasicIeee80211HeaderView {
  static_assert(std::is_same_v<std::remove_const_t<B>, uint8_t>);

 public:
  // Rejects what it cannot size: a protocol version other than 0 or a
  // ToDS/FromDS combination other than IBSS (kUnsupported), a type/subtype
  // outside FrameKind (kUnsupported), fewer bytes than the header (kTruncated).
  static Result<BasicIeee80211HeaderView> Check(std::span<B> bytes) {
    if (bytes.size() < 2) return Unexpected(ParseError::kTruncated);
    const FrameControlRepr fc = FrameControlRepr::Unpack(LoadLe16(bytes.data()));
    if (fc.protocol_version != 0 || fc.to_ds || fc.from_ds) {
      return Unexpected(ParseError::kUnsupported);
    }
    const std::optional<FrameKind> kind = KindFromTypeSubtype(fc.type, fc.subtype);
    if (!kind) return Unexpected(ParseError::kUnsupported);
    if (bytes.size() < swarmnet::wire::HeaderLen(*kind)) {
      return Unexpected(ParseError::kTruncated);
    }
    return BasicIeee80211HeaderView(bytes, *kind);
  }

  FrameKind Kind() const { return kind_; }
  size_t HeaderLen() const { return swarmnet::wire::HeaderLen(kind_); }
  FrameControlRepr Fc() const { return FrameControlRepr::Unpack(LoadLe16(bytes_.data())); }
  uint16_t DurationId() const { return LoadLe16(bytes_.data() + 2); }
  Mac48Address Addr1() const { return Mac48Address::FromBytes(bytes_.data() + 4); }
  Mac48Address Addr2() const {
    assert(HasAddr2(kind_));
    return Mac48Address::FromBytes(bytes_.data() + 10);
  }
  Mac48Address Addr3() const {
    assert(HasAddr3AndSequence(kind_));
    return Mac48Address::FromBytes(bytes_.data() + 16);
  }
  constexpr uint16_t SequenceControl() const {
    assert(HasAddr3AndSequence(kind_));
    return LoadLe16(bytes_.data() + 22);
  }
  // Everything after the MAC header (frame body, and the FCS if present).
  std::span<B> Rest() const { return bytes_.subspan(HeaderLen()); }
  std::span<B> Bytes() const { return bytes_; }

  // In-place writers (mutable views only). They may not change the kind.
  void SetFlags(const FrameFlags& flags) requires(!std::is_const_v<B>) {
    FrameControlRepr fc = Fc();
    fc.flags = flags;
    StoreLe16(bytes_.data(), fc.Pack());
  }
  void SetRetry(bool retry) requires(!std::is_const_v<B>) {
    FrameControlRepr fc = Fc();
    fc.flags.retry = retry;
    StoreLe16(bytes_.data(), fc.Pack());
  }
  void SetDurationId(uint16_t v) requires(!std::is_const_v<B>) { StoreLe16(bytes_.data() + 2, v); }
  void SetAddr1(const Mac48Address& a) requires(!std::is_const_v<B>) {
    a.CopyTo(bytes_.data() + 4);
  }
  void SetAddr2(const Mac48Address& a) requires(!std::is_const_v<B>) {
    assert(HasAddr2(kind_));
    a.CopyTo(bytes_.data() + 10);
  }
  void SetAddr3(const Mac48Address& a) requires(!std::is_const_v<B>) {
    assert(HasAddr3AndSequence(kind_));
    a.CopyTo(bytes_.data() + 16);
  }
  void SetSequenceControl(uint16_t v) requires(!std::is_const_v<B>) {
    assert(HasAddr3AndSequence(kind_));
    StoreLe16(bytes_.data() + 22, v);
  }

 private:
  BasicIeee80211HeaderView(std::span<B> bytes, FrameKind kind) : bytes_(bytes), kind_(kind) {}
  std::span<B> bytes_;
  FrameKind kind_;
};

using Ieee80211HeaderView = BasicIeee80211HeaderView<const uint8_t>;
using Ieee80211HeaderMutView = BasicIeee80211HeaderView<uint8_t>;

// The meaning of an 802.11 MAC header. Fields a kind does not carry (addr2 of
// CTS/Ack; addr3 and sequence control of control frames) are ignored by Emit
// and left at their defaults by Parse; build reprs with the factories below so
// that Parse(Emit(h)) == h.
struct Ieee80211HeaderRepr {
  FrameKind kind = FrameKind::kData;
  FrameFlags flags;
  uint16_t duration_us = 0;      // NAV to set, µs, <= kMaxDurationUs
  Mac48Address addr1;            // RA (= DA in an IBSS)
  Mac48Address addr2;            // TA (= SA); data and RTS only
  Mac48Address addr3;            // BSSID; data only
  uint16_t sequence_number = 0;  // data only, <= kMaxSequenceNumber
  uint8_t fragment_number = 0;   // data only, <= kMaxFragmentNumber

  static Ieee80211HeaderRepr Data(const Mac48Address& da, const Mac48Address& sa,
                                  const Mac48Address& bssid, uint16_t sequence_number,
                                  uint16_t duration_us = 0, FrameFlags flags = {});
  static Ieee80211HeaderRepr Rts(const Mac48Address& ra, const Mac48Address& ta,
                                 uint16_t duration_us);
  static Ieee80211HeaderRepr Cts(const Mac48Address& ra, uint16_t duration_us);
  static Ieee80211HeaderRepr Ack(const Mac48Address& ra, uint16_t duration_us);

  // Duration/ID values with bit 15 set (CFP, PS-Poll AID; Table 9-3) are
  // kUnsupported: an IBSS DCF never sends them.
  static Result<Ieee80211HeaderRepr> Parse(const Ieee80211HeaderView& view);
  constexpr size_t BufferLen() const { return HeaderLen(kind); }
  // Writes exactly BufferLen() octets at the start of `out`.
  void Emit(std::span<uint8_t> out) const;

  // Sequence Control as transmitted: fragment number in B0-B3, sequence
  // number in B4-B15 (§9.2.4.4.1, Figure 9-9).
  constexpr uint16_t SequenceControl() const {
    return static_cast<uint16_t>(((sequence_number & kMaxSequenceNumber) << 4) |
                                 (fragment_number & kMaxFragmentNumber));
  }

  friend bool operator==(const Ieee80211HeaderRepr&, const Ieee80211HeaderRepr&) = default;
};

}  // namespace swarmnet::wire
