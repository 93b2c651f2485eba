// Traffic applications over the real stack (802.11b + IPv4 + ARP + UDP):
// CBR timing and the flow monitor's snapshot series against a hand-worked
// case, loss on an obstructed link against the retry arithmetic of the DCF
// (IEEE 802.11-2016 §10.3.4.4, dot11ShortRetryLimit = 7), and the on/off
// source against its renewal-process expectation.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include "swarmnet/core/geometry/obstacle-set.h"
#include "swarmnet/core/mobility-model.h"
#include "swarmnet/core/simulation.h"
#include "swarmnet/routing/apps/cbr-source.h"
#include "swarmnet/routing/apps/flow-helper.h"
#include "swarmnet/routing/apps/flow-tags.h"
#include "swarmnet/routing/apps/onoff-source.h"
#include "swarmnet/routing/apps/packet-sink.h"
#include "swarmnet/routing/helper/internet-stack-helper.h"
#include "swarmnet/routing/ipv4/ipv4.h"
#include "swarmnet/routing/stats/flow-monitor.h"
#include "swarmnet/routing/udp/udp.h"
#include "swarmnet/wifi/helper/wifi-helper.h"
#include "swarmnet/wifi/mac/dcf-mac.h"

namespace swarmnet {
namespace {

// Nodes at fixed positions, 802.11b at 11 Mbit/s (constant rate), the
// default log-distance channel (n = 3) with optional obstacles, the internet
// stack, and a flow monitor.
struct AppsNet {
  Simulation sim;
  NodeContainer nodes;
  std::vector<WifiNetDevice*> dev;
  FlowMonitor& mon;

