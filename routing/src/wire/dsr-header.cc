#include "swarmnet/routing/wire/dsr-header.h"

#include <cassert>

#include "swarmnet/core/byte-order.h"

namespace swarmnet::wire {

size_t DsrOptionIterator::CurrentSize() const {
  // Framing was validated by DsrHeaderView::Check.
  if (options_[offset_] == dsr_option_type::kPad1) return 1;
  return 2 + size_t{options_[offset_ + 1]};
}

DsrOptionView DsrOptionIterator::operator*() const {
  assert(offset_ < options_.size());
  return DsrOptionView::Check(options_.subspan(offset_, CurrentSize())).value();
}

DsrOptionIterator& DsrOptionIterator::operator++() {
  offset_ += CurrentSize();
  return *this;
}

Result<DsrHeaderView> DsrHeaderView::Check(std::span<const uint8_t> bytes) {
  if (bytes.size() < kFixedLen) return Unexpected{ParseError::kTruncated};
  if ((bytes[1] & 0x80) != 0) return Unexpected{ParseError::kUnsupported};
  const size_t payload_len = LoadBe16(bytes.data() + 2);
  if (kFixedLen + payload_len > bytes.size()) return Unexpected{ParseError::kTruncated};
  // Walk the TLV chain once so iteration needs no checks: every option must
  // end inside the Payload Length the header claims (§6.1).
  const auto options = bytes.subspan(kFixedLen, payload_len);
  size_t offset = 0;
  while (offset < options.size()) {
    auto option = DsrOptionView::Check(options.subspan(offset));
    if (!option) return Unexpected{ParseError::kMalformed};
    offset += option->Size();
  }
  return DsrHeaderView(bytes);
}

uint16_t DsrHeaderView::PayloadLength() const { return LoadBe16(bytes_.data() + 2); }

DsrOptionRange DsrHeaderView::Options() const {
  const auto o = OptionBytes();
  return DsrOptionRange(DsrOptionIterator(o, 0), DsrOptionIterator(o, o.size()));
}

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
  out[0] = next_header;
  out[1] = flow_state ? 0x80 : 0x00;  // Reserved bits zero
  StoreBe16(out.data() + 2, static_cast<uint16_t>(len - DsrHeaderView::kFixedLen));
  size_t offset = DsrHeaderView::kFixedLen;
  for (const DsrOptionRepr& o : options) {
    EmitDsrOption(o, out.subspan(offset));
    offset += DsrOptionBufferLen(o);
  }
}

}  // namespace swarmnet::wire
