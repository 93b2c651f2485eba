// DSR options (RFC 4728 §6.2-§6.9): a view over a single TLV, a view over
// each option layout, and one repr per option type. Layouts are those of the
// option *format* figures; the option type numbers are those figures' (RREQ 1,
// RREP 2, RERR 3, AckReq 160, Ack 32, Source Route 96, Pad1 224, PadN 0),
// which is also what Wireshark's packet-dsr.c decodes. Every option except
// Pad1 is
//
//   |  Option Type  |  Opt Data Len |  Opt Data Len octets of data ...
//
// with Opt Data Len excluding the two type/length octets.
//
// Field offsets below count from the Option Type octet, so a view indexes
// its bytes with them directly. Each is written once, in the `*_field`
// namespace beside the layout; views read and write through them, and every
// repr's Emit writes through its view's setters.
#pragma once

#include <cassert>
#include <cstddef>
#include <cstdint>
#include <span>
#include <type_traits>
#include <variant>
#include <vector>

#include "swarmnet/core/byte-order.h"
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

// The type-length framing every option but Pad1 shares (§6.1).
namespace dsr_option_field {
constexpr size_t kType = 0;
constexpr size_t kDataLen = 1;
constexpr size_t kData = 2;
constexpr size_t kMaxLen = kData + 255;  // a one-octet Opt Data Len
}  // namespace dsr_option_field

struct DsrPad1Repr;
struct DsrPadNRepr;
struct DsrUnknownOptionRepr;

// One option at the front of a byte span. `B` is `const uint8_t` (read-only)
// or `uint8_t` (fields can also be written in place). The typed views below
// derive from it and add the fields of one layout.
template <class B>
class BasicDsrOptionView {
  static_assert(std::is_same_v<std::remove_const_t<B>, uint8_t>);

 public:
  // kTruncated if the span is empty or shorter than 2 + Opt Data Len (Pad1: 1).
  static Result<BasicDsrOptionView> Check(std::span<B> bytes) {
    if (bytes.empty()) return Unexpected{ParseError::kTruncated};
    if (bytes[dsr_option_field::kType] == dsr_option_type::kPad1) {
      return BasicDsrOptionView(bytes.first(1));
    }
    if (bytes.size() < dsr_option_field::kData) return Unexpected{ParseError::kTruncated};
    const size_t len = dsr_option_field::kData + size_t{bytes[dsr_option_field::kDataLen]};
    if (bytes.size() < len) return Unexpected{ParseError::kTruncated};
    return BasicDsrOptionView(bytes.first(len));
  }

  uint8_t Type() const { return bytes_[dsr_option_field::kType]; }
  uint8_t DataLen() const { return IsPad1() ? 0 : bytes_[dsr_option_field::kDataLen]; }
  std::span<B> Data() const { return bytes_.subspan(IsPad1() ? 1 : dsr_option_field::kData); }
  std::span<B> Bytes() const { return bytes_; }  // the whole option
  size_t Size() const { return bytes_.size(); }

  // In-place writers (mutable views only). Opt Data Len must stay equal to
  // the size of the view less two: it frames the option for the receiver.
  void SetType(uint8_t type) requires(!std::is_const_v<B>) {
    bytes_[dsr_option_field::kType] = type;
  }
  void SetDataLen(uint8_t len) requires(!std::is_const_v<B>) {
    assert(bytes_.size() == dsr_option_field::kData + size_t{len});
    bytes_[dsr_option_field::kDataLen] = len;
  }

 protected:
  explicit BasicDsrOptionView(std::span<B> b) : bytes_(b) {}
  bool IsPad1() const { return bytes_.size() == 1; }
  uint16_t Load16(size_t at) const { return LoadBe16(bytes_.data() + at); }
  void Store16(size_t at, uint16_t v) requires(!std::is_const_v<B>) {
    StoreBe16(bytes_.data() + at, v);
  }
  Ipv4Address LoadAddress(size_t at) const { return Ipv4Address::FromBytes(bytes_.data() + at); }
  void StoreAddress(size_t at, Ipv4Address a) requires(!std::is_const_v<B>) {
    a.CopyTo(bytes_.data() + at);
  }
  // The list of 4-octet addresses that runs from octet `at` to the end.
  size_t AddressCountFrom(size_t at) const { return (bytes_.size() - at) / Ipv4Address::kLen; }
  size_t AddressAt(size_t list, size_t i) const {
    assert(i < AddressCountFrom(list));
    return list + i * Ipv4Address::kLen;
  }
  // Sets (on) or clears the bits of `mask` in the octet at `at`.
  void SetBits8(size_t at, uint8_t mask, bool on) requires(!std::is_const_v<B>) {
    bytes_[at] = static_cast<uint8_t>(on ? (bytes_[at] | mask) : (bytes_[at] & ~mask));
  }
  void SetBits16(size_t at, uint16_t mask, uint16_t value) requires(!std::is_const_v<B>) {
    Store16(at, static_cast<uint16_t>((Load16(at) & ~mask) | (value & mask)));
  }

