// Tests for the UDP header view/repr and its pseudo-header checksum.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "swarmnet/routing/wire/udp.h"

namespace swarmnet::wire {
namespace {

const Ipv4Address kSrc(192, 168, 0, 1);
const Ipv4Address kDst(192, 168, 0, 199);

// 1234 -> 5678, payload "swarm". Checksum worked by hand (RFC 768/1071):
// pseudo-header c0a8 + 0001 + c0a8 + 00c7 + 0011 + 000d, header 04d2 + 162e +
// 000d + 0000, data 7377 + 6172 + 6d00 (odd byte padded) = 0x1df2c, folded
// 0xdf2e; checksum ~0xdf2e = 0x20d1. tshark agrees (routing-pcap-tshark-test).
const std::vector<uint8_t> kDatagram = {0x04, 0xd2, 0x16, 0x2e, 0x00, 0x0d, 0x20,
                                        0xd1, 's',  'w',  'a',  'r',  'm'};

TEST(UdpTest, EmitIsByteExact) {
  std::vector<uint8_t> out(13, 0);
  std::copy(kDatagram.begin() + 8, kDatagram.end(), out.begin() + 8);  // payload first
  const UdpRepr r{.src_port = 1234, .dst_port = 5678, .payload_len = 5};
  EXPECT_EQ(r.BufferLen(), 13u);
  r.Emit(out, kSrc, kDst);
  EXPECT_EQ(out, kDatagram);
}

TEST(UdpTest, EmitOverGarbageAndSettersRoundTrip) {
  // Emit writes the header through the view's setters; whatever the header
  // octets held before does not show.
  std::vector<uint8_t> out(13, 0xEE);
  std::copy(kDatagram.begin() + 8, kDatagram.end(), out.begin() + 8);
  const UdpRepr r{.src_port = 1234, .dst_port = 5678, .payload_len = 5};
  r.Emit(out, kSrc, kDst);
  EXPECT_EQ(out, kDatagram);
  // Rewritten in place through a mutable view, then re-checksummed.
  auto v = UdpMutView::Check(out);
  ASSERT_TRUE(v);
  v->SetSourcePort(53);
  v->SetDestinationPort(9);
  EXPECT_FALSE(v->ChecksumValid(kSrc, kDst));
  v->FillChecksum(kSrc, kDst);
  EXPECT_TRUE(v->ChecksumValid(kSrc, kDst));
  const UdpRepr changed{.src_port = 53, .dst_port = 9, .payload_len = 5};
  auto back = UdpRepr::Parse(*UdpView::Check(out), kSrc, kDst);
  ASSERT_TRUE(back);
  EXPECT_EQ(*back, changed);
  std::vector<uint8_t> emitted = out;
  changed.Emit(emitted, kSrc, kDst);
  EXPECT_EQ(emitted, out);  // the setters write what Emit writes
}

TEST(UdpTest, ParseAndRoundTrip) {
  auto v = UdpView::Check(kDatagram);
  ASSERT_TRUE(v);
  EXPECT_EQ(v->SourcePort(), 1234);
  EXPECT_EQ(v->DestinationPort(), 5678);
  EXPECT_EQ(v->Length(), 13);
  EXPECT_EQ(v->Checksum(), 0x20d1);
  EXPECT_TRUE(v->ChecksumValid(kSrc, kDst));
  ASSERT_EQ(v->Payload().size(), 5u);
  EXPECT_EQ(v->Payload()[0], 's');
  auto r = UdpRepr::Parse(*v, kSrc, kDst);
  ASSERT_TRUE(r);
  EXPECT_EQ(*r, (UdpRepr{.src_port = 1234, .dst_port = 5678, .payload_len = 5}));
}

TEST(UdpTest, ChecksumMismatch) {
  auto d = kDatagram;
  d[12] ^= 0x01;  // flip a payload bit
  auto v = UdpView::Check(d);
  ASSERT_TRUE(v);
  EXPECT_EQ(UdpRepr::Parse(*v, kSrc, kDst).error(), ParseError::kBadChecksum);
  EXPECT_TRUE(UdpRepr::Parse(*v, kSrc, kDst, ChecksumMode::kIgnore));
  // The pseudo-header matters: the right bytes from the wrong source fail.
  EXPECT_EQ(UdpRepr::Parse(*UdpView::Check(kDatagram), Ipv4Address(192, 168, 0, 2), kDst).error(),
            ParseError::kBadChecksum);
}

TEST(UdpTest, ZeroChecksumMeansNone) {
  auto d = kDatagram;
  d[6] = d[7] = 0;
  d[12] ^= 0xFF;  // even corrupted data is accepted: there is no checksum
  EXPECT_TRUE(UdpRepr::Parse(*UdpView::Check(d), kSrc, kDst));
}

TEST(UdpTest, ComputedZeroIsSentAsAllOnes) {
  // Choose the payload word so the checksum computes to 0x0000: with the
  // checksum field 0 the sum of everything else must be 0xFFFF. Start from a
  // 2-byte payload of zero, compute the sum S, then set the payload to
  // 0xFFFF - S (ones' complement subtraction).
  std::vector<uint8_t> d(10, 0);
  UdpRepr r{.src_port = 1, .dst_port = 2, .payload_len = 2};
  InternetChecksum s;
  AddUdpPseudoHeader(s, kSrc, kDst, 10);
  s.AddU16(1);
  s.AddU16(2);
  s.AddU16(10);
  const auto fill = static_cast<uint16_t>(0xFFFF - s.Sum());
  d[8] = static_cast<uint8_t>(fill >> 8);
  d[9] = static_cast<uint8_t>(fill);
  r.Emit(d, kSrc, kDst);
  EXPECT_EQ(d[6], 0xFF);
  EXPECT_EQ(d[7], 0xFF);
  EXPECT_TRUE(UdpView::Check(d)->ChecksumValid(kSrc, kDst));
  EXPECT_TRUE(UdpRepr::Parse(*UdpView::Check(d), kSrc, kDst));
}

TEST(UdpTest, CheckErrors) {
  EXPECT_EQ(UdpView::Check(std::span(kDatagram).first(7)).error(), ParseError::kTruncated);
  EXPECT_EQ(UdpView::Check(std::span(kDatagram).first(12)).error(), ParseError::kTruncated);
  auto d = kDatagram;
  d[5] = 7;  // Length < 8
  EXPECT_EQ(UdpView::Check(d).error(), ParseError::kMalformed);
  d[5] = 8;  // header only: valid, empty payload
  auto v = UdpView::Check(d);
  ASSERT_TRUE(v);
  EXPECT_TRUE(v->Payload().empty());
  d = kDatagram;
  d.push_back(0xEE);  // trailing bytes past Length are not UDP's
  EXPECT_EQ(UdpView::Check(d)->Bytes().size(), 13u);
  EXPECT_TRUE(UdpRepr::Parse(*UdpView::Check(d), kSrc, kDst));
}

}  // namespace
}  // namespace swarmnet::wire
