#include "swarmnet/routing/wire/dsr-options.h"

#include <cassert>
#include <cstring>

#include "swarmnet/core/byte-order.h"

namespace swarmnet::wire {
namespace {

// Writes Option Type and Opt Data Len; returns a pointer to the data.
uint8_t* EmitTl(std::span<uint8_t> out, uint8_t type, size_t data_len) {
  assert(data_len <= 255);
  assert(out.size() >= 2 + data_len);
  out[0] = type;
  out[1] = static_cast<uint8_t>(data_len);
  return out.data() + 2;
}

std::vector<Ipv4Address> ReadAddresses(std::span<const uint8_t> bytes) {
  std::vector<Ipv4Address> v;
  v.reserve(bytes.size() / 4);
  for (size_t i = 0; i + 4 <= bytes.size(); i += 4) v.push_back(Ipv4Address::FromBytes(&bytes[i]));
  return v;
}

void WriteAddresses(uint8_t* p, const std::vector<Ipv4Address>& addresses) {
  for (const Ipv4Address& a : addresses) {
    a.CopyTo(p);
    p += 4;
  }
}

}  // namespace

Result<DsrOptionView> DsrOptionView::Check(std::span<const uint8_t> bytes) {
  if (bytes.empty()) return Unexpected{ParseError::kTruncated};
  if (bytes[0] == dsr_option_type::kPad1) return DsrOptionView(bytes.first(1));
  if (bytes.size() < 2) return Unexpected{ParseError::kTruncated};
  const size_t len = 2 + size_t{bytes[1]};
  if (bytes.size() < len) return Unexpected{ParseError::kTruncated};
  return DsrOptionView(bytes.first(len));
}

void DsrPad1Repr::Emit(std::span<uint8_t> out) const {
  assert(!out.empty());
  out[0] = dsr_option_type::kPad1;
}

void DsrPadNRepr::Emit(std::span<uint8_t> out) const {
  uint8_t* p = EmitTl(out, dsr_option_type::kPadN, data_len);
  std::memset(p, 0, data_len);
}

// ---- Route Request (§6.2) ----

Result<DsrRouteRequestRepr> DsrRouteRequestRepr::Parse(const DsrOptionView& view) {
  const size_t n = view.DataLen();
  if (n < 6 || (n - 6) % 4 != 0) return Unexpected{ParseError::kMalformed};
  const auto d = view.Data();
  DsrRouteRequestRepr r;
  r.identification = LoadBe16(d.data());
  r.target = Ipv4Address::FromBytes(d.data() + 2);
  r.addresses = ReadAddresses(d.subspan(6));
  return r;
}

void DsrRouteRequestRepr::Emit(std::span<uint8_t> out) const {
  assert(addresses.size() <= kMaxAddresses);
  uint8_t* p = EmitTl(out, dsr_option_type::kRouteRequest, BufferLen() - 2);
  StoreBe16(p, identification);
  target.CopyTo(p + 2);
  WriteAddresses(p + 6, addresses);
}

// ---- Route Reply (§6.3) ----

Result<DsrRouteReplyRepr> DsrRouteReplyRepr::Parse(const DsrOptionView& view) {
  const size_t n = view.DataLen();
  if (n < 1 || (n - 1) % 4 != 0) return Unexpected{ParseError::kMalformed};
  const auto d = view.Data();
  DsrRouteReplyRepr r;
  r.last_hop_external = (d[0] & 0x80) != 0;  // Reserved bits ignored on receipt
  r.addresses = ReadAddresses(d.subspan(1));
  return r;
}

void DsrRouteReplyRepr::Emit(std::span<uint8_t> out) const {
  assert(addresses.size() <= kMaxAddresses);
  uint8_t* p = EmitTl(out, dsr_option_type::kRouteReply, BufferLen() - 2);
  p[0] = last_hop_external ? 0x80 : 0x00;
  WriteAddresses(p + 1, addresses);
}

// ---- Route Error (§6.4) ----

size_t DsrRouteErrorRepr::TypeSpecificLen() const {
  switch (error_type) {
    case kNodeUnreachable:
      return 4;
    case kFlowStateNotSupported:
      return 0;
    case kOptionNotSupported:
      return 1;
    default:
      return other_type_specific.size();
  }
}

Result<DsrRouteErrorRepr> DsrRouteErrorRepr::Parse(const DsrOptionView& view) {
  const size_t n = view.DataLen();
  if (n < 10) return Unexpected{ParseError::kMalformed};
  const auto d = view.Data();
  DsrRouteErrorRepr r;
  r.error_type = d[0];
  r.salvage = d[1] & 0x0F;  // high nibble reserved
  r.error_source = Ipv4Address::FromBytes(d.data() + 2);
  r.error_destination = Ipv4Address::FromBytes(d.data() + 6);
  const auto specific = d.subspan(10);
  switch (r.error_type) {
    case kNodeUnreachable:
      if (specific.size() != 4) return Unexpected{ParseError::kMalformed};
      r.unreachable_node = Ipv4Address::FromBytes(specific.data());
      break;
    case kFlowStateNotSupported:
      if (!specific.empty()) return Unexpected{ParseError::kMalformed};
      break;
    case kOptionNotSupported:
      if (specific.size() != 1) return Unexpected{ParseError::kMalformed};
      r.unsupported_option = specific[0];
      break;
    default:
      r.other_type_specific.assign(specific.begin(), specific.end());
      break;
  }
  return r;
}

void DsrRouteErrorRepr::Emit(std::span<uint8_t> out) const {
  uint8_t* p = EmitTl(out, dsr_option_type::kRouteError, BufferLen() - 2);
  p[0] = error_type;
  p[1] = salvage & 0x0F;
  error_source.CopyTo(p + 2);
  error_destination.CopyTo(p + 6);
  switch (error_type) {
    case kNodeUnreachable:
      unreachable_node.CopyTo(p + 10);
      break;
    case kFlowStateNotSupported:
      break;
    case kOptionNotSupported:
      p[10] = unsupported_option;
      break;
    default:
      if (!other_type_specific.empty()) {
        std::memcpy(p + 10, other_type_specific.data(), other_type_specific.size());
      }
      break;
  }
}

// ---- Acknowledgement Request (§6.5) and Acknowledgement (§6.6) ----

Result<DsrAckRequestRepr> DsrAckRequestRepr::Parse(const DsrOptionView& view) {
  if (view.DataLen() != 2) return Unexpected{ParseError::kMalformed};
  return DsrAckRequestRepr{.identification = LoadBe16(view.Data().data())};
}

void DsrAckRequestRepr::Emit(std::span<uint8_t> out) const {
  StoreBe16(EmitTl(out, dsr_option_type::kAckRequest, 2), identification);
}

Result<DsrAckRepr> DsrAckRepr::Parse(const DsrOptionView& view) {
  if (view.DataLen() != 10) return Unexpected{ParseError::kMalformed};
  const uint8_t* d = view.Data().data();
  return DsrAckRepr{.identification = LoadBe16(d),
                    .ack_source = Ipv4Address::FromBytes(d + 2),
                    .ack_destination = Ipv4Address::FromBytes(d + 6)};
}

void DsrAckRepr::Emit(std::span<uint8_t> out) const {
  uint8_t* p = EmitTl(out, dsr_option_type::kAck, 10);
  StoreBe16(p, identification);
  ack_source.CopyTo(p + 2);
  ack_destination.CopyTo(p + 6);
}

// ---- DSR Source Route (§6.7) ----
// The 16 bits after Opt Data Len: F 0x8000, L 0x4000, Reserved 0x3C00,
// Salvage 0x03C0, Segs Left 0x003F.

Result<DsrSourceRouteRepr> DsrSourceRouteRepr::Parse(const DsrOptionView& view) {
  const size_t n = view.DataLen();
  if (n < 2 || (n - 2) % 4 != 0) return Unexpected{ParseError::kMalformed};
  const auto d = view.Data();
  const uint16_t bits = LoadBe16(d.data());
  DsrSourceRouteRepr r;
  r.first_hop_external = (bits & 0x8000) != 0;
  r.last_hop_external = (bits & 0x4000) != 0;
  r.salvage = static_cast<uint8_t>((bits >> 6) & 0x0F);
  r.segments_left = static_cast<uint8_t>(bits & 0x3F);
  r.addresses = ReadAddresses(d.subspan(2));
  if (r.segments_left > r.addresses.size()) return Unexpected{ParseError::kMalformed};
  return r;
}

void DsrSourceRouteRepr::Emit(std::span<uint8_t> out) const {
  assert(addresses.size() <= kMaxAddresses);
  uint8_t* p = EmitTl(out, dsr_option_type::kSourceRoute, BufferLen() - 2);
  const auto bits =
      static_cast<uint16_t>((first_hop_external ? 0x8000 : 0) | (last_hop_external ? 0x4000 : 0) |
                            ((salvage & 0x0F) << 6) | (segments_left & 0x3F));
  StoreBe16(p, bits);
  WriteAddresses(p + 2, addresses);
}

// ---- Unknown options (§6.1) ----

void DsrUnknownOptionRepr::Emit(std::span<uint8_t> out) const {
  uint8_t* p = EmitTl(out, type, data.size());
  if (!data.empty()) std::memcpy(p, data.data(), data.size());
}

// ---- Dispatch ----

Result<DsrOptionRepr> ParseDsrOption(const DsrOptionView& view) {
  // Wraps a per-option Result<T> into a Result<DsrOptionRepr>.
  auto lift = [](auto r) -> Result<DsrOptionRepr> {
    if (!r) return Unexpected{r.error()};
    return DsrOptionRepr(std::move(*r));
  };
  switch (view.Type()) {
    case dsr_option_type::kPad1:
      return DsrOptionRepr(DsrPad1Repr{});
    case dsr_option_type::kPadN:
      return DsrOptionRepr(DsrPadNRepr{.data_len = view.DataLen()});
    case dsr_option_type::kRouteRequest:
      return lift(DsrRouteRequestRepr::Parse(view));
    case dsr_option_type::kRouteReply:
      return lift(DsrRouteReplyRepr::Parse(view));
    case dsr_option_type::kRouteError:
      return lift(DsrRouteErrorRepr::Parse(view));
    case dsr_option_type::kAckRequest:
      return lift(DsrAckRequestRepr::Parse(view));
    case dsr_option_type::kAck:
      return lift(DsrAckRepr::Parse(view));
    case dsr_option_type::kSourceRoute:
      return lift(DsrSourceRouteRepr::Parse(view));
    default: {
      const auto d = view.Data();
      return DsrOptionRepr(DsrUnknownOptionRepr{.type = view.Type(), .data = {d.begin(), d.end()}});
    }
  }
}

size_t DsrOptionBufferLen(const DsrOptionRepr& option) {
  return std::visit([](const auto& o) { return o.BufferLen(); }, option);
}

void EmitDsrOption(const DsrOptionRepr& option, std::span<uint8_t> out) {
  std::visit([out](const auto& o) { o.Emit(out); }, option);
}

}  // namespace swarmnet::wire