  std::span<B> bytes_;

 private:
  friend struct DsrPad1Repr;  // Emit writes options into bytes that do not hold one yet
  friend struct DsrPadNRepr;
  friend struct DsrUnknownOptionRepr;
};

using DsrOptionView = BasicDsrOptionView<const uint8_t>;
using DsrOptionMutView = BasicDsrOptionView<uint8_t>;

// A typed view is checked from an option view of the same bytes: its Check
// verifies that Opt Data Len fits the layout (kMalformed otherwise), so every
// field getter and setter stays inside the option. It does not look at the
// option type; dispatching on it is the caller's business.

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
  size_t BufferLen() const { return dsr_option_field::kData + size_t{data_len}; }
  void Emit(std::span<uint8_t> out) const;
  friend bool operator==(const DsrPadNRepr&, const DsrPadNRepr&) = default;
};

// ---- §6.2 Route Request ----
//   | Type = 1 | Opt Data Len | Identification (16) |
//   | Target Address | Address[1] | ... | Address[n] |
// Opt Data Len = 6 + 4n.
namespace dsr_route_request_field {
constexpr size_t kIdentification = 2;
constexpr size_t kTarget = 4;
constexpr size_t kAddresses = 8;
}  // namespace dsr_route_request_field

struct DsrRouteRequestRepr;

template <class B>
class BasicDsrRouteRequestView : public BasicDsrOptionView<B> {
 public:
  static Result<BasicDsrRouteRequestView> Check(BasicDsrOptionView<B> option) {
    constexpr size_t kFixed = dsr_route_request_field::kAddresses - dsr_option_field::kData;
    const size_t n = option.DataLen();
    if (n < kFixed || (n - kFixed) % Ipv4Address::kLen != 0) {
      return Unexpected{ParseError::kMalformed};
    }
    return BasicDsrRouteRequestView(option.Bytes());
  }

  uint16_t Identification() const { return this->Load16(dsr_route_request_field::kIdentification); }
  Ipv4Address Target() const { return this->LoadAddress(dsr_route_request_field::kTarget); }
  size_t AddressCount() const {
    return this->AddressCountFrom(dsr_route_request_field::kAddresses);
  }
  // Address[i + 1] of the figure (i counts from 0).
  Ipv4Address Address(size_t i) const {
    return this->LoadAddress(this->AddressAt(dsr_route_request_field::kAddresses, i));
  }

  void SetIdentification(uint16_t v) requires(!std::is_const_v<B>) {
    this->Store16(dsr_route_request_field::kIdentification, v);
  }
  void SetTarget(Ipv4Address a) requires(!std::is_const_v<B>) {
    this->StoreAddress(dsr_route_request_field::kTarget, a);
  }
  void SetAddress(size_t i, Ipv4Address a) requires(!std::is_const_v<B>) {
    this->StoreAddress(this->AddressAt(dsr_route_request_field::kAddresses, i), a);
  }

 private:
  friend struct DsrRouteRequestRepr;
  explicit BasicDsrRouteRequestView(std::span<B> b) : BasicDsrOptionView<B>(b) {}
};

using DsrRouteRequestView = BasicDsrRouteRequestView<const uint8_t>;
using DsrRouteRequestMutView = BasicDsrRouteRequestView<uint8_t>;

struct DsrRouteRequestRepr {
  static constexpr size_t kMaxAddresses =
      (dsr_option_field::kMaxLen - dsr_route_request_field::kAddresses) / Ipv4Address::kLen;  // 62
  uint16_t identification = 0;
  Ipv4Address target{};
  std::vector<Ipv4Address> addresses{};  // nodes the request has passed, in order

