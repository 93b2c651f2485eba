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
  s.relays.count = 0;
  EXPECT_THROW(s.Validate(), std::invalid_argument);
  s.relays.mode = RelayMode::kNone;  // relay keys are not checked when off
  EXPECT_NO_THROW(s.Validate());
}

}  // namespace
}  // namespace swarmnet
