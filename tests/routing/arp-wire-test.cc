// Tests for the ARP (RFC 826) view/repr.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "swarmnet/routing/wire/arp.h"

namespace swarmnet::wire {
namespace {

// Request: who has 10.0.0.2? tell 10.0.0.1 (at 00:00:00:00:00:01).
const std::vector<uint8_t> kRequest = {
    0x00, 0x01,                          // hardware type 1 (Ethernet)
    0x08, 0x00,                          // protocol type IPv4
    0x06, 0x04,                          // hlen 6, plen 4
    0x00, 0x01,                          // op 1 = request
    0x00, 0x00, 0x00, 0x00, 0x00, 0x01,  // sender hw
    10,   0,    0,    1,                 // sender ip
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00,  // target hw (unknown)
    10,   0,    0,    2,                 // target ip
};

ArpRepr RequestRepr() {
  return ArpRepr{.operation = ArpOperation::kRequest,
                 .sender_hw = Mac48Address::FromNodeIndex(0),
                 .sender_ip = Ipv4Address(10, 0, 0, 1),
                 .target_hw = Mac48Address(),
                 .target_ip = Ipv4Address(10, 0, 0, 2)};
}

TEST(ArpTest, EmitRequestIsByteExact) {
  std::vector<uint8_t> out(28, 0xCC);
  RequestRepr().Emit(out);
  EXPECT_EQ(out, kRequest);
}

TEST(ArpTest, SettersRewriteInPlace) {
  auto out = kRequest;
  auto v = ArpMutView::Check(out);
  ASSERT_TRUE(v);
  // Turn the request into its reply, field by field.
  v->SetOperation(static_cast<uint16_t>(ArpOperation::kReply));
  v->SetSenderHardwareAddress(Mac48Address::FromNodeIndex(1));
  v->SetSenderProtocolAddress(Ipv4Address(10, 0, 0, 2));
  v->SetTargetHardwareAddress(Mac48Address::FromNodeIndex(0));
  v->SetTargetProtocolAddress(Ipv4Address(10, 0, 0, 1));
  const ArpRepr reply{.operation = ArpOperation::kReply,
                      .sender_hw = Mac48Address::FromNodeIndex(1),
                      .sender_ip = Ipv4Address(10, 0, 0, 2),
                      .target_hw = Mac48Address::FromNodeIndex(0),
                      .target_ip = Ipv4Address(10, 0, 0, 1)};
  auto back = ArpRepr::Parse(*ArpView::Check(out));
  ASSERT_TRUE(back);
  EXPECT_EQ(*back, reply);
  std::vector<uint8_t> emitted(28, 0x5A);
  reply.Emit(emitted);
  EXPECT_EQ(emitted, out);
}

TEST(ArpTest, ParseRequest) {
  auto v = ArpView::Check(kRequest);
  ASSERT_TRUE(v);
  EXPECT_EQ(v->HardwareType(), 1);
  EXPECT_EQ(v->ProtocolType(), 0x0800);
  EXPECT_EQ(v->Operation(), 1);
  auto r = ArpRepr::Parse(*v);
  ASSERT_TRUE(r);
  EXPECT_EQ(*r, RequestRepr());
}

TEST(ArpTest, ReplyRoundTrip) {
  const ArpRepr reply{.operation = ArpOperation::kReply,
                      .sender_hw = *Mac48Address::Parse("02:aa:bb:cc:dd:ee"),
                      .sender_ip = Ipv4Address(10, 0, 0, 2),
                      .target_hw = Mac48Address::FromNodeIndex(0),
                      .target_ip = Ipv4Address(10, 0, 0, 1)};
  std::vector<uint8_t> out(reply.BufferLen());
  reply.Emit(out);
  EXPECT_EQ(out[7], 2);
  EXPECT_EQ(out[8], 0x02);
  EXPECT_EQ(out[13], 0xee);
  auto back = ArpRepr::Parse(*ArpView::Check(out));
  ASSERT_TRUE(back);
  EXPECT_EQ(*back, reply);
}

TEST(ArpTest, Errors) {
  EXPECT_EQ(ArpView::Check(std::span(kRequest).first(7)).error(), ParseError::kTruncated);
  EXPECT_EQ(ArpView::Check(std::span(kRequest).first(27)).error(), ParseError::kTruncated);
  auto p = kRequest;
  p[1] = 6;  // IEEE 802 hardware type: fields still fit, but not ours
  EXPECT_EQ(ArpRepr::Parse(*ArpView::Check(p)).error(), ParseError::kUnsupported);
  p = kRequest;
  p[3] = 0x06;  // protocol type 0x0806
  EXPECT_EQ(ArpRepr::Parse(*ArpView::Check(p)).error(), ParseError::kUnsupported);
  p = kRequest;
  p[7] = 3;  // RARP request (RFC 903)
  EXPECT_EQ(ArpRepr::Parse(*ArpView::Check(p)).error(), ParseError::kUnsupported);
  p = kRequest;
  p[4] = 8;  // hlen 8 needs 8 + 16 + 8 = 32 bytes
  EXPECT_EQ(ArpView::Check(p).error(), ParseError::kTruncated);
  p.resize(32, 0);
  ASSERT_TRUE(ArpView::Check(p));
  EXPECT_EQ(ArpRepr::Parse(*ArpView::Check(p)).error(), ParseError::kUnsupported);
}

}  // namespace
}  // namespace swarmnet::wire
