// Tests for the Internet checksum, Ipv4Address and the IPv4 header view/repr.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <random>
#include <unordered_set>
#include <vector>

#include "swarmnet/core/ipv4-address.h"
#include "swarmnet/routing/wire/internet-checksum.h"
#include "swarmnet/routing/wire/ipv4.h"

namespace swarmnet::wire {
namespace {

// ---- Internet checksum ----

TEST(InternetChecksumTest, Rfc1071WorkedExample) {
  // RFC 1071 §3: bytes 00 01 f2 03 f4 f5 f6 f7 sum to 2ddf0, folded ddf2;
  // the checksum is its complement 220d.
  const std::array<uint8_t, 8> data = {0x00, 0x01, 0xf2, 0x03, 0xf4, 0xf5, 0xf6, 0xf7};
  InternetChecksum c;
  c.Add(data);
  EXPECT_EQ(c.Sum(), 0xddf2);
  EXPECT_EQ(c.Finish(), 0x220d);
  EXPECT_EQ(ComputeInternetChecksum(data), 0x220d);
}

TEST(InternetChecksumTest, PiecewiseEqualsWholeForAnySplit) {
  // RFC 1071 §2(B): the sum does not depend on how the data is split, even at
  // odd offsets.
  std::vector<uint8_t> data(37);
  std::mt19937 rng(7);
  for (auto& b : data) b = static_cast<uint8_t>(rng());
  const uint16_t whole = ComputeInternetChecksum(data);
  for (size_t a = 0; a <= data.size(); ++a) {
    for (size_t b = a; b <= data.size(); b += 3) {
      InternetChecksum c;
      c.Add(std::span(data).first(a));
      c.Add(std::span(data).subspan(a, b - a));
      c.Add(std::span(data).subspan(b));
      ASSERT_EQ(c.Finish(), whole) << a << " " << b;
    }
  }
}

TEST(InternetChecksumTest, OddLengthPadsWithZero) {
  // RFC 1071 §4.1: a trailing byte is the high byte of a zero-padded word.
  const std::array<uint8_t, 3> odd = {0x12, 0x34, 0x56};
  const std::array<uint8_t, 4> padded = {0x12, 0x34, 0x56, 0x00};
  EXPECT_EQ(ComputeInternetChecksum(odd), ComputeInternetChecksum(padded));
  EXPECT_EQ(ComputeInternetChecksum(odd), static_cast<uint16_t>(~(0x1234 + 0x5600)));
}

TEST(InternetChecksumTest, Rfc1624IncrementalExample) {
  // RFC 1624 §4: HC = 0xDD2F, m = 0x5555, m' = 0x3285. Eqn. 3 gives 0x0000
  // (eqn. 2 of RFC 1141 would wrongly give 0xFFFF).
  EXPECT_EQ(IncrementalChecksumUpdate(0xDD2F, 0x5555, 0x3285), 0x0000);
}

// ---- Ipv4Address ----

TEST(Ipv4AddressTest, ParsePrintAndBytes) {
  auto a = Ipv4Address::Parse("192.168.0.199");
  ASSERT_TRUE(a);
  EXPECT_EQ(a->ToUint32(), 0xC0A800C7u);
  EXPECT_EQ(*a, Ipv4Address(192, 168, 0, 199));
  EXPECT_EQ(a->ToString(), "192.168.0.199");
  std::array<uint8_t, 4> b{};
  a->CopyTo(b.data());
  EXPECT_EQ(b, (std::array<uint8_t, 4>{0xC0, 0xA8, 0x00, 0xC7}));
  EXPECT_EQ(Ipv4Address::FromBytes(b.data()), *a);
  EXPECT_EQ(Ipv4Address::Parse("0.0.0.0")->ToString(), "0.0.0.0");
  EXPECT_EQ(*Ipv4Address::Parse("255.255.255.255"), Ipv4Address::Broadcast());
}

TEST(Ipv4AddressTest, ParseRejectsBadText) {
  for (const char* bad : {"", "1.2.3", "1.2.3.4.5", "256.1.1.1", "1.2.3.4 ", " 1.2.3.4", "1..2.3",
                          "a.b.c.d", "1.2.3.-4", "01.2.3.4", "1.2.3.1000", "1.2.3.4."}) {
    auto r = Ipv4Address::Parse(bad);
    ASSERT_FALSE(r) << bad;
    EXPECT_EQ(r.error(), ParseError::kMalformed);
  }
}

TEST(Ipv4AddressTest, MasksAndSubnetBroadcast) {
  const Ipv4Mask m24 = Ipv4Mask::FromPrefixLength(24);
  EXPECT_EQ(m24.ToUint32(), 0xFFFFFF00u);
  EXPECT_EQ(m24.PrefixLength(), 24u);
  EXPECT_EQ(Ipv4Mask::FromPrefixLength(0).ToUint32(), 0u);
  EXPECT_EQ(Ipv4Mask::FromPrefixLength(32).ToUint32(), 0xFFFFFFFFu);
  EXPECT_EQ(Ipv4Mask::FromPrefixLength(20).ToUint32(), 0xFFFFF000u);  // 255.255.240.0
  EXPECT_EQ(Ipv4Mask::FromUint32(0xFFFFF000u)->PrefixLength(), 20u);
  EXPECT_FALSE(Ipv4Mask::FromUint32(0xFF00FF00u));

  const Ipv4Address a(10, 1, 2, 3);
  EXPECT_EQ(a.Network(m24), Ipv4Address(10, 1, 2, 0));
  EXPECT_EQ(a.SubnetBroadcast(m24), Ipv4Address(10, 1, 2, 255));
  EXPECT_EQ(a.SubnetBroadcast(Ipv4Mask::FromPrefixLength(20)), Ipv4Address(10, 1, 15, 255));
  EXPECT_TRUE(Ipv4Address(10, 1, 2, 255).IsSubnetBroadcast(m24));
  EXPECT_FALSE(a.IsSubnetBroadcast(m24));
  EXPECT_TRUE(a.IsInSameSubnet(Ipv4Address(10, 1, 2, 200), m24));
  EXPECT_FALSE(a.IsInSameSubnet(Ipv4Address(10, 1, 3, 1), m24));
  EXPECT_TRUE(Ipv4Address::Broadcast().IsBroadcast());
  EXPECT_TRUE(Ipv4Address(224, 0, 0, 1).IsMulticast());
  EXPECT_FALSE(Ipv4Address(223, 255, 255, 255).IsMulticast());
}

TEST(Ipv4AddressTest, OrderingAndHash) {
  EXPECT_LT(Ipv4Address(10, 0, 0, 1), Ipv4Address(10, 0, 0, 2));
  EXPECT_LT(Ipv4Address(9, 255, 255, 255), Ipv4Address(10, 0, 0, 0));
  std::unordered_set<Ipv4Address> s{Ipv4Address(1, 2, 3, 4), Ipv4Address(1, 2, 3, 4),
                                    Ipv4Address(4, 3, 2, 1)};
  EXPECT_EQ(s.size(), 2u);
}

// ---- IPv4 header ----

// The example header from Wikipedia "Internet checksum"/"IPv4 header checksum":
// 4500 0073 0000 4000 4011 b861 c0a8 0001 c0a8 00c7, i.e. total length 115,
// DF, TTL 64, UDP, 192.168.0.1 -> 192.168.0.199, checksum 0xb861.
std::vector<uint8_t> WikipediaPacket() {
  std::vector<uint8_t> p = {0x45, 0x00, 0x00, 0x73, 0x00, 0x00, 0x40, 0x00, 0x40, 0x11,
                            0xb8, 0x61, 0xc0, 0xa8, 0x00, 0x01, 0xc0, 0xa8, 0x00, 0xc7};
  p.resize(0x73, 0xAB);  // 95 payload bytes
  return p;
}

TEST(Ipv4Test, KnownHeaderChecksum) {
  auto p = WikipediaPacket();
  p[10] = p[11] = 0;
  EXPECT_EQ(ComputeInternetChecksum(std::span(p).first(20)), 0xb861);
}

TEST(Ipv4Test, ParseKnownHeader) {
  const auto p = WikipediaPacket();
  auto v = Ipv4View::Check(p);
  ASSERT_TRUE(v);
  EXPECT_EQ(v->Version(), 4);
  EXPECT_EQ(v->HeaderLen(), 20u);
  EXPECT_EQ(v->TotalLen(), 115);
  EXPECT_TRUE(v->DontFragment());
  EXPECT_FALSE(v->MoreFragments());
  EXPECT_EQ(v->Ttl(), 64);
  EXPECT_EQ(v->Protocol(), ip_protocol::kUdp);
  EXPECT_EQ(v->HeaderChecksum(), 0xb861);
  EXPECT_TRUE(v->ChecksumValid());
  EXPECT_EQ(v->Payload().size(), 95u);
  auto r = Ipv4Repr::Parse(*v);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->src, Ipv4Address(192, 168, 0, 1));
  EXPECT_EQ(r->dst, Ipv4Address(192, 168, 0, 199));
  EXPECT_EQ(r->payload_len, 95);
  EXPECT_TRUE(r->dont_fragment);
}

TEST(Ipv4Test, EmitIsByteExact) {
  const Ipv4Repr r{.src = Ipv4Address(192, 168, 0, 1),
                   .dst = Ipv4Address(192, 168, 0, 199),
                   .protocol = ip_protocol::kUdp,
                   .ttl = 64,
                   .identification = 0,
                   .dont_fragment = true,
                   .payload_len = 95};
  std::array<uint8_t, 20> out{};
  r.Emit(out);
  const auto expected = WikipediaPacket();
  EXPECT_TRUE(std::equal(out.begin(), out.end(), expected.begin()));
}

TEST(Ipv4Test, EmitDscpEcnAndRoundTrip) {
  const Ipv4Repr r{.src = Ipv4Address(10, 0, 0, 1),
                   .dst = Ipv4Address(10, 0, 0, 255),
                   .protocol = ip_protocol::kDsr,
                   .ttl = 1,
                   .dscp = 46,  // EF, RFC 3246
                   .ecn = 1,
                   .identification = 0xBEEF,
                   .payload_len = 3};
  std::vector<uint8_t> out(r.TotalLen());
  r.Emit(out);
  EXPECT_EQ(out[1], (46 << 2) | 1);  // 0xB9
  EXPECT_EQ(out[4], 0xBE);
  EXPECT_EQ(out[5], 0xEF);
  EXPECT_EQ(out[6], 0x00);
  auto v = Ipv4View::Check(out);
  ASSERT_TRUE(v);
  auto back = Ipv4Repr::Parse(*v);
  ASSERT_TRUE(back);
  EXPECT_EQ(*back, r);
}

TEST(Ipv4Test, OptionsAreSkipped) {
  // IHL 6: one 4-byte option word (NOP NOP NOP EOL), RFC 791 §3.1.
  std::vector<uint8_t> p = {0x46, 0x00, 0x00, 0x1a, 0x12, 0x34, 0x00, 0x00, 0x20,
                            0x11, 0x00, 0x00, 10,   0,    0,    1,    10,   0,
                            0,    2,    1,    1,    1,    0,    0xAA, 0xBB};
  const uint16_t c = ComputeInternetChecksum(std::span(p).first(24));
  p[10] = static_cast<uint8_t>(c >> 8);
  p[11] = static_cast<uint8_t>(c);
  auto v = Ipv4View::Check(p);
  ASSERT_TRUE(v);
  EXPECT_EQ(v->HeaderLen(), 24u);
  EXPECT_EQ(v->Options().size(), 4u);
  ASSERT_EQ(v->Payload().size(), 2u);
  EXPECT_EQ(v->Payload()[0], 0xAA);
  auto r = Ipv4Repr::Parse(*v);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->payload_len, 2);
  EXPECT_EQ(r->BufferLen(), 20u);  // re-emitted without options
}

