#include "swarmnet/swarm/ideal-exchange.h"

#include <stdexcept>

#include "swarmnet/control/wire/knowledge-message.h"
#include "swarmnet/swarm/frame-overhead.h"

namespace swarmnet {

IdealExchange::IdealExchange(IdealExchangeConfig config) : config_(config) {
  if (config_.link_budget == nullptr) {
    throw std::invalid_argument("IdealExchange: needs a link_budget");
  }
  if (config_.hops_per_slot < 1) {
    throw std::invalid_argument("IdealExchange: hops_per_slot must be >= 1");
  }
}

void IdealExchange::Attach(Simulation&, ExchangeHost& host, Time) { host_ = &host; }

void IdealExchange::AddVehicle(uint32_t id, Node&, NetDevice& device) {
  if (id != devices_.size()) throw std::logic_error("IdealExchange: vehicle ids out of step");
  devices_.push_back(&device);
}

void IdealExchange::SetServer(Node&, NetDevice& device) { server_ = &device; }

bool IdealExchange::Decodes(const NetDevice& from, const NetDevice& to, size_t frame_bytes) const {
  return config_.link_budget->FrameSuccessRate(from, to, static_cast<uint32_t>(frame_bytes)) >=
         config_.min_success;
}

Time IdealExchange::ShareKnowledge() {
  const size_t n = host_->VehicleCount();
  for (int hop = 0; hop < config_.hops_per_slot; ++hop) {
    // A snapshot first, so an item moves exactly one hop per round.
    std::vector<std::vector<KnowledgeItem>> items(n);
    for (uint32_t v = 0; v < n; ++v) {
      if (host_->Alive(v)) items[v] = host_->Knowledge(v).Items();
    }
    for (uint32_t from = 0; from < n; ++from) {
      if (!host_->Alive(from)) continue;
      const size_t bytes = KnowledgeFrameBytes(items[from].size());
      for (uint32_t to = 0; to < n; ++to) {
        if (!host_->Alive(to) || to == from || !Decodes(*devices_[from], *devices_[to], bytes)) {
          continue;
        }
        ++counters_.ideal_links;
        host_->Learn(to, items[from]);
      }
    }
  }
  return Time();
}

void IdealExchange::SendTargetUpdate(uint32_t vehicle, const Target& target, uint32_t version,
                                     Time issued) {
  if (server_ != nullptr && Decodes(*server_, *devices_.at(vehicle), KnowledgeFrameBytes(1))) {
    host_->LearnTarget(vehicle, target, version, issued);
  }
}

}  // namespace swarmnet
