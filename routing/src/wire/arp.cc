#include "swarmnet/routing/wire/arp.h"

#include <cassert>

namespace swarmnet::wire {

static_assert(ArpRepr::kLen == 28);

Result<ArpRepr> ArpRepr::Parse(const ArpView& view) {
  if (view.HardwareType() != kHardwareTypeEthernet || view.ProtocolType() != ether_type::kIpv4 ||
      view.HardwareLen() != Mac48Address::kLen || view.ProtocolLen() != Ipv4Address::kLen) {
    return Unexpected{ParseError::kUnsupported};
  }
  const uint16_t op = view.Operation();
  if (op != static_cast<uint16_t>(ArpOperation::kRequest) &&
      op != static_cast<uint16_t>(ArpOperation::kReply)) {
    return Unexpected{ParseError::kUnsupported};
  }
  ArpRepr r;
  r.operation = static_cast<ArpOperation>(op);
  r.sender_hw = Mac48Address::FromBytes(view.SenderHardwareAddress().data());
  r.sender_ip = Ipv4Address::FromBytes(view.SenderProtocolAddress().data());
  r.target_hw = Mac48Address::FromBytes(view.TargetHardwareAddress().data());
  r.target_ip = Ipv4Address::FromBytes(view.TargetProtocolAddress().data());
  return r;
}

void ArpRepr::Emit(std::span<uint8_t> out) const {
  assert(out.size() >= kLen);
  ArpMutView v(out.first(kLen));
  v.SetHardwareType(kHardwareTypeEthernet);
  v.SetProtocolType(ether_type::kIpv4);
  v.SetHardwareLen(Mac48Address::kLen);
  v.SetProtocolLen(Ipv4Address::kLen);
  v.SetOperation(static_cast<uint16_t>(operation));
  v.SetSenderHardwareAddress(sender_hw);
  v.SetSenderProtocolAddress(sender_ip);
  v.SetTargetHardwareAddress(target_hw);
  v.SetTargetProtocolAddress(target_ip);
}

}  // namespace swarmnet::wire
