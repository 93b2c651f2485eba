#include "swarmnet/wifi/wire/mpdu.h"

#include <algorithm>
#include <cassert>

namespace swarmnet::wire {

void EmitMpdu(const Ieee80211HeaderRepr& h, std::span<const uint8_t> body, FcsMode fcs,
              std::span<uint8_t> out) {
  assert(h.kind == FrameKind::kData || body.empty());
  const size_t len = MpduLen(h, body.size(), fcs);
  assert(out.size() >= len);
  out = out.first(len);
  h.Emit(out);
  std::copy(body.begin(), body.end(), out.begin() + static_cast<std::ptrdiff_t>(h.BufferLen()));
  if (fcs == FcsMode::kPresent) WriteFcs(out);
}

std::vector<uint8_t> EmitMpdu(const Ieee80211HeaderRepr& h, std::span<const uint8_t> body,
                              FcsMode fcs) {
  std::vector<uint8_t> out(MpduLen(h, body.size(), fcs));
  EmitMpdu(h, body, fcs, out);
  return out;
}

Result<MpduRepr> ParseMpdu(std::span<const uint8_t> frame, FcsMode fcs) {
  std::span<const uint8_t> unprotected = frame;
  if (fcs == FcsMode::kPresent) {
    constexpr size_t kShortest = HeaderLen(FrameKind::kAck) + kFcsLen;
    if (frame.size() < kShortest) return Unexpected(ParseError::kTruncated);
    auto stripped = StripFcs(frame);
    if (!stripped) return Unexpected(stripped.error());
    unprotected = *stripped;
  }
  auto view = Ieee80211HeaderView::Check(unprotected);
  if (!view) return Unexpected(view.error());
  auto header = Ieee80211HeaderRepr::Parse(*view);
  if (!header) return Unexpected(header.error());
  const std::span<const uint8_t> body = view->Rest();
  if (header->kind != FrameKind::kData && !body.empty()) {
    return Unexpected(ParseError::kMalformed);
  }
  return MpduRepr{*header, body};
}

}  // namespace swarmnet::wire
