// Aerial relays end to end (issue #15): Fig. 3's deep shadowing with
// relays.mode none / always / event, through SwarmSimulation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "swarmnet/experiment/swarm-scenario.h"
#include "swarmnet/experiment/swarm-simulation.h"
#include "swarmnet/swarm/swarm-controller.h"

namespace swarmnet {
namespace {

double Stat(const SwarmResult& r, uint32_t node, const std::string& layer,
            const std::string& name) {
  for (const auto& s : r.node_stats) {
    if (s.node == node && s.layer == layer && s.name == name) return s.value;
  }
  return -1;
}

size_t CountEvents(const SwarmResult& r, const std::string& kind) {
  return static_cast<size_t>(std::count_if(r.relay_events.begin(), r.relay_events.end(),
                                           [&](const RelayEvent& e) { return e.kind == kind; }));
}

SwarmScenario Fig3(RelayMode mode) {
  SwarmScenario s = PaperScenario(3);
  s.relays.mode = mode;
  s.duration = 40;
  return s;
}

TEST(RelayScenario, NoneBuildsNoRelay) {
  const SwarmResult r = RunSwarmScenario(Fig3(RelayMode::kNone));
  EXPECT_TRUE(r.relay_events.empty());
  EXPECT_TRUE(r.relay_nodes.empty());
  const uint32_t n = 4;
  for (const auto& s : r.node_stats) EXPECT_LE(s.node, n);
  EXPECT_EQ(Stat(r, n, "relay", "relay_requests_sent"), -1);
}

TEST(RelayScenario, AlwaysDispatchesAtTheStartAndRoutesThroughAnAv) {
  const SwarmScenario sc = Fig3(RelayMode::kAlways);
  const SwarmResult r = RunSwarmScenario(sc);
  ASSERT_EQ(r.relay_nodes.size(), sc.relays.count);
  EXPECT_GE(CountEvents(r, "dispatch"), 1u);
  EXPECT_EQ(r.relay_events.front().kind, "dispatch");
  EXPECT_EQ(r.relay_events.front().t_s, 0);
  EXPECT_EQ(CountEvents(r, "request"), 0u);  // always-on: nobody asks
  double forwarded = 0, flown = 0;
  for (const auto& a : r.relay_nodes) {
    EXPECT_EQ(a.node, 5 + (&a - r.relay_nodes.data()));
    EXPECT_EQ(a.altitude_m, sc.relays.altitude);
    forwarded += Stat(r, a.node, "dsr", "data_forwarded");
    flown += a.flight_distance_m;
  }
  EXPECT_GT(forwarded, 0);  // DSR routes through the AVs
  EXPECT_GT(flown, 0);
  // AV trajectories sit beside the vehicles'.
  EXPECT_TRUE(std::any_of(r.trajectories.begin(), r.trajectories.end(),
                          [](const auto& p) { return p.node == 5; }));
}

TEST(RelayScenario, EventSendsRequestsThenDispatchesAndRecalls) {
  SwarmScenario sc = Fig3(RelayMode::kEvent);
  sc.relays.hold_time = 4;
  const SwarmResult r = RunSwarmScenario(sc);
  const uint32_t n = 4;
  const double sent = Stat(r, n, "relay", "relay_requests_sent");
  EXPECT_GT(sent, 0);
  EXPECT_GT(Stat(r, n, "relay", "relay_requests_received"), 0);
  EXPECT_GT(Stat(r, n, "relay", "relay_acks_received"), 0);
  EXPECT_EQ(CountEvents(r, "ack"), Stat(r, n, "relay", "relay_acks_received"));
  EXPECT_EQ(static_cast<double>(CountEvents(r, "request")),
            sent + Stat(r, n, "relay", "relay_request_retransmissions"));
  // No AV flies before the first request.
  const auto first_request = std::find_if(r.relay_events.begin(), r.relay_events.end(),
                                          [](const RelayEvent& e) { return e.kind == "request"; });
  const auto first_dispatch =
      std::find_if(r.relay_events.begin(), r.relay_events.end(),
                   [](const RelayEvent& e) { return e.kind == "dispatch"; });
  ASSERT_NE(first_dispatch, r.relay_events.end());
  EXPECT_LT(first_request, first_dispatch);
  EXPECT_GT(first_dispatch->t_s, first_request->t_s);
  EXPECT_GE(CountEvents(r, "recall"), 1u);
  EXPECT_EQ(Stat(r, n, "relay", "relay_dispatches"),
            static_cast<double>(CountEvents(r, "dispatch")));
}

// The request travels over the failing network: with every link of the
// center blacked out no request arrives, each is retransmitted
// max_retries times and then counted lost, and no AV flies.
TEST(RelayScenario, UnansweredRequestsAreRetriedThenCountedLost) {
  SwarmScenario sc = Fig3(RelayMode::kEvent);
  FaultSpec blackout;
  blackout.kind = FaultKind::kBlackout;
  blackout.node = 4;  // the center
  sc.faults.push_back(blackout);
  // One retransmission after 0.25 s, lost 0.5 s later: decided within the
  // slot, before the criterion is evaluated again.
  sc.relays.max_retries = 1;
  sc.relays.retry_timeout = 0.25;
  const SwarmResult r = RunSwarmScenario(sc);
  const uint32_t n = 4;
  const double sent = Stat(r, n, "relay", "relay_requests_sent");
  const double lost = Stat(r, n, "relay", "relay_requests_lost");
  const double retx = Stat(r, n, "relay", "relay_request_retransmissions");
  EXPECT_GT(lost, 0);
  // Every request is lost, but one per vehicle may still be pending at the
  // end (or dropped with its destroyed vehicle).
  EXPECT_LE(lost, sent);
  EXPECT_LE(sent - lost, n);
  EXPECT_EQ(static_cast<double>(CountEvents(r, "lost")), lost);
  EXPECT_GE(retx, lost);  // each lost one was retransmitted once
  EXPECT_LE(retx, sent);
  EXPECT_EQ(Stat(r, n, "relay", "relay_requests_cleared"), 0);
  EXPECT_EQ(Stat(r, n, "relay", "relay_requests_received"), 0);
  EXPECT_EQ(Stat(r, n, "relay", "relay_acks_received"), 0);
  EXPECT_EQ(CountEvents(r, "dispatch"), 0u);
  for (const auto& a : r.relay_nodes) EXPECT_EQ(a.flight_distance_m, 0);
}

// relays.planner on the 16-vehicle swarm world (four groups of four, 40 m
// apart; r1 = 15, r2 = 30, at most 8 AVs): the annealing default places
// all AVs it needs at t = 0 within the budget, the greedy chain-cover
// needs more than 8 and says so in relay_plans_short; a run repeats.
SwarmScenario SwarmWithRelays(RelayPlannerKind planner) {
  SwarmScenario s = SwarmWorldScenario(16);
  s.relays.mode = RelayMode::kAlways;
  s.relays.count = 8;
  s.relays.r1 = 15;
  s.relays.r2 = 30;
  s.relays.planner = planner;
  s.duration = 10;
  return s;
}

TEST(RelayScenario, AnnealingUsesFewerAvsThanChainCoverAndRepeats) {
  auto dispatched_at_start = [](const SwarmResult& r) {
    return std::count_if(r.relay_events.begin(), r.relay_events.end(),
                         [](const RelayEvent& e) { return e.kind == "dispatch" && e.t_s == 0; });
  };
  ASSERT_EQ(SwarmScenario{}.relays.planner, RelayPlannerKind::kAnnealing);  // the default
  const SwarmScenario sc = SwarmWithRelays(RelayPlannerKind::kAnnealing);
  const uint32_t server = static_cast<uint32_t>(sc.vehicles.size());
  const SwarmResult da = RunSwarmScenario(sc);
  const SwarmResult again = RunSwarmScenario(sc);
  const SwarmResult cc = RunSwarmScenario(SwarmWithRelays(RelayPlannerKind::kChainCover));
  EXPECT_GE(dispatched_at_start(da), 1);
  EXPECT_LT(dispatched_at_start(da), dispatched_at_start(cc));
  EXPECT_EQ(dispatched_at_start(cc), 8);
  EXPECT_EQ(Stat(da, server, "relay", "relay_plans_short"), 0);
  EXPECT_GT(Stat(cc, server, "relay", "relay_plans_short"), 0);
  ASSERT_EQ(da.relay_events.size(), again.relay_events.size());
  for (size_t i = 0; i < da.relay_events.size(); ++i) {
    EXPECT_EQ(da.relay_events[i].t_s, again.relay_events[i].t_s);
    EXPECT_EQ(da.relay_events[i].x, again.relay_events[i].x);
    EXPECT_EQ(da.relay_events[i].y, again.relay_events[i].y);
  }
}

// Each criterion alone (relays.criteria) sends requests in Fig. 3 and gets
// AVs dispatched: with one criterion selected, every request carries only
// its bit, so a request sent is that criterion firing.
SwarmScenario Fig3With(RelayCriterion c) {
  SwarmScenario sc = Fig3(RelayMode::kEvent);
  sc.relays.criteria.bits = RelayCriteria::Bit(c);
  return sc;
}

void ExpectRequestsAndDispatch(const SwarmResult& r) {
  const uint32_t n = 4;
  EXPECT_GT(Stat(r, n, "relay", "relay_requests_sent"), 0);
  EXPECT_GT(Stat(r, n, "relay", "relay_requests_received"), 0);
  EXPECT_GE(Stat(r, n, "relay", "relay_dispatches"), 1);
  EXPECT_GE(CountEvents(r, "dispatch"), 1u);
}

TEST(RelayScenario, LossCriterionAloneRequestsAndDispatches) {
  ExpectRequestsAndDispatch(RunSwarmScenario(Fig3With(RelayCriterion::kLoss)));
}

TEST(RelayScenario, DiscoveryCriterionAloneRequestsAndDispatches) {
  ExpectRequestsAndDispatch(RunSwarmScenario(Fig3With(RelayCriterion::kDiscovery)));
}

TEST(RelayScenario, ArticulationCriterionAloneRequestsAndDispatches) {
  ExpectRequestsAndDispatch(RunSwarmScenario(Fig3With(RelayCriterion::kArticulation)));
}

// snr_margin judges a flow's partner from its known position. Under
// Algorithm 1 a Fig. 3 vehicle knows only what it senses (R_d = 3 m), so it
// needs Algorithm 2's in-band exchange to know its partner at all.
TEST(RelayScenario, SnrMarginCriterionAloneRequestsAndDispatches) {
  SwarmScenario sc = Fig3With(RelayCriterion::kSnrMargin);
  sc.algorithm = 2;
  sc.exchange = ExchangeMode::kInband;
  ExpectRequestsAndDispatch(RunSwarmScenario(sc));
}

// The default is the first two criteria. A link threshold no predicted
// link reaches leaves articulation silent: with no predicted link there is
// nothing to cut.
TEST(RelayScenario, CriteriaThresholdsDecide) {
  EXPECT_EQ(SwarmScenario{}.relays.criteria.bits, RelayCriteria::kDefault);
  SwarmScenario sc = Fig3With(RelayCriterion::kArticulation);
  sc.relays.link_snr_db = 500;
  const SwarmResult silent = RunSwarmScenario(sc);
  EXPECT_EQ(Stat(silent, 4, "relay", "relay_requests_sent"), 0);
  EXPECT_EQ(CountEvents(silent, "dispatch"), 0u);
}

// In event mode the center plans from what reached it: the position the
// vehicles' last received requests carried, not where they are now.
TEST(RelayScenario, EventPlansFromRequestCarriedPositions) {
  const SwarmScenario sc = Fig3(RelayMode::kEvent);
  SwarmSimulation sim(sc);
  ASSERT_NE(sim.Relays(), nullptr);
  struct Placement {
    double t_s;
    std::vector<uint32_t> ids;
    std::vector<Vec2> planned, truth;
  };
  std::vector<Placement> placements;
  sim.Relays()->planned.Connect(
      [&](const std::vector<uint32_t>& ids, const std::vector<Vec2>& ground, const RelayPlan&) {
        Placement p{sim.Sim().Now().Seconds(), ids, ground, {}};
        for (uint32_t v : ids) {
          p.truth.push_back(sim.Controller().GetWorld().VehiclePosition(v, sim.Sim().Now()));
        }
        placements.push_back(std::move(p));
      });
  const SwarmResult r = sim.Run();
  ASSERT_FALSE(placements.empty());
  size_t differs = 0, checked = 0;
  for (const Placement& p : placements) {
    ASSERT_EQ(p.ids.size(), p.planned.size());
    for (size_t i = 0; i < p.ids.size(); ++i) {
      // Some copy this vehicle sent before carried it (to the millimetre of
      // the wire format). It may be older than hold_time: hold_time counts
      // from the arrival, and DSR may have buffered the copy for a while.
      const bool carried =
          std::any_of(r.relay_events.begin(), r.relay_events.end(), [&](const RelayEvent& e) {
            return e.kind == "request" && e.node == p.ids[i] && e.t_s <= p.t_s &&
                   std::abs(e.x - p.planned[i].x) < 1e-3 && std::abs(e.y - p.planned[i].y) < 1e-3;
          });
      EXPECT_TRUE(carried) << "vehicle " << p.ids[i] << " at t = " << p.t_s << ": planned at "
                           << p.planned[i].x << ", " << p.planned[i].y;
      ++checked;
      if (Distance(p.planned[i], p.truth[i]) > 0.05) ++differs;
    }
  }
  EXPECT_GT(checked, 0u);
  // The vehicles move on after they ask: the plan follows the request, not
  // the truth.
  EXPECT_GT(differs, 0u);
}

// always mode: nobody asks, the center tracks every living vehicle.
TEST(RelayScenario, AlwaysPlansFromTheTruePositions) {
  const SwarmScenario sc = Fig3(RelayMode::kAlways);
  SwarmSimulation sim(sc);
  size_t placements = 0;
  sim.Relays()->planned.Connect(
      [&](const std::vector<uint32_t>& ids, const std::vector<Vec2>& ground, const RelayPlan&) {
        ++placements;
        for (size_t i = 0; i < ids.size(); ++i) {
          const Vec2 truth = sim.Controller().GetWorld().VehiclePosition(ids[i], sim.Sim().Now());
          EXPECT_EQ(ground[i].x, truth.x);
          EXPECT_EQ(ground[i].y, truth.y);
        }
      });
  sim.Run();
  EXPECT_GT(placements, 0u);
}

TEST(RelayScenario, ValidateNamesTheKey) {
  SwarmScenario s = Fig3(RelayMode::kEvent);
  s.relays.altitude = 0;
  EXPECT_THROW(
      {
        try {
          s.Validate();
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("relays.altitude"), std::string::npos);
          throw;
        }
      },
      std::invalid_argument);
  s = Fig3(RelayMode::kEvent);
  s.relays.r_ground = -1;
  EXPECT_THROW(
      {
        try {
          s.Validate();
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("relays.r_ground"), std::string::npos);
          throw;
        }
      },
      std::invalid_argument);
  s = Fig3(RelayMode::kEvent);
  s.relays.criteria.bits = 0;
  EXPECT_THROW(
      {
        try {
          s.Validate();
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("relays.criteria"), std::string::npos);
          throw;
        }
      },
      std::invalid_argument);
  s = Fig3(RelayMode::kEvent);
  s.relays.snr_margin_db = -1;
  EXPECT_THROW(s.Validate(), std::invalid_argument);
  s = Fig3(RelayMode::kEvent);
  s.relays.count = 0;
  EXPECT_THROW(s.Validate(), std::invalid_argument);
  s.relays.mode = RelayMode::kNone;  // relay keys are not checked when off
  EXPECT_NO_THROW(s.Validate());
}

}  // namespace
}  // namespace swarmnet
