// Property test for every network-layer parser: random and mutated inputs
// must never crash or read out of bounds (run this under
// -fsanitize=address,undefined), and whatever parses must survive
// Emit -> Check -> Parse unchanged.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "swarmnet/routing/wire/arp.h"
#include "swarmnet/routing/wire/dsr-header.h"
#include "swarmnet/routing/wire/ipv4.h"
#include "swarmnet/routing/wire/udp.h"

namespace swarmnet::wire {
namespace {

const Ipv4Address kSrc(10, 0, 0, 1);
const Ipv4Address kDst(10, 0, 0, 9);

struct Counts {
  int ipv4 = 0, udp = 0, arp = 0, dsr = 0;
};

// Copies into an exactly-sized heap buffer so ASan flags any read past it.
std::vector<uint8_t> Exact(std::span<const uint8_t> s) { return {s.begin(), s.end()}; }

void FuzzUdp(std::span<const uint8_t> in, Counts& c) {
  const auto bytes = Exact(in);
  auto v = UdpView::Check(bytes);
  if (!v) return;
  (void)v->Payload();
  (void)UdpRepr::Parse(*v, kSrc, kDst);
  auto r = UdpRepr::Parse(*v, kSrc, kDst, ChecksumMode::kIgnore);
  ASSERT_TRUE(r);
  ++c.udp;
  std::vector<uint8_t> out(r->BufferLen());
  std::copy(v->Payload().begin(), v->Payload().end(), out.begin() + 8);
  r->Emit(out, kSrc, kDst);
  auto back = UdpRepr::Parse(*UdpView::Check(out), kSrc, kDst);
  ASSERT_TRUE(back);
  ASSERT_EQ(*back, *r);
}

void FuzzDsr(std::span<const uint8_t> in, Counts& c) {
  const auto bytes = Exact(in);
  auto v = DsrHeaderView::Check(bytes);
  if (!v) return;
  for (const DsrOptionView o : v->Options()) {
    (void)o.Data();
    (void)ParseDsrOption(o);
  }
  if (v->NextHeader() == ip_protocol::kUdp) FuzzUdp(v->Payload(), c);
  auto r = DsrHeaderRepr::Parse(*v);
  if (!r) return;
  ++c.dsr;
  std::vector<uint8_t> out(r->BufferLen());
  r->Emit(out);
  auto back = DsrHeaderRepr::Parse(*DsrHeaderView::Check(out));
  ASSERT_TRUE(back);
  ASSERT_EQ(*back, *r);
}

void FuzzArp(std::span<const uint8_t> in, Counts& c) {
  const auto bytes = Exact(in);
  auto v = ArpView::Check(bytes);
  if (!v) return;
  (void)v->TargetProtocolAddress();
  auto r = ArpRepr::Parse(*v);
  if (!r) return;
  ++c.arp;
  std::vector<uint8_t> out(r->BufferLen());
  r->Emit(out);
  ASSERT_EQ(*ArpRepr::Parse(*ArpView::Check(out)), *r);
}

void FuzzIpv4(std::span<const uint8_t> in, Counts& c) {
  const auto bytes = Exact(in);
  auto v = Ipv4View::Check(bytes);
  if (!v) return;
  (void)v->Options();
  (void)Ipv4Repr::Parse(*v);
  auto r = Ipv4Repr::Parse(*v, ChecksumMode::kIgnore);
  if (!r) return;
  ++c.ipv4;
  std::vector<uint8_t> out(r->TotalLen());
  r->Emit(out);
  auto back = Ipv4Repr::Parse(*Ipv4View::Check(out));
  ASSERT_TRUE(back);
  ASSERT_EQ(*back, *r);
  // Whatever the IP header says, try the payload as each upper layer.
  FuzzUdp(v->Payload(), c);
  FuzzDsr(v->Payload(), c);
}

void FuzzAll(std::span<const uint8_t> bytes, Counts& c) {
  FuzzIpv4(bytes, c);
  FuzzUdp(bytes, c);
  FuzzArp(bytes, c);
  FuzzDsr(bytes, c);
}

// Valid packets to mutate, so the fuzzer reaches the deep paths.
std::vector<std::vector<uint8_t>> Seeds() {
  std::vector<std::vector<uint8_t>> seeds;
  const Ipv4Address n1(10, 0, 0, 1), n2(10, 0, 0, 2), n3(10, 0, 0, 3);
  const DsrHeaderRepr dsr{
      .next_header = ip_protocol::kUdp,
      .options = {
          DsrRouteRequestRepr{.identification = 1, .target = n3, .addresses = {n1, n2}},
          DsrRouteReplyRepr{.addresses = {n1, n2, n3}},
          DsrRouteErrorRepr{.error_source = n2, .error_destination = n1, .unreachable_node = n3},
          DsrPad1Repr{}, DsrAckRequestRepr{.identification = 2},
          DsrAckRepr{.identification = 2, .ack_source = n2, .ack_destination = n1},
          DsrSourceRouteRepr{.segments_left = 1, .addresses = {n2}}, DsrPadNRepr{.data_len = 2}}};
  const UdpRepr udp{.src_port = 9, .dst_port = 9, .payload_len = 4};
  const Ipv4Repr ip{.src = kSrc,
                    .dst = kDst,
                    .protocol = ip_protocol::kDsr,
                    .payload_len = static_cast<uint16_t>(dsr.BufferLen() + udp.BufferLen())};
  std::vector<uint8_t> p(ip.TotalLen(), 0x5A);
  ip.Emit(p);
  dsr.Emit(std::span(p).subspan(20));
  udp.Emit(std::span(p).subspan(20 + dsr.BufferLen()), kSrc, kDst);
  seeds.push_back(p);
  seeds.emplace_back(p.begin() + 20, p.end());                    // DSR + UDP
  seeds.emplace_back(p.begin() + 20 + dsr.BufferLen(), p.end());  // UDP
  std::vector<uint8_t> arp(28);
  ArpRepr{.sender_ip = n1, .target_ip = n2}.Emit(arp);
  seeds.push_back(arp);
  return seeds;
}

TEST(RoutingWireFuzzTest, RandomBytes) {
  std::mt19937 rng(20240601);
  std::uniform_int_distribution<size_t> len(0, 128);
  Counts c;
  std::vector<uint8_t> buf;
  for (int i = 0; i < 200000; ++i) {
    buf.resize(len(rng));
    for (auto& b : buf) b = static_cast<uint8_t>(rng());
    // Bias some inputs towards plausible headers so checks pass more often.
    if (buf.size() >= 20 && i % 4 == 1) {
      buf[0] = 0x45;
      buf[2] = 0;
      buf[3] = static_cast<uint8_t>(buf.size() - rng() % 4);
      buf[6] &= 0x40;  // no fragments
      buf[7] = 0;
    } else if (buf.size() >= 8 && i % 4 == 3) {
      buf[4] = 0;
      buf[5] = static_cast<uint8_t>(buf.size() - rng() % 4);
    } else if (buf.size() >= 4 && i % 4 == 2) {
      buf[1] = 0;
      buf[2] = 0;
      buf[3] = static_cast<uint8_t>(buf.size() - 4);
    }
    FuzzAll(buf, c);
    if (HasFatalFailure()) return;
  }
  // The generators must actually exercise the parsers.
  EXPECT_GT(c.ipv4, 1000);
  EXPECT_GT(c.udp, 1000);
  EXPECT_GT(c.dsr, 100);
}

TEST(RoutingWireFuzzTest, MutatedValidPackets) {
  const auto seeds = Seeds();
  // Sanity: each seed parses before mutation.
  Counts base;
  for (const auto& s : seeds) FuzzAll(s, base);
  EXPECT_GE(base.ipv4, 1);
  EXPECT_GE(base.dsr, 2);
  EXPECT_GE(base.udp, 3);
  EXPECT_GE(base.arp, 1);

  std::mt19937 rng(99);
  Counts c;
  for (int i = 0; i < 200000; ++i) {
    auto p = seeds[i % seeds.size()];
    const int flips = 1 + static_cast<int>(rng() % 3);
    for (int f = 0; f < flips; ++f) {
      p[rng() % p.size()] ^= static_cast<uint8_t>(1 + rng() % 255);
    }
    if (i % 5 == 0) p.resize(rng() % (p.size() + 1));  // truncation
    FuzzAll(p, c);
    if (HasFatalFailure()) return;
  }
  EXPECT_GT(c.dsr, 1000);
  EXPECT_GT(c.arp, 1000);
}

}  // namespace
}  // namespace swarmnet::wire