  static Result<DsrRouteRequestRepr> Parse(const DsrOptionView& view);
  size_t BufferLen() const {
    return dsr_route_request_field::kAddresses + Ipv4Address::kLen * addresses.size();
  }
  void Emit(std::span<uint8_t> out) const;  // addresses.size() <= kMaxAddresses
  friend bool operator==(const DsrRouteRequestRepr&, const DsrRouteRequestRepr&) = default;
};

// ---- §6.3 Route Reply ----
//   | Type = 2 | Opt Data Len |L| Reserved (7) | Address[1] | ... | Address[n] |
// Opt Data Len = 1 + 4n. L: the last hop (to the final address) is external.
namespace dsr_route_reply_field {
constexpr size_t kFlags = 2;
constexpr uint8_t kLastHopExternal = 0x80;
constexpr uint8_t kReserved = 0x7F;
constexpr size_t kAddresses = 3;
}  // namespace dsr_route_reply_field

struct DsrRouteReplyRepr;

template <class B>
class BasicDsrRouteReplyView : public BasicDsrOptionView<B> {
 public:
  static Result<BasicDsrRouteReplyView> Check(BasicDsrOptionView<B> option) {
    constexpr size_t kFixed = dsr_route_reply_field::kAddresses - dsr_option_field::kData;
    const size_t n = option.DataLen();
    if (n < kFixed || (n - kFixed) % Ipv4Address::kLen != 0) {
      return Unexpected{ParseError::kMalformed};
    }
    return BasicDsrRouteReplyView(option.Bytes());
  }

  bool LastHopExternal() const {
    return (this->bytes_[dsr_route_reply_field::kFlags] &
            dsr_route_reply_field::kLastHopExternal) != 0;
  }
  size_t AddressCount() const { return this->AddressCountFrom(dsr_route_reply_field::kAddresses); }
  Ipv4Address Address(size_t i) const {
    return this->LoadAddress(this->AddressAt(dsr_route_reply_field::kAddresses, i));
  }

  void SetLastHopExternal(bool l) requires(!std::is_const_v<B>) {
    this->SetBits8(dsr_route_reply_field::kFlags, dsr_route_reply_field::kLastHopExternal, l);
  }
  void ClearReserved() requires(!std::is_const_v<B>) {
    this->SetBits8(dsr_route_reply_field::kFlags, dsr_route_reply_field::kReserved, false);
  }
  void SetAddress(size_t i, Ipv4Address a) requires(!std::is_const_v<B>) {
    this->StoreAddress(this->AddressAt(dsr_route_reply_field::kAddresses, i), a);
  }

 private:
  friend struct DsrRouteReplyRepr;
  explicit BasicDsrRouteReplyView(std::span<B> b) : BasicDsrOptionView<B>(b) {}
};

using DsrRouteReplyView = BasicDsrRouteReplyView<const uint8_t>;
using DsrRouteReplyMutView = BasicDsrRouteReplyView<uint8_t>;

struct DsrRouteReplyRepr {
  static constexpr size_t kMaxAddresses =
      (dsr_option_field::kMaxLen - dsr_route_reply_field::kAddresses) / Ipv4Address::kLen;  // 63
  bool last_hop_external = false;
  std::vector<Ipv4Address> addresses{};  // the source route being returned

  static Result<DsrRouteReplyRepr> Parse(const DsrOptionView& view);
  size_t BufferLen() const {
    return dsr_route_reply_field::kAddresses + Ipv4Address::kLen * addresses.size();
  }
  void Emit(std::span<uint8_t> out) const;  // addresses.size() <= kMaxAddresses
  friend bool operator==(const DsrRouteReplyRepr&, const DsrRouteReplyRepr&) = default;
};

// ---- §6.4 Route Error ----
//   | Type = 3 | Opt Data Len | Error Type | Reservd (4) | Salvage (4) |
//   | Error Source Address | Error Destination Address |
//   | Type-Specific Information ... |
// Opt Data Len = 10 + length of the type-specific information.
namespace dsr_route_error_field {
constexpr size_t kErrorType = 2;
constexpr size_t kSalvage = 3;
constexpr uint8_t kSalvageMask = 0x0F;
constexpr uint8_t kReserved = 0xF0;
constexpr size_t kErrorSource = 4;
constexpr size_t kErrorDestination = 8;
constexpr size_t kTypeSpecific = 12;
}  // namespace dsr_route_error_field

struct DsrRouteErrorRepr;

