#include "swarmnet/routing/wire/ipv4.h"

#include <cassert>

namespace swarmnet::wire {

Result<Ipv4Repr> Ipv4Repr::Parse(const Ipv4View& view, ChecksumMode mode) {
  if (mode == ChecksumMode::kVerify && !view.ChecksumValid()) {
    return Unexpected{ParseError::kBadChecksum};
  }
  if (view.MoreFragments() || view.FragmentOffset() != 0) {
    return Unexpected{ParseError::kUnsupported};
  }
  Ipv4Repr r;
  r.src = view.Source();
  r.dst = view.Destination();
  r.protocol = view.Protocol();
  r.ttl = view.Ttl();
  r.dscp = view.Dscp();
  r.ecn = view.Ecn();
  r.identification = view.Identification();
  r.dont_fragment = view.DontFragment();
  r.payload_len = static_cast<uint16_t>(view.TotalLen() - view.HeaderLen());
  return r;
}

void Ipv4Repr::Emit(std::span<uint8_t> out) const {
  assert(out.size() >= kHeaderLen);
  assert(TotalLen() <= 0xFFFF);
  Ipv4MutView v(out.first(kHeaderLen));
  v.SetVersion(4);
  v.SetHeaderLen(kHeaderLen);  // no options
  v.SetDscp(dscp);
  v.SetEcn(ecn);
  v.SetTotalLen(static_cast<uint16_t>(TotalLen()));
  v.SetIdentification(identification);
  v.ClearFlags();
  v.SetDontFragment(dont_fragment);  // MF = 0: swarmnet never fragments
  v.SetFragmentOffset(0);
  v.SetTtl(ttl);
  v.SetProtocol(protocol);
  v.SetSource(src);
  v.SetDestination(dst);
  v.FillChecksum();
}

}  // namespace swarmnet::wire
