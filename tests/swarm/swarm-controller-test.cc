// The closed loop (swarm-controller.h, swarm-simulation.h): Algorithms 1 and 2 on
// the simulation clock, over the real radio stack.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "swarmnet/core/geometry/obstacle.h"
#include "swarmnet/core/mobility-model.h"
#include "swarmnet/core/node-container.h"
#include "swarmnet/experiment/swarm-simulation.h"
#include "swarmnet/mobility/controlled-mobility.h"
#include "swarmnet/mobility/mobility-helper.h"
#include "swarmnet/swarm/swarm-controller.h"
#include "swarmnet/wifi/device/wifi-net-device.h"
#include "swarmnet/wifi/helper/wifi-helper.h"

namespace swarmnet {
namespace {

// One vehicle, no obstacles, threats or traffic.
SwarmScenario Lone(Vec2 start, Vec2 target) {
  SwarmScenario s;
  s.vehicles = {start};
  s.target = {target, 0.5};
  s.server = start;
  s.duration = 100;
  return s;
}

TEST(SwarmController, LoneVehicleReachesTargetInFreeSpace) {
  const Vec2 start{2, 2}, target{30, 30};
  SwarmResult r = RunSwarmScenario(Lone(start, target));
  ASSERT_EQ(r.vehicle_events.size(), 1u);
  EXPECT_EQ(r.vehicle_events[0].kind, "reached_target");
  // At most v_max per 1 s slot, and nothing in the way: close to the
  // straight-line time (distance - disc radius) / v_max, plus the slow
  // final approach of the quadratic goal term.
  const double straight = (Distance(start, target) - 0.5) / 1.0;
  EXPECT_GE(r.vehicle_events[0].t_s, std::floor(straight));
  EXPECT_LE(r.vehicle_events[0].t_s, straight + 6);
  EXPECT_EQ(r.vehicles_arrived, 1u);
  EXPECT_LT(r.sim_time_s, 100);  // the loop ended when the mission was over
}

TEST(SwarmController, VehicleNeverEntersAnObstacleAndGetsAround) {
  SwarmScenario s = Lone({2, 20}, {38, 20});
  s.obstacles = {{{20, 20.3}, 4, {}}};  // squarely in the way
  s.escape.enabled = true;
  s.duration = 200;
  SwarmResult r = RunSwarmScenario(s);
  const Obstacle o = Obstacle::Circle({20, 20.3}, 4);
  ASSERT_GT(r.trajectories.size(), 10u);
  for (size_t i = 0; i < r.trajectories.size(); ++i) {
    const Vec2 p{r.trajectories[i].x, r.trajectories[i].y};
    EXPECT_FALSE(o.Contains(p)) << "slot " << i;
    if (i > 0) {
      // Between slots the vehicle drives straight to its waypoint.
      const Vec2 q{r.trajectories[i - 1].x, r.trajectories[i - 1].y};
      EXPECT_FALSE(o.Intersects(Segment{q, p})) << "slot " << i;
    }
  }
  EXPECT_EQ(r.vehicles_arrived, 1u);
}

TEST(SwarmController, ThreatWithinKillRadiusDestroysTheVehicle) {
  // Vehicle 0 drives through a threat; vehicle 1 passes 4.8 m from it and
  // lives. CBR flows both ways keep the radios busy, so the dead vehicle's
  // radio would have frames to send and to receive if it were still on.
  SwarmScenario s = Lone({2, 20}, {38, 20});
  s.vehicles.push_back({2, 30});
  s.weights.threat = 0;  // the vehicles ignore threats: vehicle 0 drives through one
  s.threats = {{{20, 20}, 0.01, 0, 0, 0, 0, 0}};
  s.flows = {{1, 1, 0, 256, 20e3, 0.5, -1}, {2, 0, 1, 256, 20e3, 0.5, -1}};
  SwarmSimulation sim(s);
  auto& dev = dynamic_cast<WifiNetDevice&>(sim.Sim().GetNode(0).GetDevice(0));
  bool killed = false;
  WifiPhy::Counters at_kill{};
  sim.Controller().destroyed.Connect([&](uint32_t v) {
    ASSERT_EQ(v, 0u);
    killed = true;
    at_kill = dev.Phy().GetCounters();
    // Destroy switches the radio off before it fires.
    EXPECT_FALSE(dev.IsLinkUp());
    EXPECT_EQ(dev.Phy().State(), WifiPhyState::kOff);
  });
  size_t tx_after = 0, rx_after = 0;
  dev.Phy().tx_begin.Connect([&](const Packet&, const WifiTxVector&) { tx_after += killed; });
  dev.Phy().rx_begin.Connect([&](const Packet&, const RxInfo&) { rx_after += killed; });
  SwarmResult r = sim.Run();
  ASSERT_FALSE(r.vehicle_events.empty());
  EXPECT_EQ(r.vehicle_events[0].kind, "destroyed");
  EXPECT_EQ(r.vehicle_events[0].node, 0u);
  ASSERT_TRUE(killed);
  EXPECT_EQ(r.vehicles_alive, 1u);
  // The radio worked while the vehicle lived...
  EXPECT_GT(at_kill.tx, 0u);
  EXPECT_GT(at_kill.rx_ok, 0u);
  // ...and after the kill it neither sent nor received, although vehicle 1
  // kept sending to it: those frames reached the antenna and were dropped.
  const WifiPhy::Counters& end = dev.Phy().GetCounters();
  EXPECT_EQ(tx_after, 0u);
  EXPECT_EQ(rx_after, 0u);
  EXPECT_EQ(end.tx, at_kill.tx);
  EXPECT_EQ(end.rx_ok, at_kill.rx_ok);
  EXPECT_GT(end.drop_off, at_kill.drop_off);
  EXPECT_FALSE(dev.IsLinkUp());
  EXPECT_EQ(dev.Phy().State(), WifiPhyState::kOff);
  EXPECT_FALSE(dev.Send(Packet(64), Mac48Address::Broadcast(), 0x0800));
  // Killed at the first slot where it is within R_e of (20, 20), frozen after.
  const double t_kill = r.vehicle_events[0].t_s;
  std::vector<Vec2> after;
  for (const auto& p : r.trajectories) {
    if (p.node != 0) continue;
    if (p.t_s < t_kill) {
      EXPECT_GE(std::hypot(p.x - 20, p.y - 20), s.kill_radius - 1e-9);
    } else {
      after.push_back({p.x, p.y});
    }
  }
  ASSERT_FALSE(after.empty());
  EXPECT_LT(std::hypot(after[0].x - 20, after[0].y - 20), s.kill_radius);
  for (const Vec2& q : after) EXPECT_EQ(q, after[0]);
}

TEST(SwarmController, NeighbourSpacingSettlesNearD0) {
  SwarmScenario s;
  s.vehicles = {{18.75, 20}, {21.25, 20}};  // 2.5 m apart: they sense each other (R_d = 3)
  s.terms.neighbour.d1 = 6;
  s.target = {{20, 20}, 10};
  s.weights.goal = 0;  // only the spacing term acts
  s.server = {20, 20};
  s.stop_when_done = false;
  s.duration = 60;
  SwarmResult r = RunSwarmScenario(s);
  std::map<uint32_t, std::map<uint32_t, Vec2>> at;  // snapshot -> node -> p
  for (const auto& p : r.trajectories) at[p.snapshot][p.node] = {p.x, p.y};
  const auto& last = at.rbegin()->second;
  EXPECT_NEAR(Distance(last.at(0), last.at(1)), s.terms.neighbour.d0, 0.05);
}

// Vehicles on a line 150 m apart: at 1 Mbit/s (DSSS) each decodes only its
// neighbours (log-distance n = 3, 16 dBm: -96 dBm at 150 m, -105 dBm at
// 300 m, below the -101 dBm sensitivity).
SwarmScenario Chain(size_t n) {
  SwarmScenario s;
  s.area = Rect{{0, 0}, {150.0 * static_cast<double>(n), 20}};
  for (size_t i = 0; i < n; ++i) s.vehicles.push_back({10 + 150.0 * static_cast<double>(i), 10});
  s.server = s.vehicles[0];
  s.target = {{s.area.max.x - 1, 19}, 0.5};
  s.step.max_speed = 0.001;  // they stay (nearly) where they are
  s.algorithm = 2;
  s.stop_when_done = false;
  s.duration = 10;
  return s;
}

TEST(SwarmController, IdealExchangeSpreadsOneHopPerSlot) {
  const size_t n = 5;
  SwarmSimulation sim(Chain(n));
  std::map<uint32_t, uint32_t> learnt_v0_at;  // vehicle -> slot it first knew vehicle 0
  SwarmController& c = sim.Controller();
  c.knowledge_learned.Connect([&](uint32_t v, const KnowledgeItem& it) {
    if (it.kind == KnowledgeKind::kVehicle && it.subject == 0 && !learnt_v0_at.count(v)) {
      learnt_v0_at[v] = c.Slot();
    }
  });
  sim.Run();
  ASSERT_EQ(learnt_v0_at.size(), n - 1);
  for (uint32_t k = 1; k < n; ++k) EXPECT_EQ(learnt_v0_at[k], k - 1) << "vehicle " << k;
}

TEST(SwarmController, TargetUpdateReachesEveryVehicle) {
  SwarmScenario s = Chain(4);
  s.target_changes = {{2, {{5, 15}, 1}, {0}}};  // the server tells vehicle 0 at t = 2 s
  s.duration = 10;
  SwarmSimulation sim(s);
  std::map<uint32_t, double> learnt;
  sim.Controller().target_updated.Connect(
      [&](uint32_t v, uint32_t) { learnt.emplace(v, sim.Sim().Now().Seconds()); });
  sim.Run();
  ASSERT_EQ(learnt.size(), 4u);
  EXPECT_DOUBLE_EQ(learnt[0], 2.0);
  // The update reaches vehicle 0 just before slot 2's exchange, which
  // already carries it one hop: vehicle k knows it in slot 2 + k - 1.
  for (uint32_t k = 1; k < 4; ++k) EXPECT_DOUBLE_EQ(learnt[k], 1.0 + k) << k;
  for (uint32_t k = 0; k < 4; ++k) {
    EXPECT_EQ(sim.Controller().Knowledge(k).TargetVersion(), 2u);
  }
}

// Two target changes close together, and a vehicle that learns them late:
// each update must leave its own target in the vehicle's knowledge, not the
// world's latest one. The vehicle starts 380 m from the server (out of
// range of a control frame, about 200 m here) and drives towards it at
// 10 m/s; the target changes at 2 s and 2.5 s. When the vehicle comes into
// range the server's next tick delivers both pending updates, first then
// second.
TEST(SwarmController, LateVehicleStoresEachPendingUpdatesOwnTarget) {
  SwarmScenario s;
  s.area = Rect{{0, 0}, {400, 20}};
  s.vehicles = {{390, 10}};
  s.server = {10, 10};
  s.target = {{15, 10}, 0.5};  // version 1: near the server, so the vehicle heads there
  const Target t1 = Target::Disc({20, 15}, 1), t2 = Target::Disc({30, 5}, 2);
  s.target_changes = {{2, {t1.center, t1.radius}, {0}}, {2.5, {t2.center, t2.radius}, {0}}};
  s.step.max_speed = 10;
  s.stop_when_done = false;
  s.duration = 40;
  SwarmSimulation sim(s);
  struct Learnt {
    uint32_t version;
    double t;
    Target known;
  };
  std::vector<Learnt> learnt;
  SwarmController& c = sim.Controller();
  c.target_updated.Connect([&](uint32_t v, uint32_t version) {
    learnt.push_back({version, sim.Sim().Now().Seconds(), *c.Knowledge(v).GetTarget()});
  });
  sim.Run();
  ASSERT_EQ(learnt.size(), 2u);
  EXPECT_GT(learnt[0].t, 2.5);  // after both changes: late
  EXPECT_EQ(learnt[0].version, 2u);
  EXPECT_EQ(learnt[0].known.center, t1.center);  // the first update's target...
  EXPECT_EQ(learnt[0].known.radius, t1.radius);
  EXPECT_EQ(learnt[1].version, 3u);
  EXPECT_EQ(learnt[1].known.center, t2.center);  // ...then the second's
  EXPECT_EQ(learnt[1].known.radius, t2.radius);
  EXPECT_EQ(c.Knowledge(0).TargetVersion(), 3u);
}

// The same rule with the delivery in the test's hands: an exchange that
// only records what the server sends and hands it over when told.
class ManualExchange final : public KnowledgeExchange {
 public:
  struct Update {
    uint32_t vehicle;
    Target target;
    uint32_t version;
    Time issued;
  };
  void Attach(Simulation&, ExchangeHost& host, Time) override { host_ = &host; }
  void AddVehicle(uint32_t, Node&, NetDevice&) override {}
  void SetServer(Node&, NetDevice&) override {}
  Time ShareKnowledge() override { return Time(); }
  void SendTargetUpdate(uint32_t vehicle, const Target& target, uint32_t version,
                        Time issued) override {
    sent.push_back({vehicle, target, version, issued});
  }
  int TargetUpdateRepeats() const override { return 1; }
  void Deliver(const Update& u) { host_->LearnTarget(u.vehicle, u.target, u.version, u.issued); }