TEST(Ipv4Test, BadChecksum) {
  auto p = WikipediaPacket();
  p[8] = 63;  // TTL changed, checksum not updated
  auto v = Ipv4View::Check(p);
  ASSERT_TRUE(v);
  EXPECT_FALSE(v->ChecksumValid());
  auto r = Ipv4Repr::Parse(*v);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error(), ParseError::kBadChecksum);
  EXPECT_TRUE(Ipv4Repr::Parse(*v, ChecksumMode::kIgnore));
}

// Re-checksums a header after editing it.
void FixHeaderChecksum(std::vector<uint8_t>& p) {
  const size_t ihl = size_t{p[0] & 0x0Fu} * 4;
  p[10] = p[11] = 0;
  const uint16_t c = ComputeInternetChecksum(std::span(p).first(std::min(ihl, p.size())));
  p[10] = static_cast<uint8_t>(c >> 8);
  p[11] = static_cast<uint8_t>(c);
}

TEST(Ipv4Test, CheckErrors) {
  const auto good = WikipediaPacket();
  // Shorter than the fixed header.
  EXPECT_EQ(Ipv4View::Check(std::span(good).first(19)).error(), ParseError::kTruncated);
  EXPECT_EQ(Ipv4View::Check({}).error(), ParseError::kTruncated);
  // Total length (115) beyond the buffer.
  EXPECT_EQ(Ipv4View::Check(std::span(good).first(114)).error(), ParseError::kTruncated);
  // Version 6.
  auto p = good;
  p[0] = 0x65;
  EXPECT_EQ(Ipv4View::Check(p).error(), ParseError::kUnsupported);
  // IHL 4 < 5.
  p = good;
  p[0] = 0x44;
  EXPECT_EQ(Ipv4View::Check(p).error(), ParseError::kMalformed);
  // IHL 15 (60 bytes) > total length 40.
  p = good;
  p[0] = 0x4F;
  p[2] = 0;
  p[3] = 40;
  EXPECT_EQ(Ipv4View::Check(p).error(), ParseError::kMalformed);
  // Total length 19 < IHL*4.
  p = good;
  p[3] = 19;
  EXPECT_EQ(Ipv4View::Check(p).error(), ParseError::kMalformed);
  // Extra link-layer padding beyond total length is excluded from the view.
  p = good;
  p.push_back(0);
  auto v = Ipv4View::Check(p);
  ASSERT_TRUE(v);
  EXPECT_EQ(v->Bytes().size(), 115u);
}

