#include "swarmnet/routing/wire/dsr-header.h"

#include <cassert>

namespace swarmnet::wire {

Result<DsrHeaderRepr> DsrHeaderRepr::Parse(const DsrHeaderView& view) {
  DsrHeaderRepr r;
  r.next_header = view.NextHeader();
  r.flow_state = view.FlowState();
  for (const DsrOptionView option : view.Options()) {
    auto parsed = ParseDsrOption(option);
    if (!parsed) return Unexpected{parsed.error()};
    r.options.push_back(std::move(*parsed));
  }
  return r;
}

size_t DsrHeaderRepr::BufferLen() const {
  size_t len = DsrHeaderView::kFixedLen;
  for (const DsrOptionRepr& o : options) len += DsrOptionBufferLen(o);
  return len;
}

void DsrHeaderRepr::Emit(std::span<uint8_t> out) const {
  const size_t len = BufferLen();
  assert(out.size() >= len);
  assert(len - DsrHeaderView::kFixedLen <= 0xFFFF);
  DsrHeaderMutView v(out.first(len));
  v.SetNextHeader(next_header);
  v.SetFlowState(flow_state);
  v.ClearReserved();
  v.SetPayloadLength(static_cast<uint16_t>(len - DsrHeaderView::kFixedLen));
  const std::span<uint8_t> option_bytes = v.OptionBytes();
  size_t offset = 0;
  for (const DsrOptionRepr& o : options) {
    EmitDsrOption(o, option_bytes.subspan(offset));
    offset += DsrOptionBufferLen(o);
  }
}

}  // namespace swarmnet::wire
