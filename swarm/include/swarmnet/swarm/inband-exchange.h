// Knowledge exchange in band: each slot every alive vehicle broadcasts its
// knowledge base as one UDP datagram (control/wire/knowledge-message.h) to
// port `port`, at a uniform random time in the first half of `window`,
// through its own IPv4/MAC/PHY with the data traffic; a vehicle merges what
// it receives, if it receives it. The vehicles decide at the end of the
// window. Target updates are UDP unicasts from the server (routed like any
// datagram, by DSR in the paper's stack), repeated for 5 slots.
#pragma once

#include <vector>

#include "swarmnet/swarm/knowledge-exchange.h"

namespace swarmnet {

class UdpSocket;

struct InbandExchangeConfig {
  uint16_t port = 5000;
  Time window = MilliSeconds(100);  // must be shorter than the slot
};

class InbandExchange final : public KnowledgeExchange {
 public:
  explicit InbandExchange(InbandExchangeConfig config) : config_(config) {}

  void Attach(Simulation& sim, ExchangeHost& host, Time slot) override;
  void AddVehicle(uint32_t id, Node& node, NetDevice& device) override;
  void SetServer(Node& node, NetDevice& device) override;
  Time ShareKnowledge() override;
  void SendTargetUpdate(uint32_t vehicle, const Target& target, uint32_t version,
                        Time issued) override;
  int TargetUpdateRepeats() const override { return 5; }

 private:
  void Broadcast(uint32_t vehicle);
  void OnMessage(uint32_t vehicle, const uint8_t* data, size_t len);

  InbandExchangeConfig config_;
  Simulation* sim_ = nullptr;
  ExchangeHost* host_ = nullptr;
  std::vector<Node*> nodes_;         // by vehicle id
  std::vector<UdpSocket*> sockets_;  // by vehicle id
  UdpSocket* server_socket_ = nullptr;
};

}  // namespace swarmnet
