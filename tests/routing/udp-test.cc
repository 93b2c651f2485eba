// UDP (RFC 768) over the real wifi stack: exact bytes end to end, ports and
// ephemeral binding, tags riding along, and the receive-side drops (no
// listener, bad pseudo-header checksum, malformed header).
#include "swarmnet/routing/udp/udp.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "routing/internet-test-net.h"
#include "swarmnet/routing/wire/udp.h"

namespace swarmnet {
namespace {

struct SeqTag {
  uint32_t flow;
  uint32_t seq;
};

TEST(Udp, EveryDatagramArrivesWithTheBytesThatWereSent) {
  Net net({{0, 0}, {10, 0}});  // two nodes 10 m apart
  Sink sink(net, 1, 5000);
  UdpSocket& s = net.UdpOf(0).CreateSocket();
  ASSERT_TRUE(s.Bind(4000));
  std::mt19937 rng(3);
  std::vector<std::vector<uint8_t>> sent;
  const int n = 50;
  for (int i = 0; i < n; ++i) {
    std::vector<uint8_t> bytes(1 + rng() % 1400);
    for (uint8_t& b : bytes) b = static_cast<uint8_t>(rng());
    sent.push_back(bytes);
    net.sim.ScheduleAt(MilliSeconds(5 * i + 1), [&net, &s, i, bytes] {
      Packet p = Packet::FromBytes(bytes);
      p.AddTag(SeqTag{7, static_cast<uint32_t>(i)});
      EXPECT_TRUE(s.SendTo(std::move(p), net.Addr(1), 5000));
    });
  }
  std::vector<uint32_t> seqs;
  net.UdpOf(1).CreateSocket();  // an unbound socket changes nothing
  net.sim.Run();
  ASSERT_EQ(sink.got.size(), static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    EXPECT_EQ(sink.got[i].bytes, sent[i]) << "datagram " << i;
    EXPECT_EQ(sink.got[i].from, net.Addr(0));
    EXPECT_EQ(sink.got[i].from_port, 4000);
  }
  EXPECT_EQ(net.UdpOf(0).GetCounters().tx, static_cast<uint64_t>(n));
  EXPECT_EQ(net.UdpOf(1).GetCounters().rx, static_cast<uint64_t>(n));
  EXPECT_EQ(s.TxPackets(), static_cast<uint64_t>(n));
}

TEST(Udp, TagsOnThePayloadReachTheReceiver) {
  Net net({{0, 0}, {10, 0}});
  std::vector<SeqTag> tags;
  UdpSocket& r = net.UdpOf(1).CreateSocket();
  r.Bind(9);
  r.SetRecvCallback([&](Packet p, Ipv4Address, uint16_t) {
    auto t = p.GetTag<SeqTag>();
    ASSERT_TRUE(t);
    tags.push_back(*t);
  });
  UdpSocket& s = net.UdpOf(0).CreateSocket();
  for (uint32_t i = 0; i < 3; ++i) {
    Packet p(10);
    p.AddTag(SeqTag{1, i * 10});
    net.sim.ScheduleAt(MilliSeconds(1 + i), [&s, &net, p] { s.SendTo(p, net.Addr(1), 9); });
  }
  net.sim.Run();
  ASSERT_EQ(tags.size(), 3u);
  for (uint32_t i = 0; i < 3; ++i) EXPECT_EQ(tags[i].seq, i * 10);
}

TEST(Udp, DatagramForAPortNobodyListensOnIsDroppedAndCounted) {
  Net net({{0, 0}, {10, 0}});
  Sink sink(net, 1, 9);
  UdpSocket& s = net.UdpOf(0).CreateSocket();
  net.sim.ScheduleAt(MilliSeconds(1), [&] {
    EXPECT_TRUE(s.SendTo(Packet(20), net.Addr(1), 10));  // accepted: loss is silent (RFC 768)
    EXPECT_TRUE(s.SendTo(Packet(20), net.Addr(1), 9));
  });
  net.sim.Run();
  EXPECT_EQ(sink.got.size(), 1u);
  EXPECT_EQ(net.UdpOf(1).GetCounters().rx_no_port, 1u);
  EXPECT_EQ(net.UdpOf(1).GetCounters().rx, 1u);
}

TEST(Udp, BindPicksEphemeralPortsAndRefusesTakenOnes) {
  Net net({{0, 0}});
  Udp& udp = net.UdpOf(0);
  UdpSocket& a = udp.CreateSocket();
  UdpSocket& b = udp.CreateSocket();
  UdpSocket& c = udp.CreateSocket();
  EXPECT_TRUE(a.Bind(0));
  EXPECT_EQ(a.LocalPort(), 49152);  // RFC 6335 §6 dynamic range starts here
  EXPECT_TRUE(b.Bind(0));
  EXPECT_EQ(b.LocalPort(), 49153);
  EXPECT_FALSE(c.Bind(49152));
  EXPECT_FALSE(a.Bind(7));  // already bound
  a.Close();
  EXPECT_EQ(a.LocalPort(), 0);
  EXPECT_TRUE(c.Bind(49152));
  UdpSocket& d = udp.CreateSocket();
  EXPECT_TRUE(d.SendTo(Packet(1), Ipv4Address(10, 0, 0, 1), 9));  // auto-binds
  EXPECT_EQ(d.LocalPort(), 49154);
}

TEST(Udp, ClosedSocketReceivesNothing) {
  Net net({{0, 0}, {10, 0}});
  int got = 0;
  UdpSocket& r = net.UdpOf(1).CreateSocket();
  r.Bind(9);
  r.SetRecvCallback([&](Packet, Ipv4Address, uint16_t) { ++got; });
  UdpSocket& s = net.UdpOf(0).CreateSocket();
  net.sim.ScheduleAt(MilliSeconds(1), [&] { s.SendTo(Packet(5), net.Addr(1), 9); });
  net.sim.ScheduleAt(MilliSeconds(50), [&] { r.Close(); });
  net.sim.ScheduleAt(MilliSeconds(100), [&] { s.SendTo(Packet(5), net.Addr(1), 9); });
  net.sim.Run();
  EXPECT_EQ(got, 1);
  EXPECT_EQ(net.UdpOf(1).GetCounters().rx_no_port, 1u);
}

// A UDP segment (header + data) as Ipv4 would hand it up.
std::vector<uint8_t> UdpSegment(Ipv4Address src, Ipv4Address dst, uint16_t port, size_t data) {
  wire::UdpRepr r{.src_port = 777, .dst_port = port, .payload_len = static_cast<uint16_t>(data)};
  std::vector<uint8_t> b(r.BufferLen());
  for (size_t i = 0; i < data; ++i) b[8 + i] = static_cast<uint8_t>(3 * i);
  r.Emit(b, src, dst);
  return b;
}

TEST(Udp, BadChecksumAndMalformedHeadersAreDroppedAndCounted) {
  Net net({{0, 0}, {10, 0}});
  Sink sink(net, 1, 9);
  Udp& udp = net.UdpOf(1);
  wire::Ipv4Repr ip;
  ip.src = net.Addr(0);
  ip.dst = net.Addr(1);
  ip.protocol = 17;
  auto inject = [&](const std::vector<uint8_t>& b) {
    udp.Receive(Packet::FromBytes(b), ip, *net.dev[1]);
  };
  const auto good = UdpSegment(ip.src, ip.dst, 9, 16);
  inject(good);
  ASSERT_EQ(sink.got.size(), 1u);
  EXPECT_EQ(sink.got[0].from_port, 777);

  auto corrupt = good;
  corrupt[12] ^= 0x40;  // one data bit
  inject(corrupt);
  // The pseudo-header covers the addresses: the same bytes "from" another
  // source fail too (RFC 768).
  wire::Ipv4Repr spoofed = ip;
  spoofed.src = Ipv4Address(10, 0, 0, 3);
  udp.Receive(Packet::FromBytes(good), spoofed, *net.dev[1]);
  EXPECT_EQ(udp.GetCounters().rx_bad_checksum, 2u);

  inject(std::vector<uint8_t>(good.begin(), good.begin() + 5));  // truncated header
  auto long_len = good;
  long_len[5] = static_cast<uint8_t>(long_len[5] + 10);  // Length past the IP payload
  inject(long_len);
  auto short_len = good;
  short_len[4] = 0;
  short_len[5] = 4;  // Length < 8
  inject(short_len);
  EXPECT_EQ(udp.GetCounters().rx_malformed, 3u);

  auto no_sum = good;  // checksum 0: "no checksum" (RFC 768), accepted
  no_sum[6] = no_sum[7] = 0;
  inject(no_sum);
  EXPECT_EQ(sink.got.size(), 2u);
  EXPECT_EQ(udp.GetCounters().rx, 2u);
}

TEST(Udp, BadChecksumInjectedAtTheIpv4EntryPointIsCountedByUdp) {
  Net net({{0, 0}, {10, 0}});
  Sink sink(net, 1, 9);
  auto seg = UdpSegment(net.Addr(0), net.Addr(1), 9, 10);
  seg[9] ^= 0xFF;
  wire::Ipv4Repr ip;
  ip.src = net.Addr(0);
  ip.dst = net.Addr(1);
  ip.protocol = 17;
  ip.payload_len = static_cast<uint16_t>(seg.size());
  std::vector<uint8_t> d(20);
  ip.Emit(d);
  d.insert(d.end(), seg.begin(), seg.end());
  net.Ip(1).Receive(*net.dev[1], Packet::FromBytes(d));
  EXPECT_EQ(net.Ip(1).GetCounters().rx, 1u);  // IPv4 header itself is fine
  EXPECT_EQ(net.UdpOf(1).GetCounters().rx_bad_checksum, 1u);
  EXPECT_TRUE(sink.got.empty());
}

}  // namespace
}  // namespace swarmnet
