// Wire format of the relay distress request and its acknowledgement
// (issue #15, event-triggered relays; docs/models/aerial-relays.md), one UDP
// payload of 28 octets. View/repr split as in knowledge-message.h; all
// fields big-endian.
//
//    0        1        2        3        4                                 8
//   +--------+--------+--------+--------+--------+--------+--------+--------+
//   | version|  type  |     reasons     |             vehicle id            |
//   +--------+--------+--------+--------+--------+--------+--------+--------+
//    8                                 12                                16
//   +--------+--------+--------+--------+--------+--------+--------+--------+
//   |             sequence              |           x (int32 mm)            |
//   +--------+--------+--------+--------+--------+--------+--------+--------+
//   16                                 20                                28
//   +--------+--------+--------+--------+-----------------------------------+
//   |           y (int32 mm)            |        sent (int64 ns)            |
//   +--------+--------+--------+--------+-----------------------------------+
//
//   version = 1. type: 1 request (vehicle -> center), 2 ack (center ->
//   vehicle, echoing the request's vehicle id, sequence and position).
//   reasons: bit 0 link loss (unicast frames failing), bit 1 route discovery
//   failing, bit 2 articulation (the vehicle is a cut vertex or a bridge end
//   of its known neighbourhood's predicted link graph), bit 3 SNR margin (a
//   flow's predicted link below its margin); other bits 0; a request has at
//   least one bit set. sequence:
//   the vehicle's request number, from 1. x, y: the vehicle's position when
//   it sent the request, in millimetres. sent: the request's send time
//   (simulated ns, >= 0).
//
// Parsing is strict, so every accepted buffer re-emits to the same bytes:
// fewer than 28 octets -> kTruncated; version != 1 -> kUnsupported; unknown
// type, unknown reason bits, a request without reasons, sequence 0,
// negative time or trailing octets -> kMalformed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "swarmnet/core/geometry/vec2.h"
#include "swarmnet/core/result.h"
#include "swarmnet/core/time.h"

namespace swarmnet::wire {

enum class RelayMessageType : uint8_t { kRequest = 1, kAck = 2 };

// Reason bits of a request.
inline constexpr uint16_t kRelayReasonLinkLoss = 1;
inline constexpr uint16_t kRelayReasonDiscovery = 2;
inline constexpr uint16_t kRelayReasonArticulation = 4;
inline constexpr uint16_t kRelayReasonSnrMargin = 8;
inline constexpr uint16_t kRelayReasonsKnown =
    kRelayReasonLinkLoss | kRelayReasonDiscovery | kRelayReasonArticulation | kRelayReasonSnrMargin;

class RelayMessageView {
 public:
  static constexpr size_t kLen = 28;
  static constexpr uint8_t kVersion = 1;

  // Length check only (>= 28 octets); field meaning is RelayMessageRepr::Parse's.
  static Result<RelayMessageView> Check(std::span<const uint8_t> bytes);

  uint8_t Version() const { return bytes_[0]; }
  uint8_t Type() const { return bytes_[1]; }
  uint16_t Reasons() const;
  uint32_t Vehicle() const;
  uint32_t Sequence() const;
  int32_t XMm() const;
  int32_t YMm() const;
  int64_t SentNs() const;
  size_t TrailingLen() const { return bytes_.size() - kLen; }

 private:
  explicit RelayMessageView(std::span<const uint8_t> b) : bytes_(b) {}
  std::span<const uint8_t> bytes_;
};

struct RelayMessageRepr {
  RelayMessageType type = RelayMessageType::kRequest;
  uint16_t reasons = kRelayReasonLinkLoss;
  uint32_t vehicle = 0;
  uint32_t sequence = 1;
  Vec2 position{};  // metres, carried to the millimetre
  Time sent{};

  static Result<RelayMessageRepr> Parse(const RelayMessageView& view);
  static Result<RelayMessageRepr> Parse(std::span<const uint8_t> bytes);
  static constexpr size_t BufferLen() { return RelayMessageView::kLen; }

  // Writes exactly BufferLen() octets (out.size() >= BufferLen()). Throws
  // std::invalid_argument for what the format cannot carry (a position out
  // of int32 mm, negative time, sequence 0, unknown or missing reasons).
  void Emit(std::span<uint8_t> out) const;

  friend bool operator==(const RelayMessageRepr&, const RelayMessageRepr&) = default;
};

}  // namespace swarmnet::wire
