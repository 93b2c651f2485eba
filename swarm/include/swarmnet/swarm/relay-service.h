// Aerial relays (AVs) and the command center that dispatches and recalls
// them (issue #15, paper Sec. V; docs/models/aerial-relays.md).
//
// The service runs on the simulation clock, one tick per control slot:
//
// - Ground vehicles (event mode): each evaluates a local criterion over the
//   last slot from what its own stack saw -- the unicast frames its device
//   finished (NetDevice::tx_status: acked or failed after the retry limit)
//   and the Route Requests its DSR originated. When it holds, the vehicle
//   sends a distress request (wire/relay-message.h) over UDP, routed by
//   DSR, to the center; it retransmits with exponential backoff until the
//   center's ack arrives, the criterion clears or max_retries is spent (the
//   request is then counted lost); while the criterion holds after an ack it
//   renews the request every renew_interval.
// - The center acks every request and keeps the time of the last one per
//   vehicle. In event mode AVs are placed (RelayPlanner) and dispatched only
//   while some request is younger than hold_time, and recalled to the
//   center when none is; in always mode they are placed from the start.
//   Placement uses the ground vehicles' positions, which the center is
//   assumed to track (see the page: the network decides *whether* relays fly,
//   not where the vehicles are).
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
#include "swarmnet/core/simulation.h"
#include "swarmnet/core/time.h"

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
  // First tick at one slot, then every slot.
  void Start();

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
  std::vector<Time> last_request_;  // per vehicle, at the center; negative: never
  std::vector<RelayEvent> events_;
  Counters counters_;
};

static_assert(CountersCovered<RelayService::Counters>(),
              "RelayService::Counters::kFields misses a member");

}  // namespace swarmnet
