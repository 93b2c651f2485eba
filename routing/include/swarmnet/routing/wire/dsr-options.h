// DSR options (RFC 4728 §6.2-§6.9): one view over a single TLV and one repr
// per option type. Layouts are those of the option *format* figures; the
// option type numbers are those figures' (RREQ 1, RREP 2, RERR 3, AckReq 160,
// Ack 32, Source Route 96, Pad1 224, PadN 0), which is also what Wireshark's
// packet-dsr.c decodes. Every option except Pad1 is
//
//   |  Option Type  |  Opt Data Len |  Opt Data Len octets of data ...
//
// with Opt Data Len excluding the two type/length octets.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <variant>
#include <vector>

#include "swarmnet/core/ipv4-address.h"
#include "swarmnet/core/result.h"

namespace swarmnet::wire {

namespace dsr_option_type {
constexpr uint8_t kPadN = 0;                    // §6.9
constexpr uint8_t kRouteRequest = 1;            // §6.2
constexpr uint8_t kRouteReply = 2;              // §6.3
constexpr uint8_t kRouteError = 3;              // §6.4
constexpr uint8_t kAck = 32;                    // §6.6
constexpr uint8_t kSourceRoute = 96;            // §6.7
constexpr uint8_t kTimeout = 128;               // §7.2.1 flow state (not implemented)
constexpr uint8_t kDestinationAndFlowId = 129;  // §7.2.2 flow state (not implemented)
constexpr uint8_t kAckRequest = 160;            // §6.5
constexpr uint8_t kPad1 = 224;                  // §6.8
}  // namespace dsr_option_type

// RFC 4728 §6.1: the top three bits of an Option Type tell a node that does
// not implement the option what to do. Bit 0x80: answer with a Route Error of
// type OPTION_NOT_SUPPORTED (never for a packet carrying a Route Request).
// Bits 0x60: 00 ignore the option, 01 remove it from the packet, 10 mark it
// (set the most significant bit of the octet after Opt Data Len) and go on,
// 11 drop the packet.
enum class DsrUnknownOptionAction : uint8_t { kIgnore = 0, kRemove = 1, kMark = 2, kDrop = 3 };
constexpr DsrUnknownOptionAction UnknownOptionAction(uint8_t option_type) {
  return static_cast<DsrUnknownOptionAction>((option_type >> 5) & 0x03);
}
constexpr bool UnknownOptionWantsRouteError(uint8_t option_type) {
  return (option_type & 0x80) != 0;
}

// One option at the front of a byte span.
class DsrOptionView {
 public:
  // kTruncated if the span is empty or shorter than 2 + Opt Data Len (Pad1: 1).
  static Result<DsrOptionView> Check(std::span<const uint8_t> bytes);

  uint8_t Type() const { return bytes_[0]; }
  uint8_t DataLen() const { return bytes_.size() == 1 ? 0 : bytes_[1]; }  // 0 for Pad1
  std::span<const uint8_t> Data() const { return bytes_.subspan(bytes_.size() == 1 ? 1 : 2); }
  std::span<const uint8_t> Bytes() const { return bytes_; }  // the whole option
  size_t Size() const { return bytes_.size(); }

 private:
  explicit DsrOptionView(std::span<const uint8_t> b) : bytes_(b) {}
  std::span<const uint8_t> bytes_;
};

// §6.8: a single zero-length padding octet (no length field).
struct DsrPad1Repr {
  size_t BufferLen() const { return 1; }
  void Emit(std::span<uint8_t> out) const;
  friend bool operator==(const DsrPad1Repr&, const DsrPad1Repr&) = default;
};

// §6.9: 2 + data_len octets of padding; the data octets are sent as zero and
// ignored on receipt.
struct DsrPadNRepr {
  uint8_t data_len = 0;
  size_t BufferLen() const { return 2 + size_t{data_len}; }
  void Emit(std::span<uint8_t> out) const;
  friend bool operator==(const DsrPadNRepr&, const DsrPadNRepr&) = default;
};

// §6.2 Route Request.
//   | Type = 1 | Opt Data Len | Identification (16) |
//   | Target Address | Address[1] | ... | Address[n] |
// Opt Data Len = 6 + 4n.
struct DsrRouteRequestRepr {
  static constexpr size_t kMaxAddresses = (255 - 6) / 4;  // 62
  uint16_t identification = 0;
  Ipv4Address target{};
  std::vector<Ipv4Address> addresses{};  // nodes the request has passed, in order

  static Result<DsrRouteRequestRepr> Parse(const DsrOptionView& view);
  size_t BufferLen() const { return 2 + 6 + 4 * addresses.size(); }
  void Emit(std::span<uint8_t> out) const;  // addresses.size() <= kMaxAddresses
  friend bool operator==(const DsrRouteRequestRepr&, const DsrRouteRequestRepr&) = default;
};

// §6.3 Route Reply.
//   | Type = 2 | Opt Data Len |L| Reserved (7) | Address[1] | ... | Address[n] |
// Opt Data Len = 1 + 4n. L: the last hop (to the final address) is external.
struct DsrRouteReplyRepr {
  static constexpr size_t kMaxAddresses = (255 - 1) / 4;  // 63
  bool last_hop_external = false;
  std::vector<Ipv4Address> addresses{};  // the source route being returned

