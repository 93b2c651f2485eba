// The 802.11 Frame Control field (IEEE 802.11-2016 §9.2.4.1) and the frame
// kinds swarmnet's IBSS DCF sends.
//
// Frame Control is 16 bits, transmitted least significant octet first
// (§9.2.2: fields are little-endian). Bit layout (Figure 9-3):
//   B0-B1 Protocol Version   B2-B3 Type   B4-B7 Subtype
//   B8 To DS   B9 From DS   B10 More Fragments   B11 Retry
//   B12 Power Management   B13 More Data   B14 Protected Frame   B15 +HTC/Order
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "swarmnet/core/enum-names.h"

namespace swarmnet::wire {

// Table 9-1 (Valid type and subtype combinations).
enum class FrameType : uint8_t { kManagement = 0, kControl = 1, kData = 2, kExtension = 3 };

// The MPDUs an ad hoc (IBSS) DCF station exchanges. QoS data, management
// frames (beacons, probes) and the PCF/EDCA control frames are not modelled.
enum class FrameKind : uint8_t {
  kData,  // type 2 (Data), subtype 0 (Data)
  kRts,   // type 1 (Control), subtype 11 (RTS)
  kCts,   // type 1, subtype 12 (CTS)
  kAck,   // type 1, subtype 13 (Ack)
};

constexpr FrameType TypeOf(FrameKind k) {
  return k == FrameKind::kData ? FrameType::kData : FrameType::kControl;
}
constexpr uint8_t SubtypeOf(FrameKind k) {
  switch (k) {
    case FrameKind::kData:
      return 0;
    case FrameKind::kRts:
      return 11;
    case FrameKind::kCts:
      return 12;
    case FrameKind::kAck:
      return 13;
  }
  return 0;
}
constexpr std::optional<FrameKind> KindFromTypeSubtype(uint8_t type, uint8_t subtype) {
  if (type == static_cast<uint8_t>(FrameType::kData) && subtype == 0) return FrameKind::kData;
  if (type == static_cast<uint8_t>(FrameType::kControl)) {
    if (subtype == 11) return FrameKind::kRts;
    if (subtype == 12) return FrameKind::kCts;
    if (subtype == 13) return FrameKind::kAck;
  }
  return std::nullopt;
}

// The one-bit flags of Frame Control (B10-B15). To DS / From DS are not here:
// in an IBSS both are 0 (§9.2.4.1.4, Table 9-4), so reprs do not carry them.
struct FrameFlags {
  bool more_fragments = false;    // §9.2.4.1.5
  bool retry = false;             // §9.2.4.1.6: set on retransmissions
  bool power_management = false;  // §9.2.4.1.7
  bool more_data = false;         // §9.2.4.1.8
  bool protected_frame = false;   // §9.2.4.1.9
  bool order = false;             // §9.2.4.1.10 (+HTC/Order)
  friend constexpr bool operator==(const FrameFlags&, const FrameFlags&) = default;
};

// Frame Control decoded bit for bit; what views read and write.
struct FrameControlRepr {
  uint8_t protocol_version = 0;  // 2 bits; 0 is the only revision (§9.2.4.1.2)
  uint8_t type = 0;              // 2 bits
  uint8_t subtype = 0;           // 4 bits
  bool to_ds = false;
  bool from_ds = false;
  FrameFlags flags;

  static constexpr FrameControlRepr Unpack(uint16_t raw) {
    FrameControlRepr fc;
    fc.protocol_version = static_cast<uint8_t>(raw & 0x3);
    fc.type = static_cast<uint8_t>((raw >> 2) & 0x3);
    fc.subtype = static_cast<uint8_t>((raw >> 4) & 0xF);
    fc.to_ds = (raw & (1u << 8)) != 0;
    fc.from_ds = (raw & (1u << 9)) != 0;
    fc.flags.more_fragments = (raw & (1u << 10)) != 0;
    fc.flags.retry = (raw & (1u << 11)) != 0;
    fc.flags.power_management = (raw & (1u << 12)) != 0;
    fc.flags.more_data = (raw & (1u << 13)) != 0;
    fc.flags.protected_frame = (raw & (1u << 14)) != 0;
    fc.flags.order = (raw & (1u << 15)) != 0;
    return fc;
  }
  constexpr uint16_t Pack() const {
    unsigned raw = (protocol_version & 0x3u) | ((type & 0x3u) << 2) | ((subtype & 0xFu) << 4);
    raw |= (to_ds ? 1u : 0u) << 8;
    raw |= (from_ds ? 1u : 0u) << 9;
    raw |= (flags.more_fragments ? 1u : 0u) << 10;
    raw |= (flags.retry ? 1u : 0u) << 11;
    raw |= (flags.power_management ? 1u : 0u) << 12;
    raw |= (flags.more_data ? 1u : 0u) << 13;
    raw |= (flags.protected_frame ? 1u : 0u) << 14;
    raw |= (flags.order ? 1u : 0u) << 15;
    return static_cast<uint16_t>(raw);
  }
  static constexpr FrameControlRepr For(FrameKind kind, FrameFlags flags = {}) {
    FrameControlRepr fc;
    fc.type = static_cast<uint8_t>(TypeOf(kind));
    fc.subtype = SubtypeOf(kind);
    fc.flags = flags;
    return fc;
  }
  friend constexpr bool operator==(const FrameControlRepr&, const FrameControlRepr&) = default;
};

}  // namespace swarmnet::wire

namespace swarmnet {
template <>
struct EnumNames<wire::FrameKind> {
  static constexpr std::array<EnumName<wire::FrameKind>, 4> kTable{{
      {wire::FrameKind::kData, "Data"},
      {wire::FrameKind::kRts, "RTS"},
      {wire::FrameKind::kCts, "CTS"},
      {wire::FrameKind::kAck, "ACK"},
  }};
};
}  // namespace swarmnet
