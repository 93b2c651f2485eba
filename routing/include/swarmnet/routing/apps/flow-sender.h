// The sending half shared by CbrSource and OnOffSource: a UDP socket on the
// source node, the destination, and the bookkeeping of every datagram
// offered (FlowTag with flow id, sequence number and send time; counters;
// the flow monitor's tx record).
#pragma once

#include <cstdint>

#include "swarmnet/core/counter-fields.h"
#include "swarmnet/core/ipv4-address.h"
#include "swarmnet/core/node.h"
#include "swarmnet/core/packet.h"
#include "swarmnet/core/traced-callback.h"

namespace swarmnet {

class FlowMonitor;
class UdpSocket;

struct SourceCounters {
  uint64_t tx_packets = 0;     // datagrams UDP accepted
  uint64_t tx_bytes = 0;       // their payload bytes
  uint64_t send_failures = 0;  // datagrams UDP refused at once (no route, queue full, ...)
  static constexpr std::array<CounterField<SourceCounters>, 3> kFields{{
      {"tx_packets", &SourceCounters::tx_packets},
      {"tx_bytes", &SourceCounters::tx_bytes},
      {"send_failures", &SourceCounters::send_failures},
  }};
};

class FlowSender {
 public:
  // Creates (and binds to an ephemeral port) a socket on `node`'s Udp, which
  // must be installed. `monitor` may be null.
  FlowSender(Node& node, Ipv4Address remote, uint16_t remote_port, uint32_t payload_bytes,
             uint32_t flow_id, FlowMonitor* monitor);
  FlowSender(const FlowSender&) = delete;
  FlowSender& operator=(const FlowSender&) = delete;

  // Builds, tags and sends one datagram now; false if UDP refused it.
  bool SendOne();

  uint32_t FlowId() const { return flow_id_; }
  uint32_t PayloadBytes() const { return payload_bytes_; }
  uint16_t LocalPort() const;
  const SourceCounters& Counters() const { return counters_; }
  // Every datagram offered (payload with its FlowTag), whether or not UDP took
  // it.
  TracedCallback<const Packet&> tx;

 private:
  Node& node_;
  UdpSocket& socket_;
  Ipv4Address remote_;
  uint16_t remote_port_;
  uint32_t payload_bytes_;
  uint32_t flow_id_;
  FlowMonitor* monitor_;
  uint32_t next_seq_ = 0;
  SourceCounters counters_;
};

static_assert(CountersCovered<SourceCounters>(), "every counter must be in kFields");

}  // namespace swarmnet
