// A node's IPv4 layer (RFC 791, host requirements of RFC 1122 §3): one
// address per device, real 20-byte headers (per-node Identification counter,
// header checksum computed on send and verified on receive), limited and
// subnet-directed broadcast, protocol demultiplexing (UDP 17, DSR 48, ...),
// and a forwarding path with TTL decrement for routing protocols.
//
// Output: Send -> routing protocol (RouteOutput) -> Transmit(next hop) ->
// Prepend(20) + Ipv4Repr::Emit -> neighbour resolution (Arp, or the static
// rule when no Arp is installed) -> NetDevice::Send(EtherType 0x0800).
// Input: NetDevice -> Receive -> checks (drop reasons below) -> local delivery
// to the registered protocol, or the routing protocol's RouteInput.
//
// Not modelled: fragmentation and reassembly (datagrams larger than the MTU
// are refused; received fragments are dropped as bad header), options (never
// sent; skipped on receive), ICMP (no error messages are generated), loopback
// of broadcasts to the sender itself.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "swarmnet/core/counter-fields.h"
#include "swarmnet/core/enum-names.h"
#include "swarmnet/core/inline-function.h"
#include "swarmnet/core/ipv4-address.h"
#include "swarmnet/core/log.h"
#include "swarmnet/core/net-device.h"
#include "swarmnet/core/node.h"
#include "swarmnet/core/packet.h"
#include "swarmnet/core/traced-callback.h"
#include "swarmnet/routing/ipv4/ipv4-routing-protocol.h"
#include "swarmnet/routing/wire/ipv4.h"

namespace swarmnet {

enum class Ipv4DropReason : uint8_t {
  kTruncated,        // shorter than 20 bytes or than its Total Length
  kBadHeader,        // version != 4, IHL < 5 or past Total Length, a fragment
  kBadChecksum,      // header checksum does not verify (RFC 1122 §3.2.1.2)
  kTtlExpired,       // forwarding a datagram with TTL <= 1 (RFC 1812 §5.3.1)
  kNoRoute,          // the routing protocol has no next hop
  kNotForUs,         // unicast for another IP host and nobody forwards it
  kUnknownProtocol,  // for us, but no handler for its Protocol field
  kTooBig,           // larger than the device MTU (we do not fragment)
  kDeviceRefused,    // NetDevice::Send returned false (queue full, link down)
  kArpQueueFull,     // ARP pending queue for the next hop was full
  kArpNoReply,       // ARP gave up on the next hop (retries exhausted)
};
inline constexpr size_t kIpv4DropReasonCount = 11;
template <>
struct EnumNames<Ipv4DropReason> {
  static constexpr std::array<EnumName<Ipv4DropReason>, kIpv4DropReasonCount> kTable{{
      {Ipv4DropReason::kTruncated, "truncated"},
      {Ipv4DropReason::kBadHeader, "bad-header"},
      {Ipv4DropReason::kBadChecksum, "bad-checksum"},
      {Ipv4DropReason::kTtlExpired, "ttl-expired"},
      {Ipv4DropReason::kNoRoute, "no-route"},
      {Ipv4DropReason::kNotForUs, "not-for-us"},
      {Ipv4DropReason::kUnknownProtocol, "unknown-protocol"},
      {Ipv4DropReason::kTooBig, "too-big"},
      {Ipv4DropReason::kDeviceRefused, "device-refused"},
      {Ipv4DropReason::kArpQueueFull, "arp-queue-full"},
      {Ipv4DropReason::kArpNoReply, "arp-no-reply"},
  }};
};
// The table's names are literals, so the view is NUL-terminated.
inline const char* ToString(Ipv4DropReason r) { return EnumToString(r).data(); }

struct Ipv4Interface {
  NetDevice* device = nullptr;
  Ipv4Address address;
  Ipv4Mask mask;
};

class Ipv4 : public NodeComponent {
 public:
  static constexpr uint8_t kDefaultTtl = 64;  // IANA / RFC 1700 recommended

  // Hooks into the node's EtherType 0x0800 handler; routing = DirectRouting.
  explicit Ipv4(Node& node);
  ~Ipv4() override;
  Ipv4(const Ipv4&) = delete;
  Ipv4& operator=(const Ipv4&) = delete;

  Node& GetNode() const { return node_; }

  // Gives `dev` (one of the node's devices) its address; returns the
  // interface index. Throws std::invalid_argument if the device already has
  // one. Connects the device's link-layer feedback when it is a WifiNetDevice.
  uint32_t AddInterface(NetDevice& dev, Ipv4Address address, Ipv4Mask mask);
  size_t InterfaceCount() const { return interfaces_.size(); }
  const Ipv4Interface& Interface(uint32_t i) const { return interfaces_.at(i); }
  // The interface of `dev`, or -1.
  int InterfaceFor(const NetDevice& dev) const;
  Ipv4Address Address(uint32_t i = 0) const { return interfaces_.at(i).address; }
  Ipv4Mask Mask(uint32_t i = 0) const { return interfaces_.at(i).mask; }
  bool IsLocalAddress(Ipv4Address a) const;
  // The source address Send uses for `dst`: the interface on dst's subnet,
  // else interface 0 (transports need it for pseudo-header checksums).
  Ipv4Address SourceFor(Ipv4Address dst) const;
  // 255.255.255.255 or the subnet-directed broadcast of interface i.
  bool IsBroadcast(Ipv4Address a, uint32_t i) const;

