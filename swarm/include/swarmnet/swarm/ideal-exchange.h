// The paper's separate control channel (Sec. III): each slot, every alive
// vehicle's knowledge reaches, instantaneously and without loss, every alive
// vehicle whose link from it would decode a control frame with probability
// >= min_success -- asked of a LinkBudget (the PHY's propagation chain and
// error model, no interference). `hops_per_slot` rounds per slot, each on a
// snapshot taken at its start, so an item moves one hop per round. Target
// updates go the same way from the server, every slot until delivered.
#pragma once

#include <vector>

#include "swarmnet/core/link-budget.h"
#include "swarmnet/swarm/knowledge-exchange.h"

namespace swarmnet {

struct IdealExchangeConfig {
  const LinkBudget* link_budget = nullptr;  // required; must outlive the exchange
  int hops_per_slot = 1;
  double min_success = 0.9;  // frame success probability that counts as a link
};

class IdealExchange final : public KnowledgeExchange {
 public:
  explicit IdealExchange(IdealExchangeConfig config);

  void Attach(Simulation& sim, ExchangeHost& host, Time slot) override;
  void AddVehicle(uint32_t id, Node& node, NetDevice& device) override;
  void SetServer(Node& node, NetDevice& device) override;
  Time ShareKnowledge() override;
  void SendTargetUpdate(uint32_t vehicle, const Target& target, uint32_t version,
                        Time issued) override;
  int TargetUpdateRepeats() const override { return 1 << 30; }

 private:
  bool Decodes(const NetDevice& from, const NetDevice& to, size_t frame_bytes) const;

  IdealExchangeConfig config_;
  ExchangeHost* host_ = nullptr;
  std::vector<NetDevice*> devices_;  // by vehicle id
  NetDevice* server_ = nullptr;
};

}  // namespace swarmnet
