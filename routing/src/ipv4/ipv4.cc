#include "swarmnet/routing/ipv4/ipv4.h"

#include <stdexcept>
#include <string>

#include "swarmnet/core/simulation.h"
#include "swarmnet/routing/arp/arp.h"
#include "swarmnet/routing/ipv4/direct-routing.h"

namespace swarmnet {

Ipv4::Ipv4(Node& node) : node_(node), log_(node.Sim().Log().Component("ipv4")) {
  node_.RegisterProtocolHandler(
      wire::ether_type::kIpv4,
      [this](NetDevice& dev, Packet p, uint16_t, Mac48Address, Mac48Address, PacketType type) {
        Receive(dev, std::move(p), type);
      });
  SetRoutingProtocol(std::make_unique<DirectRouting>());
}

Ipv4::~Ipv4() = default;

uint32_t Ipv4::AddInterface(NetDevice& dev, Ipv4Address address, Ipv4Mask mask) {
  if (InterfaceFor(dev) >= 0) {
    throw std::invalid_argument("Ipv4::AddInterface: device " + std::to_string(dev.IfIndex()) +
                                " of node " + std::to_string(node_.Id()) +
                                " already has an address (one per device)");
  }
  const auto index = static_cast<uint32_t>(interfaces_.size());
  interfaces_.push_back(Ipv4Interface{&dev, address, mask});
  dev.tx_status.Connect(
      [this, index](Mac48Address hop, const Packet& packet, uint16_t ethertype, bool ok) {
        if (ethertype == wire::ether_type::kIpv4) OnTxStatus(index, hop, packet, ok);
      });
  return index;
}

int Ipv4::InterfaceFor(const NetDevice& dev) const {
  for (size_t i = 0; i < interfaces_.size(); ++i)
    if (interfaces_[i].device == &dev) return static_cast<int>(i);
  return -1;
}

bool Ipv4::IsLocalAddress(Ipv4Address a) const {
  for (const auto& i : interfaces_)
    if (i.address == a) return true;
  return false;
}

Ipv4Address Ipv4::SourceFor(Ipv4Address dst) const {
  for (const auto& i : interfaces_)
    if (!dst.IsBroadcast() && dst.IsInSameSubnet(i.address, i.mask)) return i.address;
  return interfaces_.empty() ? Ipv4Address() : interfaces_[0].address;
}

bool Ipv4::IsBroadcast(Ipv4Address a, uint32_t i) const {
  return a.IsBroadcast() || (i < interfaces_.size() && a.IsSubnetBroadcast(interfaces_[i].mask) &&
                             a.IsInSameSubnet(interfaces_[i].address, interfaces_[i].mask));
}

void Ipv4::SetRoutingProtocol(std::unique_ptr<Ipv4RoutingProtocol> routing) {
  if (!routing) throw std::invalid_argument("Ipv4::SetRoutingProtocol: null protocol");
  routing_ = std::move(routing);
  routing_->Attach(*this);
}

void Ipv4::RegisterProtocol(uint8_t protocol, ProtocolHandler handler) {
  for (auto& [number, fn] : protocols_) {
    if (number == protocol) {
      fn = std::move(handler);
      return;
    }
  }
  protocols_.emplace_back(protocol, std::move(handler));
}

// --- output -------------------------------------------------------------------

bool Ipv4::Send(Packet payload, Ipv4Address dst, uint8_t protocol, uint8_t ttl) {
  ++counters_.originated;
  wire::Ipv4Repr repr;
  repr.src = SourceFor(dst);
  repr.dst = dst;
  repr.protocol = protocol;
  repr.ttl = ttl;
  repr.identification = next_id_++;
  if (payload.Size() > 65535 - wire::Ipv4Repr::kHeaderLen) {
    Drop(payload, Ipv4DropReason::kTooBig);
    return false;
  }
  repr.payload_len = static_cast<uint16_t>(payload.Size());

  if (IsLocalAddress(dst)) {
    // Loopback (RFC 1122 §3.3.4.2 "internal loopback"): delivered as an
    // event, never re-entrantly, with the header it would have had.
    ++counters_.loopback;
    NetDevice* dev = interfaces_.empty() ? nullptr : interfaces_[0].device;
    for (const auto& i : interfaces_)
      if (i.address == dst) dev = i.device;
    node_.Sim().ScheduleNow([this, payload = std::move(payload), repr, dev]() mutable {
      ProtocolHandler* handler = FindProtocol(repr.protocol);
      if (handler == nullptr) {
        Drop(payload, Ipv4DropReason::kUnknownProtocol);
        return;
      }
      ++counters_.rx;
      (*handler)(std::move(payload), repr, *dev);
    });
    return true;
  }
  switch (routing_->RouteOutput(std::move(payload), repr)) {
    case RouteOutcome::kSent:
    case RouteOutcome::kQueued:
      return true;
    case RouteOutcome::kNoRoute:
      Drop(Packet(), Ipv4DropReason::kNoRoute);
      return false;
    case RouteOutcome::kSendFailed:
      return false;
  }
  return false;
}

bool Ipv4::Transmit(Packet payload, wire::Ipv4Repr repr, Ipv4Address next_hop, uint32_t ifindex) {
  if (payload.Size() > 65535 - wire::Ipv4Repr::kHeaderLen) {
    Drop(payload, Ipv4DropReason::kTooBig);
    return false;
  }
  repr.payload_len = static_cast<uint16_t>(payload.Size());
  repr.Emit(payload.Prepend(wire::Ipv4Repr::kHeaderLen));
  return SendDatagram(std::move(payload), next_hop, ifindex);
}

bool Ipv4::Forward(Packet datagram, Ipv4Address next_hop, uint32_t ifindex) {
  auto view = wire::Ipv4View::Check(datagram.Bytes());
  if (!view) {
    Drop(datagram, Ipv4DropReason::kBadHeader);
    return false;
  }
  // The same bytes checked again, now writable (a shared buffer is copied
  // here, not for a datagram the check above refused).
  auto header = wire::Ipv4MutView::Check(datagram.MutableBytes());
  if (!header->DecrementTtl()) {
    Drop(datagram, Ipv4DropReason::kTtlExpired);
    return false;
  }
  if (!SendDatagram(std::move(datagram), next_hop, ifindex)) return false;
  ++counters_.forwarded;
  return true;
}

bool Ipv4::SendDatagram(Packet datagram, Ipv4Address next_hop, uint32_t ifindex) {
  if (ifindex >= interfaces_.size()) {
    Drop(datagram, Ipv4DropReason::kNoRoute);
    return false;
  }
  NetDevice& dev = *interfaces_[ifindex].device;
  if (datagram.Size() > dev.Mtu()) {
    Drop(datagram, Ipv4DropReason::kTooBig);  // DF semantics: we never fragment
    return false;
  }
  if (IsBroadcast(next_hop, ifindex)) {
    // RFC 1122 §3.3.6: IP broadcasts go in link-layer broadcasts.
    return SendToDevice(std::move(datagram), Mac48Address::Broadcast(), ifindex);
  }
  Arp* arp = node_.Find<Arp>();
  if (arp == nullptr) {
    // No ARP installed: the static rule (see ArpConfig::static_resolution).
    auto mac = Arp::StaticMac(next_hop, interfaces_[ifindex].mask);
    if (!mac) {
      Drop(datagram, Ipv4DropReason::kNoRoute);
      return false;
    }
    return SendToDevice(std::move(datagram), *mac, ifindex);
  }
  // Arp reports its own refusals (it holds the bytes) through NotifyDrop.
  const ArpSendResult r = arp->Send(std::move(datagram), next_hop, ifindex);
  return r == ArpSendResult::kSent || r == ArpSendResult::kQueued;
}

void Ipv4::NotifyDrop(const Packet& datagram, Ipv4DropReason reason) {
  Drop(datagram, reason);
  // A neighbour that does not answer ARP is as unreachable as one that does
  // not ACK: the routing protocol hears of it the same way (DSR's route
  // maintenance would otherwise keep a route through it, RFC 4728 §8.3).
  if (reason == Ipv4DropReason::kArpNoReply && routing_ != nullptr) {
    routing_->NotifyTxStatus(0, Mac48Address(), datagram, false);
  }
}

bool Ipv4::SendToDevice(Packet datagram, Mac48Address mac, uint32_t ifindex) {
  NetDevice& dev = *interfaces_.at(ifindex).device;
  // A copy that outlives Send would force the device to reallocate when it
  // prepends LLC/SNAP (the buffer would be shared), so keep one only when
  // someone listens to drops.
  Packet keep = drop.HasSinks() ? datagram : Packet();
  const size_t size = datagram.Size();
  tx(datagram, ifindex);
  if (!dev.Send(std::move(datagram), mac, wire::ether_type::kIpv4)) {
    if (keep.Empty()) keep = Packet(size);
    Drop(keep, Ipv4DropReason::kDeviceRefused);
    return false;
  }
  ++counters_.tx;
  return true;
}

void Ipv4::Drop(const Packet& p, Ipv4DropReason reason) {
  ++counters_.drops[static_cast<size_t>(reason)];
  SWARMNET_LOG(log_, kDebug) << "node " << node_.Id() << ": drop " << ToString(reason) << " ("
                             << p.Size() << " bytes)";
  drop(p, reason);
}

// --- input --------------------------------------------------------------------

void Ipv4::Receive(NetDevice& dev, Packet datagram, PacketType type) {
  auto view = wire::Ipv4View::Check(datagram.Bytes());
  if (!view) {
    Drop(datagram, view.error() == ParseError::kTruncated ? Ipv4DropReason::kTruncated
                                                          : Ipv4DropReason::kBadHeader);
    return;
  }
  // RFC 1122 §3.2.1.2: a datagram whose header checksum fails is discarded.
  auto repr = wire::Ipv4Repr::Parse(*view);
  if (!repr) {
    Drop(datagram, repr.error() == ParseError::kBadChecksum ? Ipv4DropReason::kBadChecksum
                                                            : Ipv4DropReason::kBadHeader);
    return;
  }
  const size_t header_len = view->HeaderLen();
  const size_t total_len = view->TotalLen();
  datagram.RemoveBack(datagram.Size() - total_len);  // link-layer padding

  const int ifindex = InterfaceFor(dev);
  const bool local = IsLocalAddress(repr->dst) ||
                     (ifindex >= 0 && IsBroadcast(repr->dst, static_cast<uint32_t>(ifindex))) ||
                     repr->dst.IsBroadcast();
  if (!local) {
    // Overheard frames (promiscuous) are the routing protocol's own business.
    if (type == PacketType::kOtherHost || !routing_->RouteInput(datagram, *repr, dev)) {
      Drop(datagram, Ipv4DropReason::kNotForUs);
    }
    return;
  }
  ProtocolHandler* handler = FindProtocol(repr->protocol);
  if (handler == nullptr) {
    Drop(datagram, Ipv4DropReason::kUnknownProtocol);  // ICMP Protocol Unreachable not modelled
    return;
  }
  ++counters_.rx;
  rx(datagram, ifindex < 0 ? 0u : static_cast<uint32_t>(ifindex));
  datagram.RemoveFront(header_len);
  (*handler)(std::move(datagram), *repr, dev);
}

void Ipv4::DeliverLocal(Packet payload, const wire::Ipv4Repr& repr, NetDevice& dev) {
  ProtocolHandler* handler = FindProtocol(repr.protocol);
  if (handler == nullptr) {
    Drop(payload, Ipv4DropReason::kUnknownProtocol);
    return;
  }
  (*handler)(std::move(payload), repr, dev);
}

Ipv4::ProtocolHandler* Ipv4::FindProtocol(uint8_t protocol) {
  for (auto& [number, fn] : protocols_)
    if (number == protocol && fn) return &fn;
  return nullptr;
}

void Ipv4::OnTxStatus(uint32_t ifindex, Mac48Address next_hop, const Packet& datagram,
                      bool delivered) {
  // The device reports the datagram as we handed it to Send.
  routing_->NotifyTxStatus(ifindex, next_hop, datagram, delivered);
}

}  // namespace swarmnet