  static Result<DsrRouteReplyRepr> Parse(const DsrOptionView& view);
  size_t BufferLen() const { return 2 + 1 + 4 * addresses.size(); }
  void Emit(std::span<uint8_t> out) const;  // addresses.size() <= kMaxAddresses
  friend bool operator==(const DsrRouteReplyRepr&, const DsrRouteReplyRepr&) = default;
};

// §6.4 Route Error.
//   | Type = 3 | Opt Data Len | Error Type | Reservd (4) | Salvage (4) |
//   | Error Source Address | Error Destination Address |
//   | Type-Specific Information ... |
// Opt Data Len = 10 + length of the type-specific information.
struct DsrRouteErrorRepr {
  static constexpr uint8_t kNodeUnreachable = 1;        // §6.4.1: 4-octet address
  static constexpr uint8_t kFlowStateNotSupported = 2;  // §6.4.2: none
  static constexpr uint8_t kOptionNotSupported = 3;     // §6.4.3: 1-octet option type

  uint8_t error_type = kNodeUnreachable;
  uint8_t salvage = 0;              // 4 bits: times the packet carrying this error was salvaged
  Ipv4Address error_source{};       // node that detected the error
  Ipv4Address error_destination{};  // node the error is reported to
  Ipv4Address unreachable_node{};   // kNodeUnreachable only
  uint8_t unsupported_option = 0;   // kOptionNotSupported only
  std::vector<uint8_t> other_type_specific{};  // any other error type, raw

  // kMalformed if Opt Data Len < 10, or it does not match the type-specific
  // length of a known error type.
  static Result<DsrRouteErrorRepr> Parse(const DsrOptionView& view);
  size_t BufferLen() const { return 2 + 10 + TypeSpecificLen(); }
  void Emit(std::span<uint8_t> out) const;  // requires BufferLen() <= 257
  size_t TypeSpecificLen() const;
  friend bool operator==(const DsrRouteErrorRepr&, const DsrRouteErrorRepr&) = default;
};

// §6.5 Acknowledgement Request: | Type = 160 | Opt Data Len = 2 | Identification |
struct DsrAckRequestRepr {
  uint16_t identification = 0;
  static Result<DsrAckRequestRepr> Parse(const DsrOptionView& view);
  size_t BufferLen() const { return 4; }
  void Emit(std::span<uint8_t> out) const;
  friend bool operator==(const DsrAckRequestRepr&, const DsrAckRequestRepr&) = default;
};

// §6.6 Acknowledgement:
//   | Type = 32 | Opt Data Len = 10 | Identification |
//   | ACK Source Address | ACK Destination Address |
struct DsrAckRepr {
  uint16_t identification = 0;
  Ipv4Address ack_source{};       // node sending the acknowledgement
  Ipv4Address ack_destination{};  // node the acknowledgement is for
  static Result<DsrAckRepr> Parse(const DsrOptionView& view);
  size_t BufferLen() const { return 12; }
  void Emit(std::span<uint8_t> out) const;
  friend bool operator==(const DsrAckRepr&, const DsrAckRepr&) = default;
};

// §6.7 DSR Source Route.
//   | Type = 96 | Opt Data Len |F|L|Reservd (4)|Salvage (4)| Segs Left (6) |
//   | Address[1] | ... | Address[n] |
// Opt Data Len = 2 + 4n. Address[i] are the intermediate hops only (the IP
// source and destination are in the IP header). Segs Left counts the listed
// hops still to visit, so Address[n - segs_left + 1] is the next one.
struct DsrSourceRouteRepr {
  static constexpr size_t kMaxAddresses = (255 - 2) / 4;  // 63
  bool first_hop_external = false;
  bool last_hop_external = false;
  uint8_t salvage = 0;        // 4 bits
  uint8_t segments_left = 0;  // 6 bits, <= addresses.size()
  std::vector<Ipv4Address> addresses{};

  // kMalformed if Opt Data Len is not 2 + 4n or Segs Left > n.
  static Result<DsrSourceRouteRepr> Parse(const DsrOptionView& view);
  size_t BufferLen() const { return 2 + 2 + 4 * addresses.size(); }
  void Emit(std::span<uint8_t> out) const;  // addresses.size() <= kMaxAddresses
  friend bool operator==(const DsrSourceRouteRepr&, const DsrSourceRouteRepr&) = default;
};

// Any option type not above (including the flow-state options of §7.2), kept
// verbatim so it can be forwarded, removed or marked as §6.1 asks.
struct DsrUnknownOptionRepr {
  uint8_t type = 0;
  std::vector<uint8_t> data{};  // at most 255 octets

  DsrUnknownOptionAction Action() const { return UnknownOptionAction(type); }
  bool WantsRouteError() const { return UnknownOptionWantsRouteError(type); }
  // §6.1 "Mark": set the most significant bit after Opt Data Len.
  void Mark() {
    if (!data.empty()) data[0] |= 0x80;
  }
  size_t BufferLen() const { return 2 + data.size(); }
  void Emit(std::span<uint8_t> out) const;
  friend bool operator==(const DsrUnknownOptionRepr&, const DsrUnknownOptionRepr&) = default;
};

using DsrOptionRepr = std::variant<DsrPad1Repr, DsrPadNRepr, DsrRouteRequestRepr, DsrRouteReplyRepr,
                                   DsrRouteErrorRepr, DsrAckRequestRepr, DsrAckRepr,
                                   DsrSourceRouteRepr, DsrUnknownOptionRepr>;

// Dispatches on the option type. Unknown types become DsrUnknownOptionRepr and
// never fail; known types fail as their Parse does.
Result<DsrOptionRepr> ParseDsrOption(const DsrOptionView& view);
size_t DsrOptionBufferLen(const DsrOptionRepr& option);
void EmitDsrOption(const DsrOptionRepr& option, std::span<uint8_t> out);

}  // namespace swarmnet::wire
