#include "swarmnet/routing/wire/dsr-options.h"

#include <algorithm>
#include <cassert>

namespace swarmnet::wire {
namespace {

// Opt Data Len of an option that occupies `buffer_len` octets in all.
uint8_t DataLenOf(size_t buffer_len) {
  assert(buffer_len >= dsr_option_field::kData && buffer_len <= dsr_option_field::kMaxLen);
  return static_cast<uint8_t>(buffer_len - dsr_option_field::kData);
}

// The addresses of a typed view, in order.
template <class View>
std::vector<Ipv4Address> ReadAddresses(const View& v) {
  std::vector<Ipv4Address> addresses;
  addresses.reserve(v.AddressCount());
  for (size_t i = 0; i < v.AddressCount(); ++i) addresses.push_back(v.Address(i));
  return addresses;
}

template <class View>
void WriteAddresses(View& v, const std::vector<Ipv4Address>& addresses) {
  for (size_t i = 0; i < addresses.size(); ++i) v.SetAddress(i, addresses[i]);
}

}  // namespace

void DsrPad1Repr::Emit(std::span<uint8_t> out) const {
  assert(!out.empty());
  DsrOptionMutView v(out.first(BufferLen()));
  v.SetType(dsr_option_type::kPad1);
}

void DsrPadNRepr::Emit(std::span<uint8_t> out) const {
  assert(out.size() >= BufferLen());
  DsrOptionMutView v(out.first(BufferLen()));
  v.SetType(dsr_option_type::kPadN);
  v.SetDataLen(data_len);
  std::fill(v.Data().begin(), v.Data().end(), uint8_t{0});
}

// ---- Route Request (§6.2) ----

Result<DsrRouteRequestRepr> DsrRouteRequestRepr::Parse(const DsrOptionView& view) {
  auto v = DsrRouteRequestView::Check(view);
  if (!v) return Unexpected{v.error()};
  DsrRouteRequestRepr r;
  r.identification = v->Identification();
  r.target = v->Target();
  r.addresses = ReadAddresses(*v);
  return r;
}

void DsrRouteRequestRepr::Emit(std::span<uint8_t> out) const {
  assert(addresses.size() <= kMaxAddresses);
  assert(out.size() >= BufferLen());
  DsrRouteRequestMutView v(out.first(BufferLen()));
  v.SetType(dsr_option_type::kRouteRequest);
  v.SetDataLen(DataLenOf(BufferLen()));
  v.SetIdentification(identification);
  v.SetTarget(target);
  WriteAddresses(v, addresses);
}

// ---- Route Reply (§6.3) ----

Result<DsrRouteReplyRepr> DsrRouteReplyRepr::Parse(const DsrOptionView& view) {
  auto v = DsrRouteReplyView::Check(view);
  if (!v) return Unexpected{v.error()};
  DsrRouteReplyRepr r;
  r.last_hop_external = v->LastHopExternal();  // Reserved bits ignored on receipt
  r.addresses = ReadAddresses(*v);
  return r;
}

void DsrRouteReplyRepr::Emit(std::span<uint8_t> out) const {
  assert(addresses.size() <= kMaxAddresses);
  assert(out.size() >= BufferLen());
  DsrRouteReplyMutView v(out.first(BufferLen()));
  v.SetType(dsr_option_type::kRouteReply);
  v.SetDataLen(DataLenOf(BufferLen()));
  v.SetLastHopExternal(last_hop_external);
  v.ClearReserved();
  WriteAddresses(v, addresses);
}

// ---- Route Error (§6.4) ----

size_t DsrRouteErrorRepr::TypeSpecificLen() const {
  switch (error_type) {
    case kNodeUnreachable:
      return Ipv4Address::kLen;
    case kFlowStateNotSupported:
      return 0;
    case kOptionNotSupported:
      return 1;
    default:
      return other_type_specific.size();
  }
}

Result<DsrRouteErrorRepr> DsrRouteErrorRepr::Parse(const DsrOptionView& view) {
  auto v = DsrRouteErrorView::Check(view);
  if (!v) return Unexpected{v.error()};
  DsrRouteErrorRepr r;
  r.error_type = v->ErrorType();
  r.salvage = v->Salvage();  // high nibble reserved
  r.error_source = v->ErrorSource();
  r.error_destination = v->ErrorDestination();
  const auto specific = v->TypeSpecific();
  switch (r.error_type) {
    case kNodeUnreachable:
      if (specific.size() != Ipv4Address::kLen) return Unexpected{ParseError::kMalformed};
      r.unreachable_node = v->UnreachableNode();
      break;
    case kFlowStateNotSupported:
      if (!specific.empty()) return Unexpected{ParseError::kMalformed};
      break;
    case kOptionNotSupported:
      if (specific.size() != 1) return Unexpected{ParseError::kMalformed};
      r.unsupported_option = v->UnsupportedOption();
      break;
    default:
      r.other_type_specific.assign(specific.begin(), specific.end());
      break;
  }
  return r;
}

void DsrRouteErrorRepr::Emit(std::span<uint8_t> out) const {
  assert(out.size() >= BufferLen());
  DsrRouteErrorMutView v(out.first(BufferLen()));
  v.SetType(dsr_option_type::kRouteError);
  v.SetDataLen(DataLenOf(BufferLen()));
  v.SetErrorType(error_type);
  v.SetSalvage(salvage);
  v.ClearReserved();
  v.SetErrorSource(error_source);
  v.SetErrorDestination(error_destination);
  switch (error_type) {
    case kNodeUnreachable:
      v.SetUnreachableNode(unreachable_node);
      break;
    case kFlowStateNotSupported:
      break;
    case kOptionNotSupported:
      v.SetUnsupportedOption(unsupported_option);
      break;
    default:
      std::copy(other_type_specific.begin(), other_type_specific.end(), v.TypeSpecific().begin());
      break;
  }
}

// ---- Acknowledgement Request (§6.5) and Acknowledgement (§6.6) ----

Result<DsrAckRequestRepr> DsrAckRequestRepr::Parse(const DsrOptionView& view) {
  auto v = DsrAckRequestView::Check(view);
  if (!v) return Unexpected{v.error()};
  return DsrAckRequestRepr{.identification = v->Identification()};
}

void DsrAckRequestRepr::Emit(std::span<uint8_t> out) const {
  assert(out.size() >= BufferLen());
  DsrAckRequestMutView v(out.first(BufferLen()));
  v.SetType(dsr_option_type::kAckRequest);
  v.SetDataLen(DataLenOf(BufferLen()));
  v.SetIdentification(identification);
}

Result<DsrAckRepr> DsrAckRepr::Parse(const DsrOptionView& view) {
  auto v = DsrAckView::Check(view);
  if (!v) return Unexpected{v.error()};
  return DsrAckRepr{.identification = v->Identification(),
                    .ack_source = v->AckSource(),
                    .ack_destination = v->AckDestination()};
}

void DsrAckRepr::Emit(std::span<uint8_t> out) const {
  assert(out.size() >= BufferLen());
  DsrAckMutView v(out.first(BufferLen()));
  v.SetType(dsr_option_type::kAck);
  v.SetDataLen(DataLenOf(BufferLen()));
  v.SetIdentification(identification);
  v.SetAckSource(ack_source);
  v.SetAckDestination(ack_destination);
}

// ---- DSR Source Route (§6.7) ----

Result<DsrSourceRouteRepr> DsrSourceRouteRepr::Parse(const DsrOptionView& view) {
  auto v = DsrSourceRouteView::Check(view);
  if (!v) return Unexpected{v.error()};
  DsrSourceRouteRepr r;
  r.first_hop_external = v->FirstHopExternal();
  r.last_hop_external = v->LastHopExternal();
  r.salvage = v->Salvage();
  r.segments_left = v->SegmentsLeft();
  r.addresses = ReadAddresses(*v);
  if (r.segments_left > r.addresses.size()) return Unexpected{ParseError::kMalformed};
  return r;
}

void DsrSourceRouteRepr::Emit(std::span<uint8_t> out) const {
  assert(addresses.size() <= kMaxAddresses);
  assert(out.size() >= BufferLen());
  DsrSourceRouteMutView v(out.first(BufferLen()));
  v.SetType(dsr_option_type::kSourceRoute);
  v.SetDataLen(DataLenOf(BufferLen()));
  v.SetFirstHopExternal(first_hop_external);
  v.SetLastHopExternal(last_hop_external);
  v.ClearReserved();
  v.SetSalvage(salvage);
  v.SetSegmentsLeft(segments_left);
  WriteAddresses(v, addresses);
}

// ---- Unknown options (§6.1) ----

void DsrUnknownOptionRepr::Emit(std::span<uint8_t> out) const {
  assert(out.size() >= BufferLen());
  DsrOptionMutView v(out.first(BufferLen()));
  v.SetType(type);
  v.SetDataLen(DataLenOf(BufferLen()));
  std::copy(data.begin(), data.end(), v.Data().begin());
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