template <class B>
class BasicDsrRouteErrorView : public BasicDsrOptionView<B> {
 public:
  static Result<BasicDsrRouteErrorView> Check(BasicDsrOptionView<B> option) {
    if (option.DataLen() < dsr_route_error_field::kTypeSpecific - dsr_option_field::kData) {
      return Unexpected{ParseError::kMalformed};
    }
    return BasicDsrRouteErrorView(option.Bytes());
  }

  uint8_t ErrorType() const { return this->bytes_[dsr_route_error_field::kErrorType]; }
  uint8_t Salvage() const {
    return this->bytes_[dsr_route_error_field::kSalvage] & dsr_route_error_field::kSalvageMask;
  }
  Ipv4Address ErrorSource() const { return this->LoadAddress(dsr_route_error_field::kErrorSource); }
  Ipv4Address ErrorDestination() const {
    return this->LoadAddress(dsr_route_error_field::kErrorDestination);
  }
  std::span<B> TypeSpecific() const {
    return this->bytes_.subspan(dsr_route_error_field::kTypeSpecific);
  }
  // §6.4.1 / §6.4.3 type-specific fields; they require a type-specific part
  // of 4 (an address) or 1 octet.
  Ipv4Address UnreachableNode() const {
    assert(TypeSpecific().size() == Ipv4Address::kLen);
    return this->LoadAddress(dsr_route_error_field::kTypeSpecific);
  }
  uint8_t UnsupportedOption() const {
    assert(TypeSpecific().size() == 1);
    return this->bytes_[dsr_route_error_field::kTypeSpecific];
  }

  void SetErrorType(uint8_t v) requires(!std::is_const_v<B>) {
    this->bytes_[dsr_route_error_field::kErrorType] = v;
  }
  void SetSalvage(uint8_t v) requires(!std::is_const_v<B>) {
    B& o = this->bytes_[dsr_route_error_field::kSalvage];
    o = static_cast<uint8_t>((o & ~dsr_route_error_field::kSalvageMask) |
                             (v & dsr_route_error_field::kSalvageMask));
  }
  void ClearReserved() requires(!std::is_const_v<B>) {
    this->SetBits8(dsr_route_error_field::kSalvage, dsr_route_error_field::kReserved, false);
  }
  void SetErrorSource(Ipv4Address a) requires(!std::is_const_v<B>) {
    this->StoreAddress(dsr_route_error_field::kErrorSource, a);
  }
  void SetErrorDestination(Ipv4Address a) requires(!std::is_const_v<B>) {
    this->StoreAddress(dsr_route_error_field::kErrorDestination, a);
  }
  void SetUnreachableNode(Ipv4Address a) requires(!std::is_const_v<B>) {
    assert(TypeSpecific().size() == Ipv4Address::kLen);
    this->StoreAddress(dsr_route_error_field::kTypeSpecific, a);
  }
  void SetUnsupportedOption(uint8_t type) requires(!std::is_const_v<B>) {
    assert(TypeSpecific().size() == 1);
    this->bytes_[dsr_route_error_field::kTypeSpecific] = type;
  }

 private:
  friend struct DsrRouteErrorRepr;
  explicit BasicDsrRouteErrorView(std::span<B> b) : BasicDsrOptionView<B>(b) {}
};

using DsrRouteErrorView = BasicDsrRouteErrorView<const uint8_t>;
using DsrRouteErrorMutView = BasicDsrRouteErrorView<uint8_t>;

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
  size_t BufferLen() const { return dsr_route_error_field::kTypeSpecific + TypeSpecificLen(); }
  void Emit(std::span<uint8_t> out) const;  // requires BufferLen() <= 257
  size_t TypeSpecificLen() const;
  friend bool operator==(const DsrRouteErrorRepr&, const DsrRouteErrorRepr&) = default;
};

// ---- §6.5 Acknowledgement Request ----
//   | Type = 160 | Opt Data Len = 2 | Identification |
namespace dsr_ack_request_field {
constexpr size_t kIdentification = 2;
constexpr size_t kLen = 4;
}  // namespace dsr_ack_request_field

struct DsrAckRequestRepr;

template <class B>
class BasicDsrAckRequestView : public BasicDsrOptionView<B> {
 public:
  static Result<BasicDsrAckRequestView> Check(BasicDsrOptionView<B> option) {
    if (option.DataLen() != dsr_ack_request_field::kLen - dsr_option_field::kData) {
      return Unexpected{ParseError::kMalformed};
    }
    return BasicDsrAckRequestView(option.Bytes());
  }

