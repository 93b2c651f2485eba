#include "swarmnet/wifi/wire/ieee80211-header.h"

namespace swarmnet::wire {

Ieee80211HeaderRepr Ieee80211HeaderRepr::Data(const Mac48Address& da, const Mac48Address& sa,
                                              const Mac48Address& bssid, uint16_t sequence_number,
                                              uint16_t duration_us, FrameFlags flags) {
  Ieee80211HeaderRepr h;
  h.kind = FrameKind::kData;
  h.flags = flags;
  h.duration_us = duration_us;
  h.addr1 = da;
  h.addr2 = sa;
  h.addr3 = bssid;
  h.sequence_number = sequence_number;
  return h;
}

Ieee80211HeaderRepr Ieee80211HeaderRepr::Rts(const Mac48Address& ra, const Mac48Address& ta,
                                             uint16_t duration_us) {
  Ieee80211HeaderRepr h;
  h.kind = FrameKind::kRts;
  h.duration_us = duration_us;
  h.addr1 = ra;
  h.addr2 = ta;
  return h;
}

Ieee80211HeaderRepr Ieee80211HeaderRepr::Cts(const Mac48Address& ra, uint16_t duration_us) {
  Ieee80211HeaderRepr h;
  h.kind = FrameKind::kCts;
  h.duration_us = duration_us;
  h.addr1 = ra;
  return h;
}

Ieee80211HeaderRepr Ieee80211HeaderRepr::Ack(const Mac48Address& ra, uint16_t duration_us) {
  Ieee80211HeaderRepr h;
  h.kind = FrameKind::kAck;
  h.duration_us = duration_us;
  h.addr1 = ra;
  return h;
}

Result<Ieee80211HeaderRepr> Ieee80211HeaderRepr::Parse(const Ieee80211HeaderView& view) {
  Ieee80211HeaderRepr h;
  h.kind = view.Kind();
  h.flags = view.Fc().flags;
  const uint16_t duration_id = view.DurationId();
  if (duration_id & 0x8000) return Unexpected(ParseError::kUnsupported);
  h.duration_us = duration_id;
  h.addr1 = view.Addr1();
  if (HasAddr2(h.kind)) h.addr2 = view.Addr2();
  if (HasAddr3AndSequence(h.kind)) {
    h.addr3 = view.Addr3();
    const uint16_t sc = view.SequenceControl();
    h.sequence_number = static_cast<uint16_t>(sc >> 4);
    h.fragment_number = static_cast<uint8_t>(sc & 0xF);
  }
  return h;
}

void Ieee80211HeaderRepr::Emit(std::span<uint8_t> out) const {
  assert(out.size() >= BufferLen());
  assert(duration_us <= kMaxDurationUs);
  assert(sequence_number <= kMaxSequenceNumber && fragment_number <= kMaxFragmentNumber);
  uint8_t* p = out.data();
  StoreLe16(p, FrameControlRepr::For(kind, flags).Pack());
  StoreLe16(p + 2, static_cast<uint16_t>(duration_us & kMaxDurationUs));
  addr1.CopyTo(p + 4);
  if (HasAddr2(kind)) addr2.CopyTo(p + 10);
  if (HasAddr3AndSequence(kind)) {
    addr3.CopyTo(p + 16);
    StoreLe16(p + 22, SequenceControl());
  }
}

}  // namespace swarmnet::wire
