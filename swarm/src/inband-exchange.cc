#include "swarmnet/swarm/inband-exchange.h"

#include <stdexcept>
#include <string>

#include "swarmnet/control/wire/knowledge-message.h"
#include "swarmnet/core/node.h"
#include "swarmnet/core/simulation.h"
#include "swarmnet/routing/ipv4/ipv4.h"
#include "swarmnet/routing/udp/udp.h"

namespace swarmnet {

namespace {
constexpr size_t kMaxPayload = 1472;    // one unfragmented UDP datagram on 802.11
constexpr uint16_t kServerId = 0xffff;  // KnowledgeMessage sender id of the command center
}  // namespace

void InbandExchange::Attach(Simulation& sim, ExchangeHost& host, Time slot) {
  if (!(config_.window < slot)) {
    throw std::invalid_argument("InbandExchange: the window must be shorter than the slot");
  }
  sim_ = &sim;
  host_ = &host;
}

void InbandExchange::AddVehicle(uint32_t id, Node& node, NetDevice&) {
  if (id != sockets_.size()) throw std::logic_error("InbandExchange: vehicle ids out of step");
  // Every vehicle listens on the control port: Algorithm 2 for its
  // neighbours' broadcasts, both algorithms for the server's target updates.
  UdpSocket& socket = node.Get<Udp>().CreateSocket();
  if (!socket.Bind(config_.port)) {
    throw std::runtime_error("InbandExchange: UDP port " + std::to_string(config_.port) +
                             " taken on node " + std::to_string(node.Id()));
  }
  socket.SetRecvCallback(
      [this, id](Packet p, Ipv4Address, uint16_t) { OnMessage(id, p.Bytes().data(), p.Size()); });
  nodes_.push_back(&node);
  sockets_.push_back(&socket);
}

void InbandExchange::SetServer(Node& node, NetDevice&) {
  server_socket_ = &node.Get<Udp>().CreateSocket();
}

Time InbandExchange::ShareKnowledge() {
  for (uint32_t v = 0; v < sockets_.size(); ++v) {
    if (!host_->Alive(v)) continue;
    const Time at = NanoSeconds(static_cast<int64_t>(
        host_->Rng(v).Uniform(0, 0.5) * static_cast<double>(config_.window.NanoSeconds())));
    sim_->Schedule(at, [this, v] { Broadcast(v); });
  }
  return config_.window;
}

void InbandExchange::Broadcast(uint32_t v) {
  if (!host_->Alive(v)) return;
  wire::KnowledgeMessageRepr msg;
  msg.sender = v;
  msg.items = host_->Knowledge(v).Items();
  const size_t max_items = wire::KnowledgeMessageRepr::MaxItems(kMaxPayload);
  if (msg.items.size() > max_items) msg.items.resize(max_items);
  Packet p = sim_->NewPacket(msg.BufferLen());
  msg.Emit(p.MutableBytes());
  ++counters_.messages_sent;
  sockets_[v]->SendTo(std::move(p), Ipv4Address::Broadcast(), config_.port);
}

void InbandExchange::OnMessage(uint32_t v, const uint8_t* data, size_t len) {
  if (!host_->Alive(v)) return;
  auto msg = wire::KnowledgeMessageRepr::Parse(std::span<const uint8_t>(data, len));
  if (!msg) return;  // not ours, or damaged: ignored
  ++counters_.messages_received;
  host_->Learn(v, msg->items);
}

void InbandExchange::SendTargetUpdate(uint32_t vehicle, const Target& target, uint32_t version,
                                      Time issued) {
  if (server_socket_ == nullptr) return;
  wire::KnowledgeMessageRepr msg;
  msg.sender = kServerId;
  msg.items = {KnowledgeItem::Target(target.center, target.radius, version, issued)};
  Packet p = sim_->NewPacket(msg.BufferLen());
  msg.Emit(p.MutableBytes());
  server_socket_->SendTo(std::move(p), nodes_.at(vehicle)->Get<Ipv4>().Address(), config_.port);
}

}  // namespace swarmnet
