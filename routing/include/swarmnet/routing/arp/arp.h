// ARP (RFC 826) on a node's IPv4 interfaces: requests and replies in LLC/SNAP
// frames with EtherType 0x0806 through NetDevice::Send, one ArpCache per
// interface, the wait-reply retry timer, and the pending-datagram queue.
// With ArpConfig::static_resolution, no ARP frame is ever sent: the neighbour
// MAC follows from its address (see ArpConfig).
//
// Receive (RFC 826 "Packet Reception", in that order): an unsupported or
// malformed packet is dropped and counted; the sender pair refreshes an
// existing entry; if the target address is ours, the sender pair is added and
// a request is answered with a unicast reply. Gratuitous ARP and proxy ARP
// are not modelled.
#pragma once

#include "swarmnet/core/counter-fields.h"
#include "swarmnet/core/random.h"

#include <cstdint>
#include <optional>
#include <vector>

#include "swarmnet/core/ipv4-address.h"
#include "swarmnet/core/log.h"
#include "swarmnet/core/mac48-address.h"
#include "swarmnet/core/net-device.h"
#include "swarmnet/core/node.h"
#include "swarmnet/core/packet.h"
#include "swarmnet/core/traced-callback.h"
#include "swarmnet/routing/arp/arp-cache.h"
#include "swarmnet/routing/arp/arp-config.h"
#include "swarmnet/routing/wire/arp.h"

namespace swarmnet {

class Ipv4;

enum class ArpSendResult : uint8_t {
  kSent,           // resolved: handed to the device
  kQueued,         // waiting for a reply
  kQueueFull,      // dropped: pending queue full
  kDead,           // dropped: the neighbour did not answer recently
  kDeviceRefused,  // resolved, but NetDevice::Send returned false
};

class Arp : public NodeComponent {
 public:
  // Registers the node's 0x0806 handler. `ipv4` must outlive the Arp (both
  // are node components; install Ipv4 first). Validates `config`.
  Arp(Node& node, Ipv4& ipv4, const ArpConfig& config = {});
  Arp(const Arp&) = delete;
  Arp& operator=(const Arp&) = delete;

  const ArpConfig& Config() const { return config_; }

  // Sends an IPv4 datagram (header in front) to `next_hop` (unicast) on
  // interface `ifindex`, resolving the MAC first. Every drop, now (queue
  // full, dead entry) or later (no reply), is reported through
  // Ipv4::NotifyDrop with the datagram.
  ArpSendResult Send(Packet datagram, Ipv4Address next_hop, uint32_t ifindex);

  // The resolved MAC of `ip` on `ifindex`, if the cache has a live entry
  // (always, by the rule, in static mode).
  std::optional<Mac48Address> Lookup(Ipv4Address ip, uint32_t ifindex = 0);
  // The static rule: the MAC of host part (ip & ~mask) - 1; nullopt for host 0.
  static std::optional<Mac48Address> StaticMac(Ipv4Address ip, Ipv4Mask mask);
  void Flush();

  // The receive entry point (the node's 0x0806 handler calls it).
  void Receive(NetDevice& dev, Packet packet);

  TracedCallback<const wire::ArpRepr&> tx;  // every ARP packet sent
  TracedCallback<const wire::ArpRepr&> rx;  // every well-formed ARP packet received

  struct Counters {
    uint64_t requests_tx = 0, replies_tx = 0;
    uint64_t requests_rx = 0, replies_rx = 0;
    uint64_t retries = 0;          // requests re-sent after wait_reply_timeout
    uint64_t resolved = 0;         // entries that became alive from a reply/request
    uint64_t rx_malformed = 0;     // truncated or unsupported ARP packets
    uint64_t drop_queue_full = 0;  // datagrams refused: pending queue full
    uint64_t drop_no_reply = 0;    // datagrams dropped when retries ran out
    uint64_t drop_dead = 0;        // datagrams refused for a dead entry
    static constexpr std::array<CounterField<Counters>, 10> kFields{{
        {"requests_tx", &Counters::requests_tx},
        {"replies_tx", &Counters::replies_tx},
        {"requests_rx", &Counters::requests_rx},
        {"replies_rx", &Counters::replies_rx},
        {"retries", &Counters::retries},
        {"resolved", &Counters::resolved},
        {"rx_malformed", &Counters::rx_malformed},
        {"drop_queue_full", &Counters::drop_queue_full},
        {"drop_no_reply", &Counters::drop_no_reply},
        {"drop_dead", &Counters::drop_dead},
    }};
  };
  const Counters& GetCounters() const { return counters_; }

 private:
  void SendRequest(uint32_t ifindex, Ipv4Address target);
  void ArmTimer(uint32_t ifindex, Ipv4Address target, Time at);
  void OnTimer(uint32_t ifindex, Ipv4Address target);
  bool Emit(uint32_t ifindex, const wire::ArpRepr& repr, Mac48Address dest);
  void Release(uint32_t ifindex, Mac48Address mac, std::vector<Packet> datagrams);
  ArpCache& CacheFor(uint32_t ifindex);

  Node& node_;
  Ipv4& ipv4_;
  ArpConfig config_;
  RandomStream jitter_rng_;
  LogComponent log_;
  std::vector<ArpCache> caches_;  // by interface index, grown on demand
  Counters counters_;
};

static_assert(CountersCovered<Arp::Counters>(), "every counter must be in kFields");

}  // namespace swarmnet
