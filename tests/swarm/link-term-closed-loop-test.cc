// The communication-aware term in the closed loop (issue #15): two vehicles
// with a flow between them are sent to targets 280 m apart. Without the term
// they drive out of radio range and the flow stops; with it (pairs =
// "flows") each is held where its predicted SNR to the other stays near
// threshold + margin, and the flow keeps delivering.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <vector>

#include "swarmnet/experiment/swarm-simulation.h"

namespace swarmnet {
namespace {

// Algorithm 1 (no knowledge exchange, so vehicle 0 never learns vehicle 1's
// new target) with a sensing range that covers the whole line: each vehicle
// knows the other's position only while within 200 m. Vehicle 1 alone is
// told of a new target at t = 1 s.
SwarmScenario Diverging(double link_weight) {
  SwarmScenario s;
  s.area = {{0, 0}, {300, 60}};
  s.vehicles = {{140, 30}, {150, 30}};
  s.server = {145, 40};
  s.target = {{10, 30}, 2};
  s.target_changes = {{1.0, {{290, 30}, 2}, {1}}};
  s.detection_range = 200;
  s.data_rate_mbps = 11;  // CCK: the flow dies near 190 m, the control rate reaches farther
  s.flows = {{1, 0, 1, 256, 20e3, 0.5, -1}};
  s.duration = 120;
  s.stop_when_done = false;
  s.weights.link = link_weight;
  s.terms.link = {.threshold_db = 10, .margin_db = 5};
  s.link_pairs = "flows";
  return s;
}

// Bytes delivered over the last 20 snapshots.
uint64_t LateBytes(const SwarmResult& r) {
  uint64_t bytes = 0;
  for (const auto& f : r.flow_snapshots) {
    if (f.t_start_s >= 100) bytes += f.rx_bytes;
  }
  return bytes;
}

double FinalSeparation(const SwarmResult& r) {
  Vec2 p[2];
  uint32_t last = 0;
  for (const auto& t : r.trajectories) last = std::max(last, t.snapshot);
  for (const auto& t : r.trajectories) {
    if (t.snapshot == last && t.node < 2) p[t.node] = {t.x, t.y};
  }
  return Distance(p[0], p[1]);
}

TEST(LinkTermClosedLoop, KeepsAFlowsEndpointsLinked) {
  SwarmScenario off = Diverging(0);
  off.Validate();
  const SwarmResult without = RunSwarmScenario(off);
  const SwarmResult with = RunSwarmScenario(Diverging(500));
  EXPECT_GT(FinalSeparation(without), 150);
  EXPECT_EQ(LateBytes(without), 0u);
  EXPECT_LT(FinalSeparation(with), 80);       // held near SNR = 15 dB, about 42 m
  EXPECT_GT(LateBytes(with), 20u * 256 * 5);  // most of 20 s x ~9.8 packets/s
}

// An explicit pair list naming the flow's endpoints keeps the same links as
// pairs = "flows": the same run, position for position; a list naming no
// pair of this flow does not hold them together.
TEST(LinkTermClosedLoop, ExplicitPairsKeepTheListedLinks) {
  SwarmScenario flows = Diverging(500);
  flows.duration = 60;
  SwarmScenario listed = flows;
  listed.link_pairs = std::vector<std::array<uint32_t, 2>>{{1, 0}};
  listed.Validate();
  const SwarmResult a = RunSwarmScenario(flows);
  const SwarmResult b = RunSwarmScenario(listed);
  ASSERT_EQ(a.trajectories.size(), b.trajectories.size());
  for (size_t i = 0; i < a.trajectories.size(); ++i) {
    EXPECT_EQ(a.trajectories[i].x, b.trajectories[i].x) << i;
    EXPECT_EQ(a.trajectories[i].y, b.trajectories[i].y) << i;
  }
  // Three vehicles, the list keeps only 1-2: vehicles 0 and 1 drift apart.
  SwarmScenario other = listed;
  other.vehicles.push_back({145, 25});
  other.link_pairs = std::vector<std::array<uint32_t, 2>>{{1, 2}};
  other.Validate();
  EXPECT_GT(FinalSeparation(RunSwarmScenario(other)), FinalSeparation(b) + 20);
}

}  // namespace
}  // namespace swarmnet
