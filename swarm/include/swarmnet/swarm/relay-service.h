// Aerial relays (AVs) and the command center that dispatches and recalls
// them (issue #15, paper Sec. V; docs/models/aerial-relays.md).
//
// The service runs on the simulation clock, one tick per control slot:
//
// - Ground vehicles (event mode): each evaluates the selected local criteria
//   (RelayCriterion) over the last slot from what its own stack saw -- the
//   unicast frames its device finished (NetDevice::tx_status: acked or
//   failed after the retry limit), the Route Requests its DSR originated --
//   and from what it knows (its knowledge base: the positions and obstacles
//   it sensed or received, judged by a LinkQualityPredictor): whether it is
//   a cut vertex or bridge end of its known neighbourhood's predicted link
//   graph, whether a flow it sources or sinks has a predicted link below its
//   SNR margin (relay-criteria.h). When one holds, the vehicle
//   sends a distress request (wire/relay-message.h) over UDP, routed by
//   DSR, to the center; it retransmits with exponential backoff until the
//   center's ack arrives, the criterion clears or max_retries is spent (the
//   request is then counted lost); while the criterion holds after an ack it
//   renews the request every renew_interval.
// - The center acks every request and keeps the time of the last one per
//   vehicle. In event mode AVs are placed (RelayPlanner) and dispatched only
//   while some request is younger than hold_time, and recalled to the
//   center when none is; in always mode they are placed from the start.
//   In event mode the center places from what reached it: the position each
//   request carries, for the vehicles whose last request is younger than
//   hold_time (their true positions are not used). In always mode nobody
//   asks, so the center is assumed to track the vehicles (their true
//   positions); see the page.
// - AVs: nodes with a ControlledMobility (fly straight to the target at
//   max_speed, hover there), starting at the center. Their radio and DSR are
//   the builder's (SwarmSimulation); this class only moves them.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "swarmnet/control/relay-planner.h"
#include "swarmnet/core/counter-fields.h"
#include "swarmnet/core/enum-names.h"
#include "swarmnet/core/event-id.h"
#include "swarmnet/core/geometry/vec2.h"
#include "swarmnet/core/ipv4-address.h"
#include "swarmnet/core/link-quality-predictor.h"
#include "swarmnet/core/simulation.h"
#include "swarmnet/core/time.h"
#include "swarmnet/core/traced-callback.h"

namespace swarmnet {

class ControlledMobility;
class NetDevice;
class Node;
class SwarmController;
class UdpSocket;

enum class RelayMode : uint8_t { kNone, kAlways, kEvent };
template <>
struct EnumNames<RelayMode> {
  static constexpr std::array<EnumName<RelayMode>, 3> kTable{
      {{RelayMode::kNone, "none"}, {RelayMode::kAlways, "always"}, {RelayMode::kEvent, "event"}}};
};

// The request criteria; criterion c sets reason bit 1 << c of the request
// (wire/relay-message.h: kRelayReasonLinkLoss .. kRelayReasonSnrMargin).
enum class RelayCriterion : uint8_t { kLoss, kDiscovery, kArticulation, kSnrMargin };
template <>
struct EnumNames<RelayCriterion> {
  static constexpr std::array<EnumName<RelayCriterion>, 4> kTable{
      {{RelayCriterion::kLoss, "loss"},
       {RelayCriterion::kDiscovery, "discovery"},
       {RelayCriterion::kArticulation, "articulation"},
       {RelayCriterion::kSnrMargin, "snr_margin"}}};
};

// A set of criteria, as the reason bits they set. The default is the two
// criteria swarmnet had first (loss, discovery), so scenarios written before
// the others existed run as they did.
constexpr uint16_t RelayCriterionBit(RelayCriterion c) {
  return static_cast<uint16_t>(1u << static_cast<unsigned>(c));
}
struct RelayCriteria {
  static constexpr uint16_t Bit(RelayCriterion c) { return RelayCriterionBit(c); }
  static constexpr uint16_t kDefault =
      RelayCriterionBit(RelayCriterion::kLoss) | RelayCriterionBit(RelayCriterion::kDiscovery);
  static constexpr uint16_t kAll = kDefault | RelayCriterionBit(RelayCriterion::kArticulation) |
                                   RelayCriterionBit(RelayCriterion::kSnrMargin);
  uint16_t bits = kDefault;
  constexpr bool Has(RelayCriterion c) const { return (bits & Bit(c)) != 0; }
  friend bool operator==(const RelayCriteria&, const RelayCriteria&) = default;
};

struct RelayServiceConfig {
  RelayMode mode = RelayMode::kEvent;  // kNone is not built
  RelayPlanConfig plan{};
  double max_speed = 5;  // m/s, AV top speed
  uint16_t port = 5100;  // UDP port of requests (center) and acks (vehicles)
  Time slot = Seconds(1);
  // Criterion over the last slot: at least one unicast frame failed and the
  // failed share of finished unicast frames is >= loss_threshold, or DSR
  // originated >= discovery_threshold Route Requests.
  double loss_threshold = 0.3;
  uint32_t discovery_threshold = 3;
  RelayCriteria criteria{};
  // Articulation and SNR margin (relay-criteria.h): a predicted link needs
  // link_snr_db both ways; a flow's link is failing when its predicted
  // margin above link_snr_db is below snr_margin_db.
  double link_snr_db = 10;
  double snr_margin_db = 3;
  Time retry_timeout = MilliSeconds(500);  // first retransmission; doubles each time
  uint32_t max_retries = 4;
  Time renew_interval = Seconds(5);
  Time hold_time = Seconds(10);
};

struct RelayEvent {
  double t_s;
  std::string kind;  // dispatch | recall | request | ack | lost
  uint32_t node;     // the AV (dispatch, recall) or the vehicle (request, ack, lost)
  double x, y;       // the AV's target / the vehicle's position
};

class RelayService : public SimObject {
 public:
  RelayService(Simulation& sim, const SwarmController& controller, RelayServiceConfig config,
               std::unique_ptr<RelayPlanner> planner);
  ~RelayService() override;

