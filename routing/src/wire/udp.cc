#include "swarmnet/routing/wire/udp.h"

#include <cassert>

#include "swarmnet/routing/wire/ipv4.h"

namespace swarmnet::wire {

void AddUdpPseudoHeader(InternetChecksum& sum, Ipv4Address src, Ipv4Address dst,
                        uint16_t udp_length) {
  sum.AddU32(src.ToUint32());
  sum.AddU32(dst.ToUint32());
  sum.AddU16(ip_protocol::kUdp);  // zero octet, then protocol
  sum.AddU16(udp_length);
}

Result<UdpRepr> UdpRepr::Parse(const UdpView& view, Ipv4Address src, Ipv4Address dst,
                               ChecksumMode mode) {
  if (mode == ChecksumMode::kVerify && !view.ChecksumValid(src, dst)) {
    return Unexpected{ParseError::kBadChecksum};
  }
  UdpRepr r;
  r.src_port = view.SourcePort();
  r.dst_port = view.DestinationPort();
  r.payload_len = static_cast<uint16_t>(view.Length() - kHeaderLen);
  return r;
}

void UdpRepr::Emit(std::span<uint8_t> out, Ipv4Address src, Ipv4Address dst) const {
  assert(out.size() >= BufferLen());
  assert(BufferLen() <= 0xFFFF);
  UdpMutView v(out.first(BufferLen()));
  v.SetSourcePort(src_port);
  v.SetDestinationPort(dst_port);
  v.SetLength(static_cast<uint16_t>(BufferLen()));
  v.FillChecksum(src, dst);
}

}  // namespace swarmnet::wire