  uint16_t Identification() const { return this->Load16(dsr_ack_request_field::kIdentification); }
  void SetIdentification(uint16_t v) requires(!std::is_const_v<B>) {
    this->Store16(dsr_ack_request_field::kIdentification, v);
  }

 private:
  friend struct DsrAckRequestRepr;
  explicit BasicDsrAckRequestView(std::span<B> b) : BasicDsrOptionView<B>(b) {}
};

using DsrAckRequestView = BasicDsrAckRequestView<const uint8_t>;
using DsrAckRequestMutView = BasicDsrAckRequestView<uint8_t>;

struct DsrAckRequestRepr {
  uint16_t identification = 0;
  static Result<DsrAckRequestRepr> Parse(const DsrOptionView& view);
  size_t BufferLen() const { return dsr_ack_request_field::kLen; }
  void Emit(std::span<uint8_t> out) const;
  friend bool operator==(const DsrAckRequestRepr&, const DsrAckRequestRepr&) = default;
};

// ---- §6.6 Acknowledgement ----
//   | Type = 32 | Opt Data Len = 10 | Identification |
//   | ACK Source Address | ACK Destination Address |
namespace dsr_ack_field {
constexpr size_t kIdentification = 2;
constexpr size_t kAckSource = 4;
constexpr size_t kAckDestination = 8;
constexpr size_t kLen = 12;
}  // namespace dsr_ack_field

struct DsrAckRepr;

template <class B>
class BasicDsrAckView : public BasicDsrOptionView<B> {
 public:
  static Result<BasicDsrAckView> Check(BasicDsrOptionView<B> option) {
    if (option.DataLen() != dsr_ack_field::kLen - dsr_option_field::kData) {
      return Unexpected{ParseError::kMalformed};
    }
    return BasicDsrAckView(option.Bytes());
  }

  uint16_t Identification() const { return this->Load16(dsr_ack_field::kIdentification); }
  Ipv4Address AckSource() const { return this->LoadAddress(dsr_ack_field::kAckSource); }
  Ipv4Address AckDestination() const { return this->LoadAddress(dsr_ack_field::kAckDestination); }

  void SetIdentification(uint16_t v) requires(!std::is_const_v<B>) {
    this->Store16(dsr_ack_field::kIdentification, v);
  }
  void SetAckSource(Ipv4Address a) requires(!std::is_const_v<B>) {
    this->StoreAddress(dsr_ack_field::kAckSource, a);
  }
  void SetAckDestination(Ipv4Address a) requires(!std::is_const_v<B>) {
    this->StoreAddress(dsr_ack_field::kAckDestination, a);
  }

 private:
  friend struct DsrAckRepr;
  explicit BasicDsrAckView(std::span<B> b) : BasicDsrOptionView<B>(b) {}
};

using DsrAckView = BasicDsrAckView<const uint8_t>;
using DsrAckMutView = BasicDsrAckView<uint8_t>;

struct DsrAckRepr {
  uint16_t identification = 0;
  Ipv4Address ack_source{};       // node sending the acknowledgement
  Ipv4Address ack_destination{};  // node the acknowledgement is for
  static Result<DsrAckRepr> Parse(const DsrOptionView& view);
  size_t BufferLen() const { return dsr_ack_field::kLen; }
  void Emit(std::span<uint8_t> out) const;
  friend bool operator==(const DsrAckRepr&, const DsrAckRepr&) = default;
};

// ---- §6.7 DSR Source Route ----
//   | Type = 96 | Opt Data Len |F|L|Reservd (4)|Salvage (4)| Segs Left (6) |
//   | Address[1] | ... | Address[n] |
// Opt Data Len = 2 + 4n. Address[i] are the intermediate hops only (the IP
// source and destination are in the IP header). Segs Left counts the listed
// hops still to visit, so Address[n - segs_left + 1] is the next one.
namespace dsr_source_route_field {
constexpr size_t kFlags = 2;  // 16 bits: F, L, Reserved, Salvage, Segs Left
constexpr uint16_t kFirstHopExternal = 0x8000;
constexpr uint16_t kLastHopExternal = 0x4000;
constexpr uint16_t kReserved = 0x3C00;
constexpr uint16_t kSalvageMask = 0x03C0;
constexpr unsigned kSalvageShift = 6;
constexpr uint16_t kSegmentsLeftMask = 0x003F;
constexpr size_t kAddresses = 4;
}  // namespace dsr_source_route_field

struct DsrSourceRouteRepr;

