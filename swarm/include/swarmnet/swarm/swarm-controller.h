// The paper's Algorithms 1 and 2 on the simulation clock: one slot every
// Δt, for every alive vehicle,
//
//   1. threats closer than R_e destroy vehicles (motion stops, radio off);
//      checked at every slot start and every kill_check_interval between;
//   2. the loop ends when no vehicle is alive or all alive ones are inside
//      the target (or at the time limit);
//   3. each vehicle senses what lies within R_d (Algorithm 1 line 5);
//   4. Algorithm 2 only: it exchanges its knowledge with the vehicles it has
//      a working link to, and merges by freshness (Algorithm 2 lines 5-8),
//      through the controller's KnowledgeExchange (knowledge-exchange.h:
//      IdealExchange, the paper's separate control channel, or
//      InbandExchange, real UDP broadcasts through the node's stack);
//   5. it takes a bounded gradient step on J over what it knows (line 6; the
//      goal term measures to the target's centre, the disc decides arrival) and
//      drives to that waypoint during the slot (line 7). The decision waits
//      until the exchange says the knowledge is in (the in-band window).
//
// Algorithm 1 keeps no memory between slots: each slot the vehicle knows its
// target and what it senses now. Algorithm 2 keeps its knowledge base; stale
// vehicle and threat items expire (KnowledgeConfig).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "swarmnet/control/gradient-step.h"
#include "swarmnet/control/knowledge.h"
#include "swarmnet/control/potential-field.h"
#include "swarmnet/control/world.h"
#include "swarmnet/core/counter-fields.h"
#include "swarmnet/core/link-quality-predictor.h"
#include "swarmnet/core/random.h"
#include "swarmnet/core/simulation.h"
#include "swarmnet/core/traced-callback.h"
#include "swarmnet/swarm/knowledge-exchange.h"

namespace swarmnet {

class ControlledMobility;
class NetDevice;
class Node;

struct SwarmControllerConfig {
  int algorithm = 1;  // 1 or 2
  PotentialWeights weights{};
  PotentialTerms terms{};
  StepConfig step{};  // step.slot is Δt
  EscapeConfig escape{};
  KnowledgeConfig knowledge{};
  bool stop_when_done = true;
  Time time_limit = Seconds(60);
  // The kill rule is checked at every slot start (Algorithm 1 line 10) and
  // also this often in between, so a threat that passes within R_e during a
  // slot is not missed (0: slot starts only, as the paper's algorithm reads).
  Time kill_check_interval = MilliSeconds(100);
};

class SwarmController : public SimObject, private ExchangeHost {
 public:
  SwarmController(Simulation& sim, World& world, SwarmControllerConfig config,
                  std::unique_ptr<KnowledgeExchange> exchange);
  ~SwarmController() override;

  // A vehicle: its node (with Ipv4/Udp installed for the in-band exchange),
  // its controller-driven mobility and its network device. Registers it with
  // the world; returns its id.
  uint32_t AddVehicle(Node& node, ControlledMobility& mobility, NetDevice& device);
  // The command center (paper Sec. II): a node that sends target updates.
  void SetServer(Node& node, NetDevice& device);
  // At `at` the target becomes `target` (world truth), and the server tells
  // the vehicles in `notify` it can reach, through the exchange (ideal: over
  // a decodable link, every slot until the vehicle knows it; in band: UDP
  // unicast routed by the stack, for 5 slots).
  void ScheduleTargetChange(Time at, Target target, std::vector<uint32_t> notify);
  // Every vehicle starts knowing the world's current target.
  void Start();

  // The communication-aware term (weights.link > 0; control/link-term.h):
  // the predictor (not owned; must outlive the controller; nullptr: the term
  // is off) and, per vehicle, the vehicles whose links it should keep. Each
  // slot a vehicle uses the positions it knows of those partners (a partner
  // it knows nothing of, or no longer, is skipped) and the obstacles it
  // knows. `all_neighbours`: every vehicle it knows is a partner instead.
  // The connectivity term (weights.connectivity > 0; control/connectivity-
  // term.h) uses the same predictor: each slot a vehicle builds its known
  // graph from its own position, the vehicle positions it knows and the
  // obstacles it knows (ConnectivityTerm::Neighbourhood).
  void SetLinkPredictor(const LinkQualityPredictor* predictor, bool all_neighbours = false);
  void SetLinkPartners(uint32_t vehicle, std::vector<uint32_t> partners);

  bool Done() const { return done_; }
  uint32_t Slot() const { return slot_; }
  const KnowledgeBase& Knowledge(uint32_t vehicle) const override;
  bool Alive(uint32_t vehicle) const override;
  bool Arrived(uint32_t vehicle) const;
  size_t VehicleCount() const override { return agents_.size(); }
  const World& GetWorld() const { return world_; }
  const KnowledgeExchange& Exchange() const { return *exchange_; }

  // --- trace sources ---
  TracedCallback<uint32_t, Time> slot_begin;                         // (slot index, time)
  TracedCallback<uint32_t, Vec2> waypoint_chosen;                    // (vehicle, p*)
  TracedCallback<uint32_t, const KnowledgeItem&> knowledge_learned;  // merged from others
  TracedCallback<uint32_t> destroyed;
  TracedCallback<uint32_t> target_reached;
  TracedCallback<uint32_t, uint32_t> target_updated;  // (vehicle, version) it learnt

  struct Counters {
    uint64_t items_learned = 0;    // items stored from others (either exchange)
    uint64_t steps_shortened = 0;  // gradient steps the obstacle guard shortened
    uint64_t escape_slots = 0;     // slots spent in the annealing escape
    static constexpr std::array<CounterField<Counters>, 3> kFields{
        {{"items_learned", &Counters::items_learned},
         {"steps_shortened", &Counters::steps_shortened},
         {"escape_slots", &Counters::escape_slots}}};
  };
  const Counters& GetCounters() const { return counters_; }

 private:
  struct Agent;
  void OnSlot();
  void Destroy(Agent& a);
  void Decide();
  void ServerTick();
  void KillTick();
  // ExchangeHost
  RandomStream& Rng(uint32_t vehicle) override;
  void Learn(uint32_t vehicle, std::span<const KnowledgeItem> items) override;
  void LearnTarget(uint32_t vehicle, const Target& target, uint32_t version, Time issued) override;

  Simulation& sim_;
  World& world_;
  SwarmControllerConfig config_;
  std::unique_ptr<KnowledgeExchange> exchange_;
  PotentialField field_;
  const LinkQualityPredictor* link_predictor_ = nullptr;
  bool link_all_neighbours_ = false;
  std::vector<std::unique_ptr<Agent>> agents_;
  bool has_server_ = false;
  struct PendingUpdate {
    Target target;
    uint32_t version;
    Time issued;
    std::vector<uint32_t> notify;
    int repeats_left;
  };
  std::vector<PendingUpdate> pending_updates_;
  uint32_t slot_ = 0;
  bool done_ = false;
  Counters counters_;
};

}  // namespace swarmnet
