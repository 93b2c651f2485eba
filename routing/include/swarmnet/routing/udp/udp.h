// A node's UDP layer (RFC 768): builds datagrams with the pseudo-header
// checksum (always computed, RFC 1122 §4.1.3.4), demultiplexes received ones
// by destination port. A datagram for a port nobody has bound is dropped and
// counted (no ICMP Port Unreachable: ICMP is not modelled).
#pragma once

#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

#include "swarmnet/core/counter-fields.h"
#include "swarmnet/core/ipv4-address.h"
#include "swarmnet/core/net-device.h"
#include "swarmnet/core/node.h"
#include "swarmnet/core/packet.h"
#include "swarmnet/core/traced-callback.h"
#include "swarmnet/routing/udp/udp-socket.h"
#include "swarmnet/routing/wire/ipv4.h"

namespace swarmnet {

class Ipv4;

class Udp : public NodeComponent {
 public:
  static constexpr uint16_t kEphemeralFirst = 49152;  // RFC 6335 §6
  static constexpr uint16_t kEphemeralLast = 65535;

  // Registers IP protocol 17 with `ipv4` (which must outlive the Udp).
  Udp(Node& node, Ipv4& ipv4);
  ~Udp() override;
  Udp(const Udp&) = delete;
  Udp& operator=(const Udp&) = delete;

  // The socket lives as long as the Udp (the node).
  UdpSocket& CreateSocket();

  // The receive entry point (Ipv4 calls it with the bytes after the IP header).
  void Receive(Packet segment, const wire::Ipv4Repr& ip, NetDevice& dev);

  // Every datagram sent / delivered to a socket (UDP header in front).
  TracedCallback<const Packet&> tx;
  TracedCallback<const Packet&> rx;

  struct Counters {
    uint64_t tx = 0;               // datagrams handed to Ipv4 successfully
    uint64_t tx_failed = 0;        // SendTo refused (no route, queues full, too big)
    uint64_t rx = 0;               // delivered to a socket
    uint64_t rx_no_port = 0;       // no socket bound to the destination port
    uint64_t rx_bad_checksum = 0;  // pseudo-header checksum failed
    uint64_t rx_malformed = 0;     // truncated, Length < 8 or past the IP payload
    static constexpr std::array<CounterField<Counters>, 6> kFields{{
        {"tx", &Counters::tx},
        {"tx_failed", &Counters::tx_failed},
        {"rx", &Counters::rx},
        {"rx_no_port", &Counters::rx_no_port},
        {"rx_bad_checksum", &Counters::rx_bad_checksum},
        {"rx_malformed", &Counters::rx_malformed},
    }};
  };
  const Counters& GetCounters() const { return counters_; }

 private:
  friend class UdpSocket;
  bool BindSocket(UdpSocket& s, uint16_t port);
  void Unbind(UdpSocket& s);
  bool SendFrom(UdpSocket& s, Packet payload, Ipv4Address dst, uint16_t port);

  Node& node_;
  Ipv4& ipv4_;
  std::vector<std::unique_ptr<UdpSocket>> sockets_;
  std::unordered_map<uint16_t, UdpSocket*> bound_;
  uint16_t next_ephemeral_ = kEphemeralFirst;
  Counters counters_;
};

static_assert(CountersCovered<Udp::Counters>(), "every counter must be in kFields");

}  // namespace swarmnet
