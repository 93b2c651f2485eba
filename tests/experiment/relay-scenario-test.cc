// Aerial relays end to end (issue #15): Fig. 3's deep shadowing with
// relays.mode none / always / event, through SwarmSimulation.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "swarmnet/experiment/swarm-scenario.h"
#include "swarmnet/experiment/swarm-simulation.h"

namespace swarmnet {
namespace {

double Stat(const SwarmResult& r, uint32_t node, const std::string& layer,
            const std::string& name) {
  for (const auto& s : r.node_stats) {
    if (s.node == node && s.layer == layer && s.name == name) return s.value;
  }
  return -1;
}

size_t Count(const SwarmResult& r, const std::string& kind) {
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
  EXPECT_GE(Count(r, "dispatch"), 1u);
  EXPECT_EQ(r.relay_events.front().kind, "dispatch");
  EXPECT_EQ(r.relay_events.front().t_s, 0);
  EXPECT_EQ(Count(r, "request"), 0u);  // always-on: nobody asks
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
  EXPECT_EQ(Count(r, "ack"), Stat(r, n, "relay", "relay_acks_received"));
  EXPECT_EQ(static_cast<double>(Count(r, "request")),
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
  EXPECT_GE(Count(r, "recall"), 1u);
  EXPECT_EQ(Stat(r, n, "relay", "relay_dispatches"), static_cast<double>(Count(r, "dispatch")));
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
  EXPECT_EQ(static_cast<double>(Count(r, "lost")), lost);
  EXPECT_GE(retx, lost);  // each lost one was retransmitted once
  EXPECT_LE(retx, sent);
  EXPECT_EQ(Stat(r, n, "relay", "relay_requests_cleared"), 0);
  EXPECT_EQ(Stat(r, n, "relay", "relay_requests_received"), 0);
  EXPECT_EQ(Stat(r, n, "relay", "relay_acks_received"), 0);
  EXPECT_EQ(Count(r, "dispatch"), 0u);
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
  s.relays.count = 0;
  EXPECT_THROW(s.Validate(), std::invalid_argument);
  s.relays.mode = RelayMode::kNone;  // relay keys are not checked when off
  EXPECT_NO_THROW(s.Validate());
}

}  // namespace
}  // namespace swarmnet