TEST(Ipv4Test, FragmentsUnsupported) {
  auto p = WikipediaPacket();
  p[6] = 0x20;  // MF
  FixHeaderChecksum(p);
  EXPECT_EQ(Ipv4Repr::Parse(*Ipv4View::Check(p)).error(), ParseError::kUnsupported);
  p = WikipediaPacket();
  p[6] = 0x40;
  p[7] = 0x01;  // DF with offset 1 (8 octets)
  FixHeaderChecksum(p);
  auto v = Ipv4View::Check(p);
  ASSERT_TRUE(v);
  EXPECT_EQ(v->FragmentOffset(), 1);
  EXPECT_EQ(Ipv4Repr::Parse(*v).error(), ParseError::kUnsupported);
}

TEST(Ipv4Test, DecrementTtlMatchesFullRecompute) {
  std::mt19937 rng(42);
  for (int i = 0; i < 2000; ++i) {
    Ipv4Repr r{.src = Ipv4Address(static_cast<uint32_t>(rng())),
               .dst = Ipv4Address(static_cast<uint32_t>(rng())),
               .protocol = static_cast<uint8_t>(rng()),
               .ttl = static_cast<uint8_t>(2 + rng() % 254),
               .identification = static_cast<uint16_t>(rng()),
               .payload_len = 0};
    std::vector<uint8_t> p(20);
    r.Emit(p);
    auto v = Ipv4MutView::Check(p);
    ASSERT_TRUE(v);
    ASSERT_TRUE(v->DecrementTtl());
    EXPECT_TRUE(v->ChecksumValid());
    --r.ttl;
    std::vector<uint8_t> expected(20);
    r.Emit(expected);
    ASSERT_EQ(p, expected) << i;  // the incremental checksum is the full one
  }
  for (const uint8_t ttl : {0, 1}) {
    std::vector<uint8_t> p(20);
    Ipv4Repr{.ttl = ttl}.Emit(p);
    const auto before = p;
    EXPECT_FALSE(Ipv4MutView::Check(p)->DecrementTtl());
    EXPECT_EQ(p, before);  // nothing changed
  }
}

