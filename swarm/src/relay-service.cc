#include "swarmnet/swarm/relay-service.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "swarmnet/control/knowledge.h"
#include "swarmnet/control/relay-criteria.h"
#include "swarmnet/control/wire/relay-message.h"
#include "swarmnet/core/net-device.h"
#include "swarmnet/core/node.h"
#include "swarmnet/mobility/controlled-mobility.h"
#include "swarmnet/routing/dsr/dsr-routing.h"
#include "swarmnet/routing/helper/dsr-helper.h"
#include "swarmnet/routing/ipv4/ipv4.h"
#include "swarmnet/routing/udp/udp.h"
#include "swarmnet/swarm/swarm-controller.h"

namespace swarmnet {

// A criterion's bit is its reason bit on the wire.
static_assert(RelayCriterionBit(RelayCriterion::kLoss) == wire::kRelayReasonLinkLoss);
static_assert(RelayCriterionBit(RelayCriterion::kDiscovery) == wire::kRelayReasonDiscovery);
static_assert(RelayCriterionBit(RelayCriterion::kArticulation) == wire::kRelayReasonArticulation);
static_assert(RelayCriterionBit(RelayCriterion::kSnrMargin) == wire::kRelayReasonSnrMargin);
static_assert(RelayCriteria::kAll == wire::kRelayReasonsKnown);

struct RelayService::Vehicle {
  uint32_t id = 0;
  Node* node = nullptr;
  const ControlledMobility* mobility = nullptr;
  UdpSocket* socket = nullptr;
  const DsrRouting* dsr = nullptr;
  // Unicast outcomes since the last tick (NetDevice::tx_status).
  uint64_t acked = 0, failed = 0;
  uint64_t requests_at_tick = 0;  // DSR requests_originated at the last tick
  uint32_t sequence = 0;          // of the current request (0: none yet)
  bool pending = false;           // current request not acked yet
  uint32_t retries = 0;
  uint16_t reasons = 0;  // of the current request
  Time last_ack = Time::Min();
  EventId retry;
  std::vector<uint32_t> partners;  // the other ends of its flows (ascending, once each)
};

struct RelayService::Relay {
  Node* node;
  ControlledMobility* mobility;
  NetDevice* device;
  bool deployed = false;
  Vec2 last{};  // position at the last tick, for the flight distance
  double flown_m = 0;
};

RelayService::RelayService(Simulation& sim, const SwarmController& controller,
                           RelayServiceConfig config, std::unique_ptr<RelayPlanner> planner)
    : sim_(sim), controller_(controller), config_(config), planner_(std::move(planner)) {
  if (config_.mode == RelayMode::kNone) {
    throw std::invalid_argument("RelayService: mode none builds no service");
  }
  if (planner_ == nullptr) throw std::invalid_argument("RelayService: a planner is required");
  if (!(config_.max_speed > 0)) throw std::invalid_argument("RelayService: max_speed must be > 0");
  if (!(config_.slot > Time()) || !(config_.retry_timeout > Time())) {
    throw std::invalid_argument("RelayService: slot and retry_timeout must be > 0");
  }
}

RelayService::~RelayService() = default;

void RelayService::AddVehicle(uint32_t id, Node& node, const ControlledMobility& mobility,
                              NetDevice& device) {
  if (id != vehicles_.size()) throw std::logic_error("RelayService: vehicle ids out of step");
  auto v = std::make_unique<Vehicle>();
  v->id = id;
  v->node = &node;
  v->mobility = &mobility;
  v->dsr = &DsrHelper::Get(node);
  v->socket = &node.Get<Udp>().CreateSocket();
  if (!v->socket->Bind(config_.port)) {
    throw std::runtime_error("RelayService: UDP port " + std::to_string(config_.port) +
                             " taken on node " + std::to_string(node.Id()));
  }
  Vehicle* raw = v.get();
  v->socket->SetRecvCallback([this, raw](Packet p, Ipv4Address, uint16_t) {
    OnVehicleMessage(*raw, p.Bytes().data(), p.Size());
  });
  device.tx_status.Connect([raw](Mac48Address, const Packet&, uint16_t, bool delivered) {
    ++(delivered ? raw->acked : raw->failed);
  });
  vehicles_.push_back(std::move(v));
  last_request_.push_back(Time::Min());
  last_request_position_.push_back({});
}

void RelayService::AddFlow(uint32_t src, uint32_t dst) {
  if (src >= vehicles_.size() || dst >= vehicles_.size() || src == dst) {
    throw std::invalid_argument("RelayService: flow " + std::to_string(src) + "->" +
                                std::to_string(dst) + " needs two distinct added vehicles");
  }
  for (auto [a, b] : {std::pair(src, dst), std::pair(dst, src)}) {
    std::vector<uint32_t>& p = vehicles_[a]->partners;
    const auto at = std::lower_bound(p.begin(), p.end(), b);
    if (at == p.end() || *at != b) p.insert(at, b);
  }
}

void RelayService::SetCenter(Node& node, Vec2 position) {
  center_ = position;
  center_address_ = node.Get<Ipv4>().Address();
  center_socket_ = &node.Get<Udp>().CreateSocket();
  if (!center_socket_->Bind(config_.port)) {
    throw std::runtime_error("RelayService: UDP port " + std::to_string(config_.port) +
                             " taken on the center");
  }
  center_socket_->SetRecvCallback(
      [this](Packet p, Ipv4Address, uint16_t) { OnCenterMessage(p.Bytes().data(), p.Size()); });
}

void RelayService::AddRelay(Node& node, ControlledMobility& mobility, NetDevice& device) {
  device.SetLinkUp(false);
  relays_.push_back(Relay{&node, &mobility, &device, false, mobility.Position(sim_.Now()), 0});
}

size_t RelayService::RelayCount() const { return relays_.size(); }
uint32_t RelayService::RelayNode(size_t i) const { return relays_.at(i).node->Id(); }
double RelayService::FlightDistanceM(size_t i) const {
  const Relay& r = relays_.at(i);
  return r.flown_m + Distance(r.last, r.mobility->Position(sim_.Now()));
}
bool RelayService::Deployed(size_t i) const { return relays_.at(i).deployed; }

void RelayService::Start() {
  if (center_socket_ == nullptr) throw std::logic_error("RelayService: no center");
  if (predictor_ == nullptr && (config_.criteria.Has(RelayCriterion::kArticulation) ||
                                config_.criteria.Has(RelayCriterion::kSnrMargin))) {
    throw std::logic_error(
        "RelayService: the articulation and snr_margin criteria need a link "
        "predictor (SetLinkPredictor)");
  }
  if (config_.mode == RelayMode::kAlways) Place();
  sim_.Schedule(config_.slot, [this] { Tick(); });
}

void RelayService::Tick() {
  const Time now = sim_.Now();
  for (Relay& r : relays_) {
    const Vec2 p = r.mobility->Position(now);
    r.flown_m += Distance(r.last, p);
    r.last = p;
    // A recalled AV lands at the center: radio off.
    if (!r.deployed && r.device->IsLinkUp() && !r.mobility->IsMoving(now)) {
      r.device->SetLinkUp(false);
    }
  }
  if (config_.mode == RelayMode::kEvent) {
    for (auto& v : vehicles_) Evaluate(*v);
  }
  Place();
  sim_.Schedule(config_.slot, [this] { Tick(); });
}

void RelayService::Evaluate(Vehicle& v) {
  const uint64_t requests = v.dsr->GetCounters().requests_originated;
  const uint64_t discoveries = requests - v.requests_at_tick;
  const uint64_t acked = v.acked, failed = v.failed;
  v.requests_at_tick = requests;
  v.acked = v.failed = 0;
  if (!controller_.Alive(v.id)) {
    if (v.pending) sim_.Cancel(v.retry);
    v.pending = false;
    return;
  }
  const RelayCriteria& c = config_.criteria;
  uint16_t reasons = 0;
  if (c.Has(RelayCriterion::kLoss) && failed > 0 &&
      static_cast<double>(failed) >= config_.loss_threshold * static_cast<double>(acked + failed)) {
    reasons |= wire::kRelayReasonLinkLoss;
  }
  if (c.Has(RelayCriterion::kDiscovery) && discoveries >= config_.discovery_threshold) {
    reasons |= wire::kRelayReasonDiscovery;
  }
  reasons |= KnowledgeReasons(v);
  const Time now = sim_.Now();
  if (reasons == 0) {
    if (v.pending) {
      sim_.Cancel(v.retry);
      v.pending = false;
      ++counters_.requests_cleared;
    }
    return;
  }
  if (v.pending) return;  // still retrying the current request
  if (v.sequence != 0 && v.last_ack != Time::Min() && now - v.last_ack < config_.renew_interval) {
    return;  // acked recently: renew later
  }
  ++v.sequence;
  v.retries = 0;
  v.pending = true;
  v.reasons = reasons;  // the reason bits travel with the request (and its retransmissions)
  SendRequest(v, false);
}

// The criteria judged from what the vehicle knows: its own position (its
// mobility: a vehicle knows where it is), the vehicles and obstacles in its
// knowledge base (sensed this slot, or received under Algorithm 2; expired
// items are gone), links predicted by the predictor.
uint16_t RelayService::KnowledgeReasons(const Vehicle& v) const {
  const RelayCriteria& c = config_.criteria;
  const bool articulation = c.Has(RelayCriterion::kArticulation);
  const bool margin = c.Has(RelayCriterion::kSnrMargin) && !v.partners.empty();
  if (!articulation && !margin) return 0;
  const Time now = sim_.Now();
  const KnowledgeBase& kb = controller_.Knowledge(v.id);
  const ObstacleSet& world_obstacles = controller_.GetWorld().Obstacles();
  std::vector<const Obstacle*> obstacles;
  std::vector<Vec2> neighbours;
  for (const KnowledgeItem& it : kb.Items()) {
    if (it.kind == KnowledgeKind::kObstacle) {
      if (it.subject < static_cast<uint32_t>(world_obstacles.size())) {
        obstacles.push_back(&world_obstacles[static_cast<int>(it.subject)]);
      }
    } else if (it.kind == KnowledgeKind::kVehicle && it.subject != v.id) {
      neighbours.push_back(it.position);
    }
  }
  const Vec2 self = v.mobility->Position(now);
  uint16_t reasons = 0;
  if (articulation &&
      IsCutOfKnownNeighbourhood(self, neighbours, obstacles, *predictor_, config_.link_snr_db)) {
    reasons |= wire::kRelayReasonArticulation;
  }
  if (margin) {
    // The link to each flow partner it knows the position of (one it knows
    // nothing of, or no longer, cannot be judged and is skipped).
    for (uint32_t q : v.partners) {
      const KnowledgeItem* it = kb.Find(KnowledgeKind::kVehicle, q);
      if (it == nullptr) continue;
      if (PredictedLinkMarginDb(self, it->position, obstacles, *predictor_, config_.link_snr_db) <
          config_.snr_margin_db) {
        reasons |= wire::kRelayReasonSnrMargin;
        break;
      }
    }
  }
  return reasons;
}

void RelayService::SendRequest(Vehicle& v, bool retransmission) {
  const Time now = sim_.Now();
  wire::RelayMessageRepr m;
  m.type = wire::RelayMessageType::kRequest;
  m.reasons = v.reasons;
  m.vehicle = v.id;
  m.sequence = v.sequence;
  m.position = v.mobility->Position(now);
  m.sent = now;
  Packet p = sim_.NewPacket(m.BufferLen());
  m.Emit(p.MutableBytes());
  ++(retransmission ? counters_.request_retransmissions : counters_.requests_sent);
  events_.push_back({now.Seconds(), "request", v.id, m.position.x, m.position.y});
  // A refusal (no route yet, queue full) is a loss like any other: the
  // retry timer covers it.
  (void)v.socket->SendTo(std::move(p), center_address_, config_.port);
  const Time backoff = NanoSeconds(config_.retry_timeout.NanoSeconds() << v.retries);
  Vehicle* raw = &v;
  v.retry = sim_.Schedule(backoff, [this, raw] { OnRetryTimer(*raw); });
}

void RelayService::OnRetryTimer(Vehicle& v) {
  if (!v.pending) return;
  if (v.retries >= config_.max_retries || !controller_.Alive(v.id)) {
    v.pending = false;
    ++counters_.requests_lost;
    const Vec2 p = v.mobility->Position(sim_.Now());
    events_.push_back({sim_.Now().Seconds(), "lost", v.id, p.x, p.y});
    return;
  }
  ++v.retries;
  SendRequest(v, true);
}

void RelayService::OnCenterMessage(const uint8_t* data, size_t len) {
  auto m = wire::RelayMessageRepr::Parse(std::span<const uint8_t>(data, len));
  if (!m || m->type != wire::RelayMessageType::kRequest || m->vehicle >= vehicles_.size()) return;
  ++counters_.requests_received;
  last_request_[m->vehicle] = sim_.Now();
  last_request_position_[m->vehicle] = m->position;
  wire::RelayMessageRepr ack = *m;
  ack.type = wire::RelayMessageType::kAck;
  Packet p = sim_.NewPacket(ack.BufferLen());
  ack.Emit(p.MutableBytes());
  (void)center_socket_->SendTo(std::move(p), vehicles_[m->vehicle]->node->Get<Ipv4>().Address(),
                               config_.port);
}

void RelayService::OnVehicleMessage(Vehicle& v, const uint8_t* data, size_t len) {
  auto m = wire::RelayMessageRepr::Parse(std::span<const uint8_t>(data, len));
  if (!m || m->type != wire::RelayMessageType::kAck || m->vehicle != v.id) return;
  if (!v.pending || m->sequence != v.sequence) return;  // a late ack of an older copy
  sim_.Cancel(v.retry);
  v.pending = false;
  v.last_ack = sim_.Now();
  ++counters_.acks_received;
  const Vec2 p = v.mobility->Position(sim_.Now());
  events_.push_back({sim_.Now().Seconds(), "ack", v.id, p.x, p.y});
}

void RelayService::Place() {
  const Time now = sim_.Now();
  bool needed = config_.mode == RelayMode::kAlways;
  for (const Time& t : last_request_) {
    if (t != Time::Min() && now - t < config_.hold_time) needed = true;
  }
  std::vector<Vec2> targets;
  if (needed) {
    std::vector<uint32_t> ids;
    std::vector<Vec2> ground;
    for (const auto& v : vehicles_) {
      if (config_.mode == RelayMode::kEvent) {
        // What reached the center: the vehicles that asked within hold_time,
        // where their last request said they were (alive or not: the center
        // cannot tell).
        const Time t = last_request_[v->id];
        if (t == Time::Min() || now - t >= config_.hold_time) continue;
        ids.push_back(v->id);
        ground.push_back(last_request_position_[v->id]);
      } else if (controller_.Alive(v->id)) {
        // always: nobody asks; the center is assumed to track the swarm.
        ids.push_back(v->id);
        ground.push_back(v->mobility->Position(now));
      }
    }
    RelayPlanConfig pc = config_.plan;
    pc.max_relays = relays_.size();
    RelayPlan plan = planner_->Plan(ground, center_, pc);
    if (!plan.Complete()) ++counters_.plans_short;
    planned(ids, ground, plan);
    targets = std::move(plan.relays);
  }
  for (size_t i = 0; i < relays_.size(); ++i) {
    Relay& r = relays_[i];
    if (i < targets.size()) {
      r.mobility->SetWaypoint(now, targets[i], config_.max_speed);
      if (!r.deployed) {
        r.deployed = true;
        r.device->SetLinkUp(true);
        ++counters_.dispatches;
        events_.push_back({now.Seconds(), "dispatch", r.node->Id(), targets[i].x, targets[i].y});
      }
    } else if (r.deployed) {
      r.deployed = false;
      r.mobility->SetWaypoint(now, center_, config_.max_speed);
      ++counters_.recalls;
      events_.push_back({now.Seconds(), "recall", r.node->Id(), center_.x, center_.y});
    }
  }
}

}  // namespace swarmnet
