#include "swarmnet/swarm/swarm-controller.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "swarmnet/core/net-device.h"
#include "swarmnet/core/node.h"
#include "swarmnet/mobility/controlled-mobility.h"

namespace swarmnet {

struct SwarmController::Agent {
  uint32_t id;
  Node* node;
  ControlledMobility* mobility;
  NetDevice* device;
  KnowledgeBase kb;
  GradientStepper stepper;
  RandomStream rng;
  bool alive = true;
  bool arrived = false;
  std::vector<uint32_t> link_partners;  // vehicle ids (the communication-aware term)
};

SwarmController::SwarmController(Simulation& sim, World& world, SwarmControllerConfig config,
                                 std::unique_ptr<KnowledgeExchange> exchange)
    : sim_(sim),
      world_(world),
      config_(std::move(config)),
      exchange_(std::move(exchange)),
      field_(config_.weights, config_.terms) {
  if (config_.algorithm != 1 && config_.algorithm != 2) {
    throw std::invalid_argument("SwarmController: algorithm must be 1 or 2, got " +
                                std::to_string(config_.algorithm));
  }
  if (!exchange_) throw std::invalid_argument("SwarmController: needs a knowledge exchange");
  exchange_->Attach(sim_, *this, config_.step.slot);
}

SwarmController::~SwarmController() = default;

uint32_t SwarmController::AddVehicle(Node& node, ControlledMobility& mobility, NetDevice& device) {
  const uint32_t id =
      world_.AddVehicle([m = &mobility](Time t) { return m->Position(t); }, sim_.Now());
  if (id != agents_.size()) throw std::logic_error("SwarmController: vehicle ids out of step");
  agents_.push_back(std::make_unique<Agent>(Agent{id,
                                                  &node,
                                                  &mobility,
                                                  &device,
                                                  KnowledgeBase(id, config_.knowledge),
                                                  GradientStepper(config_.step, config_.escape),
                                                  sim_.Stream("controller", id),
                                                  true,
                                                  false,
                                                  {}}));
  exchange_->AddVehicle(id, node, device);
  return id;
}

void SwarmController::SetServer(Node& node, NetDevice& device) {
  has_server_ = true;
  exchange_->SetServer(node, device);
}

void SwarmController::ScheduleTargetChange(Time at, Target target, std::vector<uint32_t> notify) {
  for (uint32_t v : notify) {
    if (v >= agents_.size()) {
      throw std::invalid_argument("SwarmController: target change notifies vehicle " +
                                  std::to_string(v) + ", which does not exist");
    }
  }
  sim_.ScheduleAt(at, [this, target, notify = std::move(notify)] {
    world_.SetTarget(target);
    pending_updates_.push_back(
        {target, world_.TargetVersion(), sim_.Now(), notify, exchange_->TargetUpdateRepeats()});
    ServerTick();
  });
}

void SwarmController::Start() {
  for (auto& a : agents_) {
    if (world_.TargetVersion() > 0) {
      a->kb.SetTarget(world_.GetTarget(), world_.TargetVersion(), sim_.Now());
    }
  }
  sim_.ScheduleNow([this] { OnSlot(); });
  if (config_.kill_check_interval > Time()) {
    sim_.Schedule(config_.kill_check_interval, [this] { KillTick(); });
  }
}

void SwarmController::KillTick() {
  if (done_) return;
  for (uint32_t id : world_.KillCheck(sim_.Now())) {
    if (agents_[id]->alive) Destroy(*agents_[id]);
  }
  const Time next = sim_.Now() + config_.kill_check_interval;
  if (next <= config_.time_limit) sim_.ScheduleAt(next, [this] { KillTick(); });
}

const KnowledgeBase& SwarmController::Knowledge(uint32_t v) const { return agents_.at(v)->kb; }
bool SwarmController::Alive(uint32_t v) const { return agents_.at(v)->alive; }
bool SwarmController::Arrived(uint32_t v) const { return agents_.at(v)->arrived; }

void SwarmController::Destroy(Agent& a) {
  a.alive = false;
  a.mobility->Stop(sim_.Now());
  a.device->SetLinkUp(false);
  destroyed(a.id);
}

void SwarmController::OnSlot() {
  const Time now = sim_.Now();
  slot_begin(slot_, now);
  for (uint32_t id : world_.KillCheck(now)) {
    if (agents_[id]->alive) Destroy(*agents_[id]);
  }
  bool any_alive = false, all_in = true;
  for (auto& a : agents_) {
    if (!a->alive) continue;
    any_alive = true;
    const bool in = world_.InsideTarget(a->mobility->Position(now));
    if (in && !a->arrived) {
      a->arrived = true;
      target_reached(a->id);
    }
    all_in = all_in && in;
  }
  if (config_.stop_when_done && (!any_alive || all_in)) {
    done_ = true;
    sim_.Stop();
    return;
  }
  ServerTick();
  // Sensing (Algorithm 1 line 5). Algorithm 1 forgets everything but the
  // target first: it acts on the current slot's observations only.
  for (auto& a : agents_) {
    if (!a->alive) continue;
    if (config_.algorithm == 1) {
      const KnowledgeItem* t = a->kb.Find(KnowledgeKind::kTarget, 0);
      std::optional<KnowledgeItem> keep;
      if (t != nullptr) keep = *t;
      a->kb = KnowledgeBase(a->id, config_.knowledge);
      if (keep) a->kb.Update(*keep);
    }
    a->kb.SetOwnPosition(a->mobility->Position(now), now);
    a->kb.ObserveSensed(world_.Sense(a->id, now), world_.Obstacles());
  }
  const Time wait = config_.algorithm == 2 ? exchange_->ShareKnowledge() : Time();
  if (wait > Time()) {
    sim_.Schedule(wait, [this] { Decide(); });
  } else {
    Decide();
  }
  ++slot_;
  const Time next = now + config_.step.slot;
  if (next <= config_.time_limit) sim_.ScheduleAt(next, [this] { OnSlot(); });
}

RandomStream& SwarmController::Rng(uint32_t v) { return agents_.at(v)->rng; }

void SwarmController::Learn(uint32_t v, std::span<const KnowledgeItem> items) {
  Agent& a = *agents_.at(v);
  const uint32_t before = a.kb.TargetVersion();
  for (const KnowledgeItem& it : items) {
    if (a.kb.Update(it)) {
      ++counters_.items_learned;
      knowledge_learned(a.id, it);
    }
  }
  if (a.kb.TargetVersion() > before) {
    target_updated(a.id, a.kb.TargetVersion());
    a.stepper.Reset();
  }
}

void SwarmController::SetLinkPredictor(const LinkQualityPredictor* predictor, bool all_neighbours) {
  link_predictor_ = predictor;
  link_all_neighbours_ = all_neighbours;
}

void SwarmController::SetLinkPartners(uint32_t vehicle, std::vector<uint32_t> partners) {
  Agent& a = *agents_.at(vehicle);
  std::erase(partners, vehicle);
  a.link_partners = std::move(partners);
}

void SwarmController::Decide() {
  const Time now = sim_.Now();
  FieldInputStorage storage;
  for (auto& a : agents_) {
    if (!a->alive) continue;
    a->kb.Expire(now);
    storage.Clear();
    a->kb.FillFieldInput(world_.Obstacles(), &storage);
    // The goal term pulls to the target's centre; the disc only decides
    // arrival. (rho to the disc itself would be zero inside it, and a
    // gradient step only approaches the boundary geometrically: a vehicle
    // would never be inside.)
    if (storage.target) storage.target = Target::Point(storage.target->center);
    const Vec2 p = a->mobility->Position(now);
    if (link_predictor_ != nullptr && config_.weights.link > 0) {
      storage.predictor = link_predictor_;
      if (link_all_neighbours_) {
        storage.link_partners = storage.neighbours;
      } else {
        for (uint32_t q : a->link_partners) {
          if (const KnowledgeItem* it = a->kb.Find(KnowledgeKind::kVehicle, q)) {
            storage.link_partners.push_back(it->position);
          }
        }
      }
    }
    if (link_predictor_ != nullptr && config_.weights.connectivity > 0) {
      // The known graph from where the vehicle stands now, fixed for the slot.
      storage.predictor = link_predictor_;
      storage.known_graph = config_.terms.connectivity.Neighbourhood(
          p, storage.neighbours, storage.obstacles, *link_predictor_);
    }
    const StepOutcome o = a->stepper.Step(p, field_, storage.View(), world_.Area(), a->rng);
    counters_.steps_shortened += o.shortened ? 1 : 0;
    counters_.escape_slots += o.escaping ? 1 : 0;
    const double speed =
        std::min(Distance(p, o.position) / config_.step.slot.Seconds(), config_.step.max_speed);
    a->mobility->SetWaypoint(now, o.position, speed);
    waypoint_chosen(a->id, o.position);
  }
}

void SwarmController::LearnTarget(uint32_t v, const Target& target, uint32_t version, Time issued) {
  Agent& a = *agents_.at(v);
  if (a.kb.TargetVersion() >= version) return;
  a.kb.SetTarget(target, version, issued);
  target_updated(a.id, version);
  a.stepper.Reset();
}

void SwarmController::ServerTick() {
  if (!has_server_) return;
  for (PendingUpdate& u : pending_updates_) {
    if (u.repeats_left <= 0) continue;
    --u.repeats_left;
    for (uint32_t v : u.notify) {
      Agent& a = *agents_[v];
      if (!a.alive || a.kb.TargetVersion() >= u.version) continue;
      exchange_->SendTargetUpdate(v, u.target, u.version, u.issued);
    }
  }
}

}  // namespace swarmnet