template <class B>
class BasicDsrSourceRouteView : public BasicDsrOptionView<B> {
 public:
  static Result<BasicDsrSourceRouteView> Check(BasicDsrOptionView<B> option) {
    constexpr size_t kFixed = dsr_source_route_field::kAddresses - dsr_option_field::kData;
    const size_t n = option.DataLen();
    if (n < kFixed || (n - kFixed) % Ipv4Address::kLen != 0) {
      return Unexpected{ParseError::kMalformed};
    }
    return BasicDsrSourceRouteView(option.Bytes());
  }

  bool FirstHopExternal() const {
    return (Flags() & dsr_source_route_field::kFirstHopExternal) != 0;
  }
  bool LastHopExternal() const { return (Flags() & dsr_source_route_field::kLastHopExternal) != 0; }
  uint8_t Salvage() const {
    return static_cast<uint8_t>((Flags() & dsr_source_route_field::kSalvageMask) >>
                                dsr_source_route_field::kSalvageShift);
  }
  uint8_t SegmentsLeft() const {
    return static_cast<uint8_t>(Flags() & dsr_source_route_field::kSegmentsLeftMask);
  }
  size_t AddressCount() const { return this->AddressCountFrom(dsr_source_route_field::kAddresses); }
  Ipv4Address Address(size_t i) const {
    return this->LoadAddress(this->AddressAt(dsr_source_route_field::kAddresses, i));
  }

  void SetFirstHopExternal(bool f) requires(!std::is_const_v<B>) {
    SetFlags(dsr_source_route_field::kFirstHopExternal, f ? 0xFFFF : 0);
  }
  void SetLastHopExternal(bool l) requires(!std::is_const_v<B>) {
    SetFlags(dsr_source_route_field::kLastHopExternal, l ? 0xFFFF : 0);
  }
  void ClearReserved() requires(!std::is_const_v<B>) {
    SetFlags(dsr_source_route_field::kReserved, 0);
  }
  void SetSalvage(uint8_t salvage) requires(!std::is_const_v<B>) {
    SetFlags(dsr_source_route_field::kSalvageMask,
             static_cast<uint16_t>(salvage << dsr_source_route_field::kSalvageShift));
  }
  void SetSegmentsLeft(uint8_t left) requires(!std::is_const_v<B>) {
    SetFlags(dsr_source_route_field::kSegmentsLeftMask, left);
  }
  void SetAddress(size_t i, Ipv4Address a) requires(!std::is_const_v<B>) {
    this->StoreAddress(this->AddressAt(dsr_source_route_field::kAddresses, i), a);
  }
  // A relay's step (§8.1.4): one more listed hop visited. Rewrites Segs Left
  // in place and leaves every other bit as it was; returns false (changing
  // nothing) if Segs Left is already 0.
  bool DecrementSegmentsLeft() requires(!std::is_const_v<B>) {
    const uint8_t left = SegmentsLeft();
    if (left == 0) return false;
    SetSegmentsLeft(static_cast<uint8_t>(left - 1));
    return true;
  }

 private:
  friend struct DsrSourceRouteRepr;
  explicit BasicDsrSourceRouteView(std::span<B> b) : BasicDsrOptionView<B>(b) {}
  uint16_t Flags() const { return this->Load16(dsr_source_route_field::kFlags); }
  void SetFlags(uint16_t mask, uint16_t value) requires(!std::is_const_v<B>) {
    this->SetBits16(dsr_source_route_field::kFlags, mask, value);
  }
};

using DsrSourceRouteView = BasicDsrSourceRouteView<const uint8_t>;
using DsrSourceRouteMutView = BasicDsrSourceRouteView<uint8_t>;

struct DsrSourceRouteRepr {
  static constexpr size_t kMaxAddresses =
      (dsr_option_field::kMaxLen - dsr_source_route_field::kAddresses) / Ipv4Address::kLen;  // 63
  bool first_hop_external = false;
  bool last_hop_external = false;
  uint8_t salvage = 0;        // 4 bits
  uint8_t segments_left = 0;  // 6 bits, <= addresses.size()
  std::vector<Ipv4Address> addresses{};

  // kMalformed if Opt Data Len is not 2 + 4n or Segs Left > n.
  static Result<DsrSourceRouteRepr> Parse(const DsrOptionView& view);
  size_t BufferLen() const {
    return dsr_source_route_field::kAddresses + Ipv4Address::kLen * addresses.size();
  }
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
  size_t BufferLen() const { return dsr_option_field::kData + data.size(); }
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