TEST(Ipv4Test, EmitWritesEveryOctetThroughTheSetters) {
  // Emit into bytes that hold garbage (Packet::Prepend's head room is not
  // cleared): every octet, reserved flag included, must come out right.
  const Ipv4Repr r{.src = Ipv4Address(192, 168, 0, 1),
                   .dst = Ipv4Address(192, 168, 0, 199),
                   .protocol = ip_protocol::kUdp,
                   .ttl = 64,
                   .dont_fragment = true,
                   .payload_len = 95};
  for (const uint8_t fill : {0x00, 0xFF, 0xA5}) {
    std::vector<uint8_t> out(20, fill);
    r.Emit(out);
    const auto expected = WikipediaPacket();
    EXPECT_TRUE(std::equal(out.begin(), out.end(), expected.begin())) << int{fill};
  }
}

TEST(Ipv4Test, SettersRoundTripThroughParse) {
  auto p = WikipediaPacket();
  auto v = Ipv4MutView::Check(p);
  ASSERT_TRUE(v);
  v->SetDscp(46);
  v->SetEcn(2);
  v->SetIdentification(0x1234);
  v->SetDontFragment(false);
  v->SetTtl(7);
  v->SetProtocol(ip_protocol::kDsr);
  v->SetSource(Ipv4Address(10, 0, 0, 1));
  v->SetDestination(Ipv4Address(10, 0, 0, 2));
  EXPECT_FALSE(v->ChecksumValid());  // the setters leave the checksum alone
  v->FillChecksum();
  EXPECT_TRUE(v->ChecksumValid());
  const Ipv4Repr expected{.src = Ipv4Address(10, 0, 0, 1),
                          .dst = Ipv4Address(10, 0, 0, 2),
                          .protocol = ip_protocol::kDsr,
                          .ttl = 7,
                          .dscp = 46,
                          .ecn = 2,
                          .identification = 0x1234,
                          .dont_fragment = false,
                          .payload_len = 95};
  auto back = Ipv4Repr::Parse(*Ipv4View::Check(p));
  ASSERT_TRUE(back);
  EXPECT_EQ(*back, expected);
  // The same header from Emit: the setters write what Emit writes.
  std::vector<uint8_t> emitted(20);
  expected.Emit(emitted);
  EXPECT_TRUE(std::equal(emitted.begin(), emitted.end(), p.begin()));
  // Fragment fields, which Emit never sets.
  v->SetMoreFragments(true);
  v->SetFragmentOffset(0x1FFF);
  EXPECT_TRUE(v->MoreFragments());
  EXPECT_FALSE(v->DontFragment());
  EXPECT_EQ(v->FragmentOffset(), 0x1FFF);
  v->ClearFlags();
  EXPECT_FALSE(v->MoreFragments());
  EXPECT_EQ(v->FragmentOffset(), 0x1FFF);  // the offset is not a flag
}

}  // namespace
}  // namespace swarmnet::wire
