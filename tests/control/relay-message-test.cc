// Wire format of the relay distress request and ack (issue #15).
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <vector>

#include "swarmnet/control/wire/relay-message.h"

namespace swarmnet::wire {
namespace {

RelayMessageRepr Sample() {
  RelayMessageRepr m;
  m.type = RelayMessageType::kRequest;
  m.reasons = kRelayReasonLinkLoss | kRelayReasonDiscovery;
  m.vehicle = 3;
  m.sequence = 0x01020304;
  m.position = {12.345, -0.5};
  m.sent = NanoSeconds(0x0102030405060708);
  return m;
}

TEST(RelayMessage, EmitsTheDocumentedBytes) {
  std::array<uint8_t, 28> b{};
  Sample().Emit(b);
  const std::array<uint8_t, 28> expected{
      1,    1,    0,    3,    0, 0, 0, 3,   // version, type, reasons, vehicle
      1,    2,    3,    4,                  // sequence
      0,    0,    0x30, 0x39,               // x = 12345 mm
      0xff, 0xff, 0xfe, 0x0c,               // y = -500 mm
      1,    2,    3,    4,    5, 6, 7, 8};  // sent ns
  EXPECT_EQ(b, expected);
  auto v = RelayMessageView::Check(b);
  ASSERT_TRUE(v);
  EXPECT_EQ(v->XMm(), 12345);
  EXPECT_EQ(v->YMm(), -500);
  EXPECT_EQ(v->Sequence(), 0x01020304u);
}

TEST(RelayMessage, RoundTripsRequestAndAck) {
  for (auto type : {RelayMessageType::kRequest, RelayMessageType::kAck}) {
    RelayMessageRepr m = Sample();
    m.type = type;
    std::vector<uint8_t> b(RelayMessageRepr::BufferLen());
    m.Emit(b);
    auto back = RelayMessageRepr::Parse(b);
    ASSERT_TRUE(back);
    EXPECT_EQ(*back, m);
    std::vector<uint8_t> again(b.size());
    back->Emit(again);
    EXPECT_EQ(again, b);
  }
}

TEST(RelayMessage, RoundTripsEveryReasonBitAndTheirUnion) {
  // Bits 2 (articulation) and 3 (SNR margin) came with issue #15's further
  // criteria: each alone and all four together survive Emit and Parse, and
  // sit in the documented octet (3, the low byte of the big-endian field).
  for (uint16_t reasons : {kRelayReasonLinkLoss, kRelayReasonDiscovery, kRelayReasonArticulation,
                           kRelayReasonSnrMargin, kRelayReasonsKnown}) {
    RelayMessageRepr m = Sample();
    m.reasons = reasons;
    std::vector<uint8_t> b(RelayMessageRepr::BufferLen());
    m.Emit(b);
    EXPECT_EQ(b[2], 0);
    EXPECT_EQ(b[3], reasons);
    auto back = RelayMessageRepr::Parse(b);
    ASSERT_TRUE(back);
    EXPECT_EQ(back->reasons, reasons);
    EXPECT_EQ(*back, m);
  }
  EXPECT_EQ(kRelayReasonsKnown, 15);
  RelayMessageRepr m = Sample();
  m.reasons = 16;
  std::vector<uint8_t> b(RelayMessageRepr::BufferLen());
  EXPECT_THROW(m.Emit(b), std::invalid_argument);
}

TEST(RelayMessage, RejectsWhatTheFormatForbids) {
  std::vector<uint8_t> good(28);
  Sample().Emit(good);
  auto parse = [](std::vector<uint8_t> b) { return RelayMessageRepr::Parse(b); };
  EXPECT_EQ(parse(std::vector<uint8_t>(good.begin(), good.begin() + 27)).error(),
            ParseError::kTruncated);
  auto with = [&](size_t i, uint8_t v) {
    auto b = good;
    b[i] = v;
    return parse(b);
  };
  EXPECT_EQ(with(0, 2).error(), ParseError::kUnsupported);
  EXPECT_EQ(with(1, 3).error(), ParseError::kMalformed);   // unknown type
  EXPECT_EQ(with(3, 16).error(), ParseError::kMalformed);  // unknown reason bit (bit 4)
  EXPECT_EQ(with(2, 1).error(), ParseError::kMalformed);   // bit 8: unknown too
  EXPECT_TRUE(with(3, 4).has_value());                     // bit 2: articulation
  EXPECT_TRUE(with(3, 8).has_value());                     // bit 3: SNR margin
  EXPECT_EQ(with(3, 0).error(), ParseError::kMalformed);   // a request without reasons
  EXPECT_TRUE(with(1, 2).has_value());                     // the same fields as an ack
  auto zero_seq = good;
  for (size_t i = 8; i < 12; ++i) zero_seq[i] = 0;
  EXPECT_EQ(parse(zero_seq).error(), ParseError::kMalformed);
  EXPECT_EQ(with(20, 0x80).error(), ParseError::kMalformed);  // negative time
  auto longer = good;
  longer.push_back(0);
  EXPECT_EQ(parse(longer).error(), ParseError::kMalformed);
}

TEST(RelayMessage, EmitRefusesWhatItCannotCarry) {
  std::vector<uint8_t> b(28);
  RelayMessageRepr m = Sample();
  m.sequence = 0;
  EXPECT_THROW(m.Emit(b), std::invalid_argument);
  m = Sample();
  m.position.x = 3e6;  // 3000 km: beyond int32 mm
  EXPECT_THROW(m.Emit(b), std::invalid_argument);
  m = Sample();
  m.reasons = 0;
  EXPECT_THROW(m.Emit(b), std::invalid_argument);
  m.type = RelayMessageType::kAck;  // an ack may carry no reasons
  EXPECT_NO_THROW(m.Emit(b));
  std::vector<uint8_t> short_buf(27);
  EXPECT_THROW(Sample().Emit(short_buf), std::invalid_argument);
}

}  // namespace
}  // namespace swarmnet::wire