  // Ground vehicle `vehicle` (the controller's id): its node (Ipv4, Udp,
  // DSR installed), its mobility and device. In vehicle-id order.
  void AddVehicle(uint32_t vehicle, Node& node, const ControlledMobility& mobility,
                  NetDevice& device);
  void SetCenter(Node& node, Vec2 position);
  // An AV: its node, the mobility that flies it (start: the center) and its
  // device. A parked AV (at the center, not dispatched) has its radio off
  // (NetDevice::SetLinkUp(false)): it is switched on when the AV is
  // dispatched and off again when a recalled AV is back at the center.
  void AddRelay(Node& node, ControlledMobility& mobility, NetDevice& device);
  // The predictor the articulation and SNR-margin criteria judge links with
  // (not owned; must outlive the service). Required when config.criteria
  // has either; Start() throws otherwise.
  void SetLinkPredictor(const LinkQualityPredictor* predictor) { predictor_ = predictor; }
  // A flow between vehicles `src` and `dst`: each end knows its partner
  // (the SNR-margin criterion). Vehicles must have been added.
  void AddFlow(uint32_t src, uint32_t dst);
  // First tick at one slot, then every slot.
  void Start();

  // Fired at every placement: the vehicles the center planned for (ids,
  // ascending), the ground positions it gave the planner (one per id: in
  // event mode the position the vehicle's last received request carried),
  // and the plan.
  TracedCallback<const std::vector<uint32_t>&, const std::vector<Vec2>&, const RelayPlan&> planned;

  const std::vector<RelayEvent>& Events() const { return events_; }
  size_t RelayCount() const;
  uint32_t RelayNode(size_t i) const;
  double FlightDistanceM(size_t i) const;
  bool Deployed(size_t i) const;

  struct Counters {
    uint64_t requests_sent = 0;  // first transmissions of a request
    uint64_t request_retransmissions = 0;
    uint64_t requests_received = 0;  // at the center (retransmissions included)
    uint64_t acks_received = 0;      // by vehicles, for their current request
    uint64_t requests_lost = 0;      // given up after max_retries
    uint64_t requests_cleared = 0;   // criterion cleared before the ack came
    uint64_t dispatches = 0, recalls = 0;
    // Placements that fell short (RelayPlan::Complete() false): relays.count
    // AVs were too few, so the best placement of that many was flown.
    uint64_t plans_short = 0;
    static constexpr std::array<CounterField<Counters>, 9> kFields{{
        {"relay_requests_sent", &Counters::requests_sent},
        {"relay_request_retransmissions", &Counters::request_retransmissions},
        {"relay_requests_received", &Counters::requests_received},
        {"relay_acks_received", &Counters::acks_received},
        {"relay_requests_lost", &Counters::requests_lost},
        {"relay_requests_cleared", &Counters::requests_cleared},
        {"relay_dispatches", &Counters::dispatches},
        {"relay_recalls", &Counters::recalls},
        {"relay_plans_short", &Counters::plans_short},
    }};
  };
  const Counters& GetCounters() const { return counters_; }

 private:
  struct Vehicle;
  struct Relay;
  void Tick();
  void Evaluate(Vehicle& v);
  uint16_t KnowledgeReasons(const Vehicle& v) const;
  void SendRequest(Vehicle& v, bool retransmission);
  void OnRetryTimer(Vehicle& v);
  void OnCenterMessage(const uint8_t* data, size_t len);
  void OnVehicleMessage(Vehicle& v, const uint8_t* data, size_t len);
  void Place();

  Simulation& sim_;
  const SwarmController& controller_;
  RelayServiceConfig config_;
  std::unique_ptr<RelayPlanner> planner_;
  std::vector<std::unique_ptr<Vehicle>> vehicles_;
  std::vector<Relay> relays_;
  UdpSocket* center_socket_ = nullptr;
  Vec2 center_{};
  Ipv4Address center_address_{};
  const LinkQualityPredictor* predictor_ = nullptr;
  // Per vehicle, at the center: when its last request arrived (Time::Min():
  // never) and the position that request carried.
  std::vector<Time> last_request_;
  std::vector<Vec2> last_request_position_;
  std::vector<RelayEvent> events_;
  Counters counters_;
};

static_assert(CountersCovered<RelayService::Counters>(),
              "RelayService::Counters::kFields misses a member");

}  // namespace swarmnet