  // --- output ---------------------------------------------------------------
  // Originates a datagram: builds the header (source = SourceFor(dst), next
  // Identification) and hands it to the routing protocol. False if it
  // was dropped at once (no route, too big, device or ARP refused) — counted.
  // A datagram to one of our own addresses is delivered locally (loopback).
  bool Send(Packet payload, Ipv4Address dst, uint8_t protocol, uint8_t ttl = kDefaultTtl);
  // For routing protocols: emits `repr` in front of `payload` and sends the
  // datagram to `next_hop` (resolved by ARP unless it is a broadcast address)
  // on interface `ifindex`. repr.payload_len is set from payload.Size().
  bool Transmit(Packet payload, wire::Ipv4Repr repr, Ipv4Address next_hop, uint32_t ifindex);
  // For routing protocols: forwards a received datagram (header in front,
  // as RouteInput got it): decrements TTL with an incremental checksum update
  // (RFC 1624) and sends it to `next_hop`. TTL <= 1 -> kTtlExpired drop.
  bool Forward(Packet datagram, Ipv4Address next_hop, uint32_t ifindex);
  // Sends an already built datagram (header in front) to next_hop.
  bool SendDatagram(Packet datagram, Ipv4Address next_hop, uint32_t ifindex);

  // --- input ----------------------------------------------------------------
  // The receive entry point (the node's 0x0800 handler calls it; tests may
  // inject bytes here). Never throws on bad input: drops and counts.
  void Receive(NetDevice& dev, Packet datagram, PacketType type = PacketType::kHost);

  // (payload after the IPv4 header, header, receiving device)
  using ProtocolHandler = InlineFunction<void(Packet, const wire::Ipv4Repr&, NetDevice&), 32>;
  // One handler per protocol number; replaces an earlier one.
  void RegisterProtocol(uint8_t protocol, ProtocolHandler handler);
  // For encapsulating protocols (DSR, RFC 4728 §8.1.4): hands an inner
  // payload to the handler of repr.protocol, as if it had arrived in a
  // datagram with that header. Unknown protocol -> kUnknownProtocol drop.
  void DeliverLocal(Packet payload, const wire::Ipv4Repr& repr, NetDevice& dev);
  // The Identification for a datagram a routing protocol originates itself.
  uint16_t NextIdentification() { return next_id_++; }

  // --- routing --------------------------------------------------------------
  void SetRoutingProtocol(std::unique_ptr<Ipv4RoutingProtocol> routing);
  Ipv4RoutingProtocol& RoutingProtocol() const { return *routing_; }

  // Called by Arp (and usable by routing protocols that hold datagrams) to
  // count and trace a drop that happened after Send returned.
  void NotifyDrop(const Packet& datagram, Ipv4DropReason reason);
  // The last step, for Arp: hands a datagram to interface `ifindex`'s device
  // for `mac` (EtherType 0x0800), tracing tx, or counting kDeviceRefused.
  bool SendToDevice(Packet datagram, Mac48Address mac, uint32_t ifindex);

  // --- traces and counters -----------------------------------------------------
  // Every datagram handed to a device (header in front), and its interface
  // (fired just before NetDevice::Send; a refusal is then a kDeviceRefused drop).
  TracedCallback<const Packet&, uint32_t> tx;
  // Every datagram accepted for local delivery (header in front).
  TracedCallback<const Packet&, uint32_t> rx;
  // Every drop: the bytes as far as they were built / received.
  TracedCallback<const Packet&, Ipv4DropReason> drop;

  struct Counters {
    uint64_t tx = 0;          // datagrams handed to a device
    uint64_t originated = 0;  // Send calls
    uint64_t rx = 0;          // delivered locally
    uint64_t forwarded = 0;   // Forward calls that reached a device
    uint64_t loopback = 0;    // delivered to ourselves without a device
    using DropReason = Ipv4DropReason;
    std::array<uint64_t, kIpv4DropReasonCount> drops{};
    uint64_t Drops(Ipv4DropReason r) const { return drops[static_cast<size_t>(r)]; }
    static constexpr std::array<CounterField<Counters>, 5> kFields{{
        {"tx", &Counters::tx},
        {"originated", &Counters::originated},
        {"rx", &Counters::rx},
        {"forwarded", &Counters::forwarded},
        {"loopback", &Counters::loopback},
    }};
  };
  const Counters& GetCounters() const { return counters_; }

 private:
  ProtocolHandler* FindProtocol(uint8_t protocol);
  void Drop(const Packet& p, Ipv4DropReason reason);
  void OnTxStatus(uint32_t ifindex, Mac48Address next_hop, const Packet& datagram, bool delivered);

  Node& node_;
  LogComponent log_;
  std::vector<Ipv4Interface> interfaces_;
  std::vector<std::pair<uint8_t, ProtocolHandler>> protocols_;  // a handful: no table
  std::unique_ptr<Ipv4RoutingProtocol> routing_;
  uint16_t next_id_ = 0;  // Identification, per node (RFC 6864 §4.1)
  Counters counters_;
};

static_assert(CountersCovered<Ipv4::Counters>(), "every counter must be in kFields");

}  // namespace swarmnet