  explicit AppsNet(std::vector<Vec2> positions, const ObstacleSet* obstacles = nullptr,
                   bool static_arp = false, SimulationConfig config = {},
                   PathLossLaw law = PathLossLaw::kLogDistance)
      : sim(config), mon(sim.Make<FlowMonitor>(sim)) {
    nodes = NodeContainer::Create(sim, positions.size());
    for (size_t i = 0; i < positions.size(); ++i) {
      nodes[i].Install<MobilityModel>(std::make_unique<ConstantPositionMobility>(positions[i]));
    }
    WifiChannelHelper ch;
    ch.law = law;
    ch.obstacles = obstacles;
    WirelessChannel& channel = ch.Create(sim);
    WifiHelper wifi;
    wifi.standard = WifiStandard::k80211b;
    wifi.rate_mbps = 11;
    dev = wifi.Install(channel, nodes);
    InternetStackHelper stack;
    stack.static_arp = static_arp;
    stack.Install(nodes);
  }
  Ipv4Address Addr(size_t i) const { return nodes[i].Get<Ipv4>().Address(); }
};

CbrConfig Cbr(Ipv4Address to, uint16_t port, uint32_t bytes, Time interval, Time start, Time stop,
              uint32_t flow, FlowMonitor* mon) {
  CbrConfig c;
  c.remote = to;
  c.remote_port = port;
  c.payload_bytes = bytes;
  c.interval = interval;
  c.start = start;
  c.stop = stop;
  c.flow_id = flow;
  c.monitor = mon;
  return c;
}

PacketSink& InstallSink(Node& node, uint16_t port, FlowMonitor* mon) {
  PacketSinkConfig c;
  c.port = port;
  c.monitor = mon;
  return node.Sim().Make<PacketSink>(node, c);
}

// Two nodes 10 m apart (SNR ~39 dB: error-free), 500-byte payloads every
// 10 ms over [1 s, 3 s). Sends happen at 1.00, 1.01, ..., 2.99 s (a send at
// exactly the stop time is not made): 200 datagrams. Each arrives ~0.6 ms
// after it is sent, the first a few ms later (ARP), so datagrams sent in
// [k, k+1) arrive in snapshot k: 100 per full snapshot, 100 * 500 * 8 / 1 s
// = 400 000 bit/s in [1,2) and [2,3), nothing in [0,1) and [3,4).
TEST(Apps, CbrOverTheStackGivesTheHandWorkedSnapshotSeries) {
  AppsNet net({{0, 0}, {10, 0}});
  PacketSink& sink = InstallSink(net.nodes[1], 9, &net.mon);
  CbrSource& src = net.sim.Make<CbrSource>(net.nodes[0], Cbr(net.Addr(1), 9, 500, MilliSeconds(10),
                                                             Seconds(1), Seconds(3), 1, &net.mon));
  net.mon.RegisterFlow(1, 0, 1);
  std::vector<Time> sent;
  src.Sender().tx.Connect([&](const Packet&) { sent.push_back(net.sim.Now()); });
  net.sim.RunUntil(Seconds(4));

  ASSERT_EQ(sent.size(), 200u);
  EXPECT_EQ(sent.front(), Seconds(1));
  EXPECT_EQ(sent.back(), Seconds(3) - MilliSeconds(10));
  EXPECT_EQ(src.Counters().tx_packets, 200u);
  EXPECT_EQ(src.Counters().tx_bytes, 100000u);
  EXPECT_EQ(src.Counters().send_failures, 0u);
  EXPECT_EQ(sink.RxPackets(), 200u);
  EXPECT_EQ(sink.RxBytes(), 100000u);
  EXPECT_EQ(sink.RxUntagged(), 0u);

  const FlowStats& f = net.mon.Flow(1);
  EXPECT_EQ(f.tx_packets, 200u);
  EXPECT_EQ(f.rx_packets, 200u);
  EXPECT_EQ(f.LostPackets(), 0u);
  EXPECT_EQ(net.mon.ThroughputSeries(1), (std::vector<double>{0, 400000, 400000, 0}));
  // Steady state: the MAC finds the medium idle for more than DIFS and sends
  // at once (§10.3.4.2); the frame is 24 + 8 (LLC/SNAP) + 20 + 8 + 500 + 4
  // = 564 bytes, 192 us long PLCP + ceil(564 * 8 / 11) us = 603 us on air,
  // plus 10 m / c = 33 ns of propagation.
  EXPECT_EQ(f.delay_min, MicroSeconds(603) + NanoSeconds(33));
  EXPECT_GT(f.delay_max, f.delay_min);  // the first waited for ARP
  // ARP: up to 10 ms request jitter, then request, reply and the datagram.
  EXPECT_LT(f.delay_max, MilliSeconds(20));
}

TEST(Apps, WithStaticArpEveryDatagramHasTheSameDelayAndNoJitter) {
  AppsNet net({{0, 0}, {10, 0}}, nullptr, /*static_arp=*/true);
  InstallSink(net.nodes[1], 9, &net.mon);
  net.sim.Make<CbrSource>(net.nodes[0], Cbr(net.Addr(1), 9, 500, MilliSeconds(10), Seconds(1),
                                            Seconds(2), 1, &net.mon));
  net.sim.RunUntil(Seconds(3));
  const FlowStats& f = net.mon.Flow(1);
  EXPECT_EQ(f.rx_packets, 100u);
  EXPECT_EQ(f.delay_min, MicroSeconds(603) + NanoSeconds(33));
  EXPECT_EQ(f.delay_max, f.delay_min);
  EXPECT_EQ(f.MeanDelay(), f.delay_min);
  EXPECT_EQ(f.jitter_sum, Time());
}

// A 400 m Friis link (SNR 17.4 dB: every rate error-free) with a circular
// obstacle of radius r at its middle, where the first Fresnel zone is
// sqrt(lambda * 200 * 200 / 400) = 3.5 m wide. `swarmnet link --from 0,0
// --to 400,0 --loss friis --obstacle 200,0,r --packet-size 564` gives the
// success rate of one 564-byte frame at 11 Mbit/s (and > 0.99999 for the
// 14-byte ACK at 2 Mbit/s):
//   r = 3 m: SNR 2.30 dB, p = 1.9e-22 -> nothing gets through;
//   r = 2 m: SNR 4.92 dB, p = 0.0539794 -> with dot11ShortRetryLimit = 7
//   attempts a datagram is delivered with probability 1 - (1 - p)^7 = 0.322.
// (Friis, because the log-distance law of WifiChannelHelper uses ns-3's
// fixed 46.6777 dB at 1 m while `swarmnet link` uses Friis at 1 m for the
// carrier, 40.09 dB at 2412 MHz.) Static ARP keeps ARP frames out of the
// count; 50 ms between datagrams keeps the MAC queue short (a datagram
// takes ~30 ms at most).
struct LossyRun {
  uint64_t rx;
  uint64_t tx;
  uint64_t attempts;
  uint64_t retry_drops;
  std::vector<double> series;
};
LossyRun RunLossy(const ObstacleSet* obstacles) {
  AppsNet net({{0, 0}, {400, 0}}, obstacles, /*static_arp=*/true, {}, PathLossLaw::kFriis);
  InstallSink(net.nodes[1], 9, &net.mon);
  net.sim.Make<CbrSource>(net.nodes[0], Cbr(net.Addr(1), 9, 500, MilliSeconds(50), Seconds(1),
                                            Seconds(11), 1, &net.mon));
  net.sim.RunUntil(Seconds(20));
  const FlowStats& f = net.mon.Flow(1);
  const DcfMac::Counters& mac = net.dev[0]->Mac().GetCounters();
  return {f.rx_packets, f.tx_packets, mac.data_tx, mac.drop_retry_limit,
          net.mon.ThroughputSeries(1, Seconds(12))};
}

TEST(Apps, AnObstacleThatBreaks11MbitsStopsTheFlowTheClearLinkCarries) {
  const LossyRun clear = RunLossy(nullptr);
  EXPECT_EQ(clear.tx, 200u);
  EXPECT_EQ(clear.rx, 200u);
  EXPECT_EQ(clear.attempts, 200u);
  EXPECT_EQ(clear.retry_drops, 0u);
  // 20 datagrams of 500 bytes per second: 80 000 bit/s in [1, 11).
  ASSERT_EQ(clear.series.size(), 12u);
  for (size_t k = 1; k < 11; ++k) EXPECT_EQ(clear.series[k], 80000) << k;

  ObstacleSet world;
  world.Add(Obstacle::Circle({200, 0}, 3));
  const LossyRun blocked = RunLossy(&world);
  EXPECT_EQ(blocked.tx, 200u);
  EXPECT_EQ(blocked.rx, 0u);
  EXPECT_EQ(blocked.attempts, 7u * 200u);
  EXPECT_EQ(blocked.retry_drops, 200u);
  EXPECT_EQ(blocked.series, std::vector<double>(12, 0.0));
}

TEST(Apps, PartialObstructionDeliversWhatTheRetryLimitPredicts) {
  ObstacleSet world;
  world.Add(Obstacle::Circle({200, 0}, 2));
  const LossyRun r = RunLossy(&world);
  EXPECT_EQ(r.tx, 200u);
  EXPECT_EQ(r.rx + r.retry_drops, 200u);  // every datagram delivered or dropped by the MAC
  const double p = 0.0539794;
  // Each attempt succeeds with probability p: rx successes in `attempts` trials.
  const double n = static_cast<double>(r.attempts);
  EXPECT_NEAR(static_cast<double>(r.rx) / n, p, 4 * std::sqrt(p * (1 - p) / n));
  const double q = 1 - std::pow(1 - p, 7);  // 0.322
  EXPECT_NEAR(static_cast<double>(r.rx), 200 * q, 4 * std::sqrt(200 * q * (1 - q)));
  double sum = 0;
  for (double bps : r.series) sum += bps;
  EXPECT_DOUBLE_EQ(sum, static_cast<double>(r.rx) * 500 * 8);  // all within [0, 12 s)
}

TEST(Apps, CbrRateSetsTheInterval) {
  AppsNet net({{0, 0}, {10, 0}});
  CbrConfig c = Cbr(net.Addr(1), 9, 1000, Time(), Time(), Seconds(1), 1, nullptr);
  c.rate_bps = 1e6;  // 1000 * 8 bit / 1 Mbit/s = 8 ms
  EXPECT_EQ(net.sim.Make<CbrSource>(net.nodes[0], c).Interval(), MilliSeconds(8));
  c.rate_bps = 0;
  EXPECT_THROW(CbrSource(net.nodes[0], c), std::invalid_argument);
  c.interval = MilliSeconds(10);
  c.jitter = MilliSeconds(11);
  EXPECT_THROW(CbrSource(net.nodes[0], c), std::invalid_argument);
  c.jitter = Time();
  c.start = Seconds(2);
  c.stop = Seconds(1);
  EXPECT_THROW(CbrSource(net.nodes[0], c), std::invalid_argument);
}

std::vector<Time> JitteredSendTimes(uint64_t seed, uint32_t flow) {
  AppsNet net({{0, 0}, {10, 0}}, nullptr, false, {.seed = seed, .run = 1});
  CbrConfig c = Cbr(net.Addr(1), 9, 100, MilliSeconds(10), Time(), Seconds(10), flow, nullptr);
  c.jitter = MilliSeconds(5);
  CbrSource& src = net.sim.Make<CbrSource>(net.nodes[0], c);
  std::vector<Time> sent;
  src.Sender().tx.Connect([&](const Packet&) { sent.push_back(net.sim.Now()); });
  net.sim.RunUntil(Seconds(10));
  return sent;
}

TEST(Apps, CbrJitterIsUniformAroundTheIntervalAndReproducible) {
  const std::vector<Time> a = JitteredSendTimes(1, 1);
  EXPECT_EQ(a, JitteredSendTimes(1, 1));  // same key, same draws
  EXPECT_NE(a, JitteredSendTimes(1, 2));  // another flow's stream
  EXPECT_NE(a, JitteredSendTimes(2, 1));  // another seed
  ASSERT_GT(a.size(), 2u);
  double sum = 0, sum2 = 0;
  for (size_t i = 1; i < a.size(); ++i) {
    const Time gap = a[i] - a[i - 1];
    EXPECT_GE(gap, MilliSeconds(5));
    EXPECT_LE(gap, MilliSeconds(15));
    sum += gap.MilliSeconds();
    sum2 += gap.MilliSeconds() * gap.MilliSeconds();
  }
  // U(5, 15) ms: mean 10 ms, variance 10^2 / 12; ~1000 gaps, so the mean is
  // within 4 * sqrt(8.33 / 1000) = 0.37 ms.
  const double n = static_cast<double>(a.size() - 1);
  EXPECT_NEAR(sum / n, 10.0, 0.37);
  EXPECT_NEAR(sum2 / n - (sum / n) * (sum / n), 100.0 / 12, 1.0);
}

OnOffConfig OnOff(Ipv4Address to, uint16_t port, FlowMonitor* mon) {
  OnOffConfig c;
  c.remote = to;
  c.remote_port = port;
  c.payload_bytes = 500;
  c.rate_bps = 400e3;  // 500 * 8 / 400 kbit/s = 10 ms between datagrams
  c.flow_id = 5;
  c.monitor = mon;
  return c;
}

// Constant 400 ms off, 100 ms on, from 0 to 5 s: on periods begin at 0.4,
// 0.9, ..., 4.9 s (10 of them), each sending at +0, +10, ..., +90 ms.
TEST(Apps, OnOffWithConstantPeriodsSendsTenBurstsOfTen) {
  AppsNet net({{0, 0}, {10, 0}});
  PacketSink& sink = InstallSink(net.nodes[1], 9, &net.mon);
  OnOffConfig c = OnOff(net.Addr(1), 9, &net.mon);
  c.on_distribution = c.off_distribution = PeriodDistribution::kConstant;
  c.on_mean = MilliSeconds(100);
  c.off_mean = MilliSeconds(400);
  c.stop = Seconds(5);
  OnOffSource& src = net.sim.Make<OnOffSource>(net.nodes[0], c);
  std::vector<Time> sent;
  src.Sender().tx.Connect([&](const Packet&) { sent.push_back(net.sim.Now()); });
  net.sim.RunUntil(Seconds(6));
  EXPECT_EQ(src.OnPeriods(), 10u);
  ASSERT_EQ(sent.size(), 100u);
  for (size_t i = 0; i < sent.size(); ++i) {
    const Time expect = MilliSeconds(400) + MilliSeconds(500) * static_cast<int64_t>(i / 10) +
                        MilliSeconds(10) * static_cast<int64_t>(i % 10);
    EXPECT_EQ(sent[i], expect) << i;
  }
  EXPECT_EQ(sink.RxPackets(), 100u);
  EXPECT_EQ(net.mon.Flow(5).rx_packets, 100u);
  // 20 datagrams (two bursts) per second: 80 000 bit/s in every snapshot.
  EXPECT_EQ(net.mon.ThroughputSeries(5, Seconds(5)), std::vector<double>(5, 80000));
}

// Exponential periods (means 100 ms on and off): an on period of length D
// sends ceil(D / I) datagrams (at least one), whose mean for D ~ Exp(mu) is
// sum_k P(D > kI) = 1 / (1 - exp(-I / mu)) = 10.508 for I = 10 ms; a cycle
// lasts 200 ms on average, so 100 s give ~500 bursts, ~5254 datagrams
// (renewal-reward theorem). Counted at the source (tx trace).
TEST(Apps, OnOffWithExponentialPeriodsMatchesTheRenewalExpectation) {
  AppsNet net({{0, 0}, {10, 0}});
  OnOffConfig c = OnOff(net.Addr(1), 9, nullptr);
  c.on_mean = c.off_mean = MilliSeconds(100);
  c.stop = Seconds(100);
  OnOffSource& src = net.sim.Make<OnOffSource>(net.nodes[0], c);
  uint64_t sent = 0;
  src.Sender().tx.Connect([&](const Packet&) { ++sent; });
  net.sim.RunUntil(Seconds(100));
  const double bursts = 100.0 / 0.2;
  EXPECT_NEAR(static_cast<double>(src.OnPeriods()), bursts, 0.1 * bursts);
  const double per_burst = 1 / (1 - std::exp(-0.1));
  EXPECT_NEAR(static_cast<double>(sent) / static_cast<double>(src.OnPeriods()), per_burst,
              0.1 * per_burst);
  EXPECT_NEAR(static_cast<double>(sent), bursts * per_burst, 0.1 * bursts * per_burst);
}

TEST(Apps, SinkCountsOnlyWhileRunningAndUntaggedDatagramsAreNotMonitored) {
  AppsNet net({{0, 0}, {10, 0}});
  PacketSinkConfig sc;
  sc.port = 7;
  sc.start = Seconds(1);
  sc.stop = Seconds(2);
  sc.monitor = &net.mon;
  PacketSink& sink = net.sim.Make<PacketSink>(net.nodes[1], sc);
  UdpSocket& raw = net.nodes[0].Get<Udp>().CreateSocket();
  const Ipv4Address dst = net.Addr(1);
  for (Time t : {MilliSeconds(500), MilliSeconds(1500), MilliSeconds(2500)}) {
    net.sim.ScheduleAt(t, [&raw, dst, &net] { raw.SendTo(net.sim.NewPacket(40), dst, 7); });
  }
  net.sim.RunUntil(Seconds(3));
  EXPECT_EQ(sink.RxPackets(), 1u);  // only the one at 1.5 s
  EXPECT_EQ(sink.RxBytes(), 40u);
  EXPECT_EQ(sink.RxUntagged(), 1u);
  EXPECT_TRUE(net.mon.Flows().empty());
  EXPECT_THROW(InstallSink(net.nodes[0], 0, nullptr), std::invalid_argument);
}

TEST(Apps, FlowHelperWiresSourceSinkAndMonitor) {
  AppsNet net({{0, 0}, {10, 0}, {0, 10}});
  FlowHelper flows;
  flows.monitor = &net.mon;
  CbrFlow f1 =
      flows.AddCbrFlow(net.nodes[0], net.nodes[1], 9001, 1000, 800e3, Seconds(1), Seconds(2), 1);
  // Started 5 ms apart: two flows started at the same instant send their ARP
  // requests at the same instant, and broadcasts are never retried.
  flows.AddCbrFlow(net.nodes[2], net.nodes[0], 9002, 1000, 800e3, Seconds(1) + MilliSeconds(5),
                   Seconds(2) + MilliSeconds(5), 2);
  EXPECT_THROW(flows.AddCbrFlow(net.nodes[2], net.nodes[1], 9001, 100, 1e5, Time(), Seconds(1), 3),
               std::runtime_error);  // port 9001 already has a sink on node 1
  EXPECT_EQ(f1.source.Interval(), MilliSeconds(10));
  EXPECT_EQ(f1.sink.Port(), 9001);
  net.sim.RunUntil(Seconds(3));
  for (uint32_t id : {1u, 2u}) {
    const FlowStats& s = net.mon.Flow(id);
    EXPECT_EQ(s.tx_packets, 100u) << id;
    EXPECT_EQ(s.rx_packets, 100u) << id;
  }
  EXPECT_EQ(net.mon.Flow(1).src_node, 0u);
  EXPECT_EQ(net.mon.Flow(1).dst_node, 1u);
  EXPECT_EQ(net.mon.Flow(2).src_node, 2u);
  EXPECT_EQ(net.mon.Flow(2).dst_node, 0u);
  EXPECT_EQ(f1.sink.RxPackets(), 100u);
}

}  // namespace
}  // namespace swarmnet
