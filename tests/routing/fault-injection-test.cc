// Faults under a running IPv4/UDP stack: damage above the FCS passes the
// MAC and is caught by the IPv4 header and UDP checksums (nothing reaches
// the socket); a node that fails and recovers stops a flow during its
// window, and the flow resumes afterwards.
#include <gtest/gtest.h>

#include "internet-test-net.h"
#include "swarmnet/core/fault/fault-injector.h"

namespace swarmnet {
namespace {

InternetStackHelper StaticArp() {
  InternetStackHelper s = Net::ExactTiming();
  s.static_arp = true;  // no ARP frames for the faults to hit
  return s;
}

FaultInjector& Faults(Net& net) {
  FaultInjector& f = net.sim.Make<FaultInjector>(net.sim);
  static_cast<WirelessChannel*>(net.dev[0]->GetChannel())->SetFaultInjector(&f);
  return f;
}

void SendCbr(Net& net, size_t from, size_t to, int count, Time gap, size_t bytes = 100) {
  UdpSocket& tx = net.UdpOf(from).CreateSocket();
  const Ipv4Address dst = net.Addr(to);
  for (int k = 0; k < count; ++k) {
    net.sim.ScheduleAt(MilliSeconds(100) + gap * k,
                       [&net, &tx, dst, bytes] { tx.SendTo(net.sim.NewPacket(bytes), dst, 9); });
  }
}

TEST(FaultInjection, DamageAboveTheFcsIsCaughtByTheIpv4AndUdpChecksums) {
  Net net({{0, 0}, {10, 0}}, StaticArp());
  Sink sink(net, 1, 9);
  FaultInjector& faults = Faults(net);
  faults.Add({.kind = FaultKind::kCorrupt, .tx = 0, .rx = 1, .bits = 1, .above_fcs = true});
  const int n = 50;
  SendCbr(net, 0, 1, n, MilliSeconds(10));
  net.sim.RunUntil(Seconds(2));
  EXPECT_TRUE(sink.got.empty());
  EXPECT_EQ(faults.Counts(0).bits_flipped, static_cast<uint64_t>(n));
  // The frames passed the FCS check (the damage is above it) and were acked.
  EXPECT_EQ(net.dev[1]->Mac().GetCounters().rx_errors, 0u);
  EXPECT_EQ(net.dev[0]->Mac().GetCounters().unicast_delivered, static_cast<uint64_t>(n));
  // One flipped bit lands in LLC/SNAP (8 of 136 bytes), the IPv4 header (20)
  // or the UDP segment (108); the Internet checksum detects every single-bit
  // error, so all but the LLC/SNAP hits are checksum drops.
  const uint64_t ip_bad = net.Ip(1).GetCounters().Drops(Ipv4DropReason::kBadChecksum);
  const uint64_t udp_bad = net.UdpOf(1).GetCounters().rx_bad_checksum;
  EXPECT_GT(ip_bad, 0u);
  EXPECT_GT(udp_bad, 0u);
  EXPECT_GE(ip_bad + udp_bad, static_cast<uint64_t>(n) - 12);
}

TEST(FaultInjection, WithoutAboveFcsTheMacDropsTheFramesAndTheSenderRetries) {
  Net net({{0, 0}, {10, 0}}, StaticArp());
  Sink sink(net, 1, 9);
  FaultInjector& faults = Faults(net);
  faults.Add({.kind = FaultKind::kCorrupt, .tx = 0, .rx = 1, .probability = 0.5});
  SendCbr(net, 0, 1, 50, MilliSeconds(10));
  net.sim.RunUntil(Seconds(2));
  // The MAC rejects the damaged copies (FCS) and the retries get through.
  EXPECT_GT(net.dev[1]->Mac().GetCounters().rx_errors, 10u);
  EXPECT_GT(net.dev[0]->Mac().GetCounters().retries, 10u);
  EXPECT_EQ(net.UdpOf(1).GetCounters().rx_bad_checksum, 0u);
  EXPECT_GE(sink.got.size(), 49u);
}

TEST(FaultInjection, FlowStopsWhileTheReceiverIsDownAndResumesAfterRecovery) {
  Net net({{0, 0}, {10, 0}}, StaticArp());
  Sink sink(net, 1, 9);
  FaultInjector& faults = Faults(net);
  faults.Add({.kind = FaultKind::kNodeDown, .node = 1, .start = Seconds(1), .end = Seconds(2)});
  SendCbr(net, 0, 1, 280, MilliSeconds(10));  // 0.1 s .. 2.89 s
  net.sim.RunUntil(Seconds(3));
  size_t before = 0, during = 0, after = 0;
  for (const auto& d : sink.got) {
    (d.at < Seconds(1) ? before : d.at < Seconds(2) ? during : after) += 1;
  }
  EXPECT_GE(before, 89u);
  EXPECT_EQ(during, 0u);
  EXPECT_GE(after, 85u);
  // The first datagram after recovery arrives within a few frame times.
  Time first_after = Time::Max();
  for (const auto& d : sink.got) {
    if (d.at >= Seconds(2)) first_after = std::min(first_after, d.at);
  }
  EXPECT_LT(first_after, Seconds(2) + MilliSeconds(30));
  // The sender's MAC gave up on frames sent into the outage.
  EXPECT_GT(net.dev[0]->Mac().GetCounters().drop_retry_limit, 0u);
  EXPECT_EQ(faults.Counts(0).downs, 1u);
  EXPECT_EQ(faults.Counts(0).ups, 1u);
}

}  // namespace
}  // namespace swarmnet