  std::vector<Update> sent;

 private:
  ExchangeHost* host_ = nullptr;
};

TEST(SwarmController, TargetUpdateDeliveredLateKeepsItsOwnTarget) {
  Simulation sim;
  NodeContainer nodes = NodeContainer::Create(sim, 2);  // vehicle 0, server
  auto& mobility = InstallMobility(
      nodes[0], std::make_unique<ControlledMobility>(sim, ControlledMobilityOptions{{5, 5}, 1}));
  nodes[1].Install<MobilityModel>(std::make_unique<ConstantPositionMobility>(Vec2{1, 1}));
  WifiChannelHelper channel;
  std::vector<WifiNetDevice*> devices = WifiHelper{}.Install(channel.Create(sim), nodes);
  World world;
  world.SetTarget(Target::Disc({35, 35}, 1));  // version 1
  SwarmControllerConfig config;
  config.stop_when_done = false;
  config.time_limit = Seconds(10);
  auto owned = std::make_unique<ManualExchange>();
  ManualExchange& exchange = *owned;
  SwarmController c(sim, world, config, std::move(owned));
  c.AddVehicle(nodes[0], mobility, *devices[0]);
  c.SetServer(nodes[1], *devices[1]);
  const Target t1 = Target::Disc({30, 10}, 1), t2 = Target::Disc({10, 30}, 2);
  c.ScheduleTargetChange(Seconds(2), t1, {0});                      // version 2
  c.ScheduleTargetChange(Seconds(2) + MilliSeconds(200), t2, {0});  // version 3
  c.Start();
  std::vector<std::pair<uint32_t, Target>> known;  // (version, target) the vehicle holds
  auto look = [&] {
    known.emplace_back(c.Knowledge(0).TargetVersion(), *c.Knowledge(0).GetTarget());
  };
  // The first update arrives at 3 s, when the world's target is already t2;
  // the second at 4 s; the first once more at 5 s (stale: ignored).
  sim.ScheduleAt(Seconds(3), [&] {
    ASSERT_EQ(exchange.sent.size(), 2u);
    exchange.Deliver(exchange.sent[0]);
    look();
  });
  sim.ScheduleAt(MilliSeconds(3500), look);
  sim.ScheduleAt(Seconds(4), [&] {
    exchange.Deliver(exchange.sent[1]);
    look();
  });
  sim.ScheduleAt(Seconds(5), [&] {
    exchange.Deliver(exchange.sent[0]);
    look();
  });
  sim.RunUntil(Seconds(6));
  ASSERT_EQ(exchange.sent.size(), 2u);
  EXPECT_EQ(exchange.sent[0].version, 2u);
  EXPECT_EQ(exchange.sent[0].target.center, t1.center);
  EXPECT_EQ(exchange.sent[1].version, 3u);
  ASSERT_EQ(known.size(), 4u);
  const std::vector<std::pair<uint32_t, Vec2>> expected = {
      {2, t1.center}, {2, t1.center}, {3, t2.center}, {3, t2.center}};
  for (size_t i = 0; i < known.size(); ++i) {
    EXPECT_EQ(known[i].first, expected[i].first) << i;
    EXPECT_EQ(known[i].second.center, expected[i].second) << i;
  }
  EXPECT_EQ(known[1].second.radius, t1.radius);
  EXPECT_EQ(known[3].second.radius, t2.radius);
}

TEST(SwarmController, InbandKnowledgeArrivesOnlyInReceivedPackets) {
  // Two pairs: (0, 1) in range of each other, (2) far from both (out of
  // radio range, 300 m): vehicle 2 must learn nothing from anyone.
  SwarmScenario s;
  s.area = Rect{{0, 0}, {400, 20}};
  s.vehicles = {{10, 10}, {30, 10}, {330, 10}};
  s.server = {10, 10};
  s.target = {{399, 19}, 0.5};
  s.step.max_speed = 0.001;
  s.algorithm = 2;
  s.exchange = ExchangeMode::kInband;
  s.stop_when_done = false;
  s.duration = 5;
  SwarmSimulation sim(s);
  std::map<uint32_t, std::vector<uint32_t>> learnt;  // vehicle -> subjects learnt
  sim.Controller().knowledge_learned.Connect([&](uint32_t v, const KnowledgeItem& it) {
    if (it.kind == KnowledgeKind::kVehicle) learnt[v].push_back(it.subject);
  });
  sim.Run();
  const auto& c = sim.Controller().Exchange().GetCounters();
  EXPECT_GE(c.messages_sent, 3u * 4);  // every vehicle, every slot
  EXPECT_GT(c.messages_received, 0u);
  EXPECT_LE(c.messages_received, 2 * c.messages_sent);
  EXPECT_FALSE(learnt[0].empty());
  EXPECT_FALSE(learnt[1].empty());
  EXPECT_TRUE(learnt[2].empty());
  for (uint32_t subject : learnt[0]) EXPECT_EQ(subject, 1u);
  for (uint32_t subject : learnt[1]) EXPECT_EQ(subject, 0u);
}

// The paper's four scenarios, whole runs: no vehicle ever inside an obstacle
// or crossing one between waypoints, always inside the area, and a vehicle
// is alive exactly until its destroyed event.
TEST(SwarmController, PaperScenariosKeepVehiclesOutOfObstaclesAndInTheArea) {
  for (int figure = 2; figure <= 5; ++figure) {
    const SwarmScenario s = PaperScenario(figure);
    const SwarmResult r = RunSwarmScenario(s);
    std::vector<Obstacle> obstacles;
    for (const ObstacleSpec& o : s.obstacles)
      obstacles.push_back(Obstacle::Circle(o.center, o.radius));
    std::map<uint32_t, Vec2> last;
    for (const auto& p : r.trajectories) {
      const Vec2 q{p.x, p.y};
      EXPECT_TRUE(q.x >= s.area.min.x && q.x <= s.area.max.x && q.y >= s.area.min.y &&
                  q.y <= s.area.max.y)
          << "figure " << figure << " vehicle " << p.node << " t " << p.t_s;
      for (const Obstacle& o : obstacles) {
        EXPECT_FALSE(o.Contains(q))
            << "figure " << figure << " vehicle " << p.node << " t " << p.t_s;
        if (last.count(p.node)) {
          EXPECT_FALSE(o.Intersects(Segment{last[p.node], q}))
              << "figure " << figure << " vehicle " << p.node << " t " << p.t_s;
        }
      }
      last[p.node] = q;
    }
    std::map<uint32_t, double> killed;
    for (const auto& e : r.vehicle_events) {
      if (e.kind == "destroyed") killed[e.node] = e.t_s;
    }
    for (const auto& p : r.trajectories) {
      if (killed.count(p.node) && p.t_s == killed[p.node]) continue;  // the slot of the kill
      const bool should_be_alive = !killed.count(p.node) || p.t_s < killed[p.node];
      EXPECT_EQ(p.alive, should_be_alive) << "figure " << figure << " vehicle " << p.node;
    }
  }
}

TEST(SwarmScenario, ImpossibleGeometryIsRejected) {
  SwarmScenario s = Lone({2, 2}, {30, 30});
  s.obstacles = {{{2, 2}, 1, {}}};
  EXPECT_THROW(s.Validate(), std::invalid_argument);
  s = Lone({2, 2}, {50, 30});
  EXPECT_THROW(s.Validate(), std::invalid_argument);
  s = Lone({2, 2}, {30, 30});
  s.flows = {{1, 0, 3, 512, 1e5, 0, -1}};
  EXPECT_THROW(s.Validate(), std::invalid_argument);
  EXPECT_NO_THROW(PaperScenario(2).Validate());
  EXPECT_THROW(PaperScenario(6), std::invalid_argument);
}

TEST(SwarmScenario, SameSeedAndRunGiveTheSameRun) {
  SwarmScenario s = PaperScenario(4);
  s.duration = 15;
  const SwarmResult a = RunSwarmScenario(s), b = RunSwarmScenario(s);
  ASSERT_EQ(a.trajectories.size(), b.trajectories.size());
  for (size_t i = 0; i < a.trajectories.size(); ++i) {
    EXPECT_EQ(a.trajectories[i].x, b.trajectories[i].x);
    EXPECT_EQ(a.trajectories[i].y, b.trajectories[i].y);
  }
  EXPECT_EQ(a.events, b.events);
  s.run = 2;
  const SwarmResult c = RunSwarmScenario(s);
  EXPECT_NE(a.events, c.events);
}

}  // namespace
}  // namespace swarmnet
