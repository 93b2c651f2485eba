// Byte-exact tests of the 802.11 wire formats against frames assembled by hand
// from IEEE 802.11-2016 §9.2-§9.3, RFC 1042 and radiotap.org.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "swarmnet/core/byte-order.h"
#include "swarmnet/core/mac48-address.h"
#include "swarmnet/wifi/wire/fcs.h"
#include "swarmnet/wifi/wire/frame-control.h"
#include "swarmnet/wifi/wire/ieee80211-header.h"
#include "swarmnet/wifi/wire/llc-snap.h"
#include "swarmnet/wifi/wire/mpdu.h"
#include "swarmnet/wifi/wire/radiotap.h"

namespace swarmnet::wire {
namespace {

using Bytes = std::vector<uint8_t>;

const Mac48Address kSta1 = Mac48Address::FromNodeIndex(0);  // 00:00:00:00:00:01
const Mac48Address kSta2 = Mac48Address::FromNodeIndex(1);  // 00:00:00:00:00:02
// An IBSS BSSID is locally administered and individual (§11.1.3.1).
const Mac48Address kBssid({0x02, 0x11, 0x22, 0x33, 0x44, 0x55});

// Bitwise reflected CRC-32 written independently of core/crc32.cc.
uint32_t BitwiseCrc32(std::span<const uint8_t> data) {
  uint32_t crc = 0xFFFFFFFF;
  for (uint8_t b : data) {
    crc ^= b;
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

// --- Hand-assembled reference frames (FCS values also from Python's
// zlib.crc32, stored least significant octet first, §9.2.4.8). ---

// Data, STA1 -> STA2, 44 µs NAV, seq 0x123 frag 0, LLC/SNAP EtherType 0x88B5,
// 4 payload octets.
const Bytes kDataFrame = {
    0x08, 0x00,                          // FC: version 0, type 2 (data), subtype 0; no flags
    0x2c, 0x00,                          // Duration 44 µs
    0x00, 0x00, 0x00, 0x00, 0x00, 0x02,  // Address1 = DA/RA = STA2
    0x00, 0x00, 0x00, 0x00, 0x00, 0x01,  // Address2 = SA/TA = STA1
    0x02, 0x11, 0x22, 0x33, 0x44, 0x55,  // Address3 = BSSID
    0x30, 0x12,                          // Sequence Control: seq 0x123 << 4 | frag 0
    0xaa, 0xaa, 0x03,                    // LLC: DSAP, SSAP = SNAP, control = UI
    0x00, 0x00, 0x00,                    // SNAP OUI (RFC 1042)
    0x88, 0xb5,                          // EtherType (big-endian)
    0xde, 0xad, 0xbe, 0xef,              // payload
    0x26, 0x7f, 0xa2, 0x67,              // FCS = 0x67A27F26
};
// RTS, STA1 -> STA2, 500 µs NAV.
const Bytes kRtsFrame = {
    0xb4, 0x00,                          // FC: type 1 (control) << 2 | subtype 11 << 4
    0xf4, 0x01,                          // Duration 500 µs
    0x00, 0x00, 0x00, 0x00, 0x00, 0x02,  // RA = STA2
    0x00, 0x00, 0x00, 0x00, 0x00, 0x01,  // TA = STA1
    0x43, 0x84, 0xd1, 0xd8,              // FCS = 0xD8D18443
};
// CTS to STA1, 274 µs NAV.
const Bytes kCtsFrame = {
    0xc4, 0x00,                          // FC: type 1 << 2 | subtype 12 << 4
    0x12, 0x01,                          // Duration 274 µs
    0x00, 0x00, 0x00, 0x00, 0x00, 0x01,  // RA = STA1
    0xd9, 0xcb, 0x30, 0x7d,              // FCS = 0x7D30CBD9
};
// ACK to STA1, 0 µs NAV (last frame of the exchange).
const Bytes kAckFrame = {
    0xd4, 0x00,                          // FC: type 1 << 2 | subtype 13 << 4
    0x00, 0x00,                          // Duration 0
    0x00, 0x00, 0x00, 0x00, 0x00, 0x01,  // RA = STA1
    0xd3, 0x77, 0x77, 0xc2,              // FCS = 0xC27777D3
};

Bytes DataBody() {
  Bytes body(LlcSnapView::kLen);
  LlcSnapRepr{kEtherTypeLocalExperimental1}.Emit(body);
  for (uint8_t b : {0xde, 0xad, 0xbe, 0xef}) body.push_back(b);
  return body;
}

TEST(FrameControlTest, BitPositions) {
  // §9.2.4.1, Figure 9-3: the first octet holds version/type/subtype and the
  // second the flags, B8 (To DS) as its LSB.
  FrameControlRepr fc = FrameControlRepr::For(FrameKind::kData);
  EXPECT_EQ(fc.Pack(), 0x0008);
  fc.flags.retry = true;
  EXPECT_EQ(fc.Pack(), 0x0808);
  fc.flags = {};
  fc.flags.protected_frame = true;
  EXPECT_EQ(fc.Pack(), 0x4008);
  fc.flags = {};
  fc.flags.order = true;
  fc.to_ds = true;
  EXPECT_EQ(fc.Pack(), 0x8108);
  EXPECT_EQ(FrameControlRepr::For(FrameKind::kAck).Pack(), 0x00d4);
  for (unsigned raw = 0; raw <= 0xFFFF; ++raw) {
    ASSERT_EQ(FrameControlRepr::Unpack(static_cast<uint16_t>(raw)).Pack(), raw);
  }
}

TEST(FrameKindTest, TypeSubtypeMapping) {
  for (FrameKind k : {FrameKind::kData, FrameKind::kRts, FrameKind::kCts, FrameKind::kAck}) {
    EXPECT_EQ(KindFromTypeSubtype(static_cast<uint8_t>(TypeOf(k)), SubtypeOf(k)), k);
  }
  EXPECT_EQ(KindFromTypeSubtype(0, 8), std::nullopt);   // beacon
  EXPECT_EQ(KindFromTypeSubtype(2, 8), std::nullopt);   // QoS data
  EXPECT_EQ(KindFromTypeSubtype(1, 10), std::nullopt);  // PS-Poll
}

TEST(FcsTest, ReferenceFramesHaveCorrectFcs) {
  for (const Bytes* f : {&kDataFrame, &kRtsFrame, &kCtsFrame, &kAckFrame}) {
    const std::span<const uint8_t> all(*f);
    const auto without = all.first(all.size() - kFcsLen);
    EXPECT_EQ(ComputeFcs(without), BitwiseCrc32(without));
    EXPECT_EQ(ComputeFcs(without), LoadLe32(all.data() + without.size()));
    EXPECT_TRUE(CheckFcs(all));
  }
}

TEST(FcsTest, AppendAndWrite) {
  Bytes f(kAckFrame.begin(), kAckFrame.end() - 4);
  AppendFcs(f);
  EXPECT_EQ(f, kAckFrame);
  Bytes g(kRtsFrame.size(), 0);
  std::copy(kRtsFrame.begin(), kRtsFrame.end() - 4, g.begin());
  WriteFcs(g);
  EXPECT_EQ(g, kRtsFrame);
}

TEST(FcsTest, EverySingleBitFlipIsDetected) {
  Bytes f = kDataFrame;
  for (size_t bit = 0; bit < f.size() * 8; ++bit) {
    f[bit / 8] ^= static_cast<uint8_t>(1u << (bit % 8));
    EXPECT_FALSE(CheckFcs(f)) << "bit " << bit;
    auto parsed = ParseMpdu(f, FcsMode::kPresent);
    ASSERT_FALSE(parsed);
    EXPECT_EQ(parsed.error(), ParseError::kBadChecksum);
    f[bit / 8] ^= static_cast<uint8_t>(1u << (bit % 8));
  }
  EXPECT_TRUE(CheckFcs(f));
}

TEST(FcsTest, ShortInputs) {
  EXPECT_FALSE(CheckFcs({}));
  const Bytes three = {1, 2, 3};
  EXPECT_FALSE(CheckFcs(three));
  EXPECT_EQ(StripFcs(three).error(), ParseError::kTruncated);
  // The FCS of zero octets is CRC-32("") = 0.
  const Bytes zero_fcs = {0, 0, 0, 0};
  EXPECT_TRUE(CheckFcs(zero_fcs));
}

TEST(Ieee80211HeaderTest, EmitsDataFrameByteExact) {
  const auto h = Ieee80211HeaderRepr::Data(kSta2, kSta1, kBssid, 0x123, 44);
  EXPECT_EQ(h.BufferLen(), 24u);
  EXPECT_EQ(EmitMpdu(h, DataBody(), FcsMode::kPresent), kDataFrame);
  EXPECT_EQ(EmitMpdu(h, DataBody(), FcsMode::kAbsent),
            Bytes(kDataFrame.begin(), kDataFrame.end() - 4));
}

TEST(Ieee80211HeaderTest, EmitsControlFramesByteExact) {
  const auto rts = Ieee80211HeaderRepr::Rts(kSta2, kSta1, 500);
  const auto cts = Ieee80211HeaderRepr::Cts(kSta1, 274);
  const auto ack = Ieee80211HeaderRepr::Ack(kSta1, 0);
  EXPECT_EQ(rts.BufferLen(), 16u);
  EXPECT_EQ(cts.BufferLen(), 10u);
  EXPECT_EQ(ack.BufferLen(), 10u);
  // With FCS: 20, 14 and 14 octets (§9.3.1.2-§9.3.1.4).
  EXPECT_EQ(EmitMpdu(rts, {}, FcsMode::kPresent), kRtsFrame);
  EXPECT_EQ(EmitMpdu(cts, {}, FcsMode::kPresent), kCtsFrame);
  EXPECT_EQ(EmitMpdu(ack, {}, FcsMode::kPresent), kAckFrame);
}

TEST(Ieee80211HeaderTest, ParsesReferenceFrames) {
  auto data = ParseMpdu(kDataFrame, FcsMode::kPresent);
  ASSERT_TRUE(data);
  EXPECT_EQ(data->header.kind, FrameKind::kData);
  EXPECT_EQ(data->header.duration_us, 44);
  EXPECT_EQ(data->header.addr1, kSta2);
  EXPECT_EQ(data->header.addr2, kSta1);
  EXPECT_EQ(data->header.addr3, kBssid);
  EXPECT_EQ(data->header.sequence_number, 0x123);
  EXPECT_EQ(data->header.fragment_number, 0);
  EXPECT_EQ(Bytes(data->body.begin(), data->body.end()), DataBody());

  auto rts = ParseMpdu(kRtsFrame, FcsMode::kPresent);
  ASSERT_TRUE(rts);
  EXPECT_EQ(rts->header, Ieee80211HeaderRepr::Rts(kSta2, kSta1, 500));
  EXPECT_TRUE(rts->body.empty());
  auto cts = ParseMpdu(kCtsFrame, FcsMode::kPresent);
  ASSERT_TRUE(cts);
  EXPECT_EQ(cts->header, Ieee80211HeaderRepr::Cts(kSta1, 274));
  auto ack = ParseMpdu(kAckFrame, FcsMode::kPresent);
  ASSERT_TRUE(ack);
  EXPECT_EQ(ack->header, Ieee80211HeaderRepr::Ack(kSta1, 0));
}

TEST(Ieee80211HeaderTest, RoundTripsAllFieldsAndFlags) {
  FrameFlags flags;
  flags.more_fragments = true;
  flags.retry = true;
  flags.power_management = true;
  flags.more_data = true;
  flags.protected_frame = true;
  flags.order = true;
  std::vector<Ieee80211HeaderRepr> cases = {
      Ieee80211HeaderRepr::Data(kSta2, kSta1, kBssid, 0, 0),
      Ieee80211HeaderRepr::Data(Mac48Address::Broadcast(), kSta1, kBssid, kMaxSequenceNumber,
                                kMaxDurationUs, flags),
      Ieee80211HeaderRepr::Rts(kSta2, kSta1, kMaxDurationUs),
      Ieee80211HeaderRepr::Cts(kSta2, 1),
      Ieee80211HeaderRepr::Ack(kSta1, 12345),
  };
  cases[0].fragment_number = kMaxFragmentNumber;
  cases[3].flags.power_management = true;
  for (const auto& h : cases) {
    Bytes buf(h.BufferLen());
    h.Emit(buf);
    auto view = Ieee80211HeaderView::Check(buf);
    ASSERT_TRUE(view);
    EXPECT_EQ(view->Kind(), h.kind);
    auto back = Ieee80211HeaderRepr::Parse(*view);
    ASSERT_TRUE(back);
    EXPECT_EQ(*back, h) << EnumToString(h.kind);
  }
}

TEST(Ieee80211HeaderTest, SequenceControlLayout) {
  // §9.2.4.4.1, Figure 9-9: fragment number in B0-B3, sequence in B4-B15.
  auto h = Ieee80211HeaderRepr::Data(kSta2, kSta1, kBssid, 0xABC);
  h.fragment_number = 0x5;
  EXPECT_EQ(h.SequenceControl(), 0xABC5);
  Bytes buf(h.BufferLen());
  h.Emit(buf);
  EXPECT_EQ(buf[22], 0xC5);
  EXPECT_EQ(buf[23], 0xAB);
}

TEST(Ieee80211HeaderTest, MutableViewSetsRetryInPlace) {
  Bytes f = kDataFrame;
  auto view = Ieee80211HeaderMutView::Check(std::span<uint8_t>(f).first(f.size() - kFcsLen));
  ASSERT_TRUE(view);
  view->SetRetry(true);
  EXPECT_EQ(f[1], 0x08);  // B11 = bit 3 of the second octet
  EXPECT_FALSE(CheckFcs(f));
  WriteFcs(f);
  auto parsed = ParseMpdu(f, FcsMode::kPresent);
  ASSERT_TRUE(parsed);
  EXPECT_TRUE(parsed->header.flags.retry);
  view->SetDurationId(0x1234);
  view->SetAddr1(Mac48Address::Broadcast());
  view->SetAddr3(kSta1);
  view->SetSequenceControl(0x0010);
  EXPECT_EQ(view->DurationId(), 0x1234);
  EXPECT_TRUE(view->Addr1().IsBroadcast());
  EXPECT_EQ(view->Addr3(), kSta1);
  EXPECT_EQ(f[22], 0x10);
}

TEST(Ieee80211HeaderTest, RejectsWhatAnIbssDcfDoesNotSend) {
  auto check = [](const Bytes& b) { return Ieee80211HeaderView::Check(b); };
  Bytes f(kDataFrame.begin(), kDataFrame.end() - 4);
  {
    Bytes v = f;
    v[0] |= 0x01;  // protocol version 1
    EXPECT_EQ(check(v).error(), ParseError::kUnsupported);
  }
  {
    Bytes v = f;
    v[1] |= 0x01;  // To DS (infrastructure uplink)
    EXPECT_EQ(check(v).error(), ParseError::kUnsupported);
  }
  {
    Bytes v = f;
    v[0] = 0x80;  // beacon (management, subtype 8)
    EXPECT_EQ(check(v).error(), ParseError::kUnsupported);
  }
  {
    Bytes v = f;
    v[0] = 0x88;  // QoS data
    EXPECT_EQ(check(v).error(), ParseError::kUnsupported);
  }
  {
    Bytes v = f;
    v[3] = 0x80;  // Duration/ID with bit 15 set (CFP / AID)
    auto view = check(v);
    ASSERT_TRUE(view);
    EXPECT_EQ(Ieee80211HeaderRepr::Parse(*view).error(), ParseError::kUnsupported);
  }
  {
    Bytes v(kAckFrame.begin(), kAckFrame.end() - 4);
    v.push_back(0x00);  // an ACK with a body
    AppendFcs(v);
    EXPECT_EQ(ParseMpdu(v, FcsMode::kPresent).error(), ParseError::kMalformed);
  }
}

TEST(Ieee80211HeaderTest, TruncatedHeadersAreTruncated) {
  for (const Bytes* f : {&kDataFrame, &kRtsFrame, &kCtsFrame, &kAckFrame}) {
    const std::span<const uint8_t> all(*f);
    auto full = Ieee80211HeaderView::Check(all);
    ASSERT_TRUE(full);
    for (size_t n = 0; n < full->HeaderLen(); ++n) {
      auto r = Ieee80211HeaderView::Check(all.first(n));
      ASSERT_FALSE(r);
      EXPECT_EQ(r.error(), ParseError::kTruncated) << n;
    }
  }
}

TEST(LlcSnapTest, EmitsAndParsesRfc1042Header) {
  Bytes buf(8);
  LlcSnapRepr{kEtherTypeIpv4}.Emit(buf);
  EXPECT_EQ(buf, (Bytes{0xaa, 0xaa, 0x03, 0x00, 0x00, 0x00, 0x08, 0x00}));
  LlcSnapRepr{kEtherTypeIpv6}.Emit(buf);
  EXPECT_EQ(buf, (Bytes{0xaa, 0xaa, 0x03, 0x00, 0x00, 0x00, 0x86, 0xdd}));
  const Bytes with_payload = {0xaa, 0xaa, 0x03, 0x00, 0x00, 0x00, 0x08, 0x06, 0x42};
  auto view = LlcSnapView::Check(with_payload);
  ASSERT_TRUE(view);
  EXPECT_EQ(view->Oui(), 0u);
  ASSERT_EQ(view->Payload().size(), 1u);
  EXPECT_EQ(view->Payload()[0], 0x42);
  auto repr = LlcSnapRepr::Parse(*view);
  ASSERT_TRUE(repr);
  EXPECT_EQ(repr->ethertype, kEtherTypeArp);
}

TEST(LlcSnapTest, RejectsOtherEncapsulations) {
  auto parse = [](const Bytes& b) {
    auto v = LlcSnapView::Check(b);
    return v ? LlcSnapRepr::Parse(*v) : Result<LlcSnapRepr>(Unexpected(v.error()));
  };
  // 802.1H bridge-tunnel OUI 00-00-F8.
  EXPECT_EQ(parse({0xaa, 0xaa, 0x03, 0x00, 0x00, 0xf8, 0x80, 0xf3}).error(),
            ParseError::kUnsupported);
  // Plain LLC (STP, SAP 0x42).
  EXPECT_EQ(parse({0x42, 0x42, 0x03, 0x00, 0x00, 0x00, 0x00, 0x00}).error(),
            ParseError::kUnsupported);
  // An 802.3 length where the EtherType belongs.
  EXPECT_EQ(parse({0xaa, 0xaa, 0x03, 0x00, 0x00, 0x00, 0x05, 0xff}).error(),
            ParseError::kMalformed);
  for (size_t n = 0; n < 8; ++n) {
    EXPECT_EQ(parse(Bytes(n, 0xaa)).error(), ParseError::kTruncated);
  }
}

TEST(RadiotapTest, EmitsAllFieldsWithAlignment) {
  RadiotapRepr r;
  r.tsft_us = 0x0102030405060708;
  r.flags = kRadiotapFlagFcs;
  r.rate_500kbps = 22;  // 11 Mbit/s
  r.channel = RadiotapChannel::For(2437, RadiotapModulation::kCck);
  r.antenna_signal_dbm = -60;
  r.antenna_noise_dbm = -95;
  const Bytes expected = {
      0x00, 0x00,                                      // version 0, pad
      0x18, 0x00,                                      // it_len = 24
      0x6f, 0x00, 0x00, 0x00,                          // present: bits 0,1,2,3,5,6
      0x08, 0x07, 0x06, 0x05, 0x04, 0x03, 0x02, 0x01,  // TSFT at 8 (8-aligned)
      0x10,                                            // Flags: FCS at end
      0x16,                                            // Rate 22 * 500 kbit/s
      0x85, 0x09, 0xa0, 0x00,                          // Channel 2437 MHz, 2 GHz|CCK
      0xc4,                                            // -60 dBm signal
      0xa1,                                            // -95 dBm noise
  };
  ASSERT_EQ(r.BufferLen(), expected.size());
  Bytes buf(r.BufferLen(), 0xee);
  r.Emit(buf);
  EXPECT_EQ(buf, expected);
  auto view = RadiotapView::Check(buf);
  ASSERT_TRUE(view);
  EXPECT_EQ(view->HeaderLen(), 24);
  auto back = RadiotapRepr::Parse(*view);
  ASSERT_TRUE(back);
  EXPECT_EQ(*back, r);
}

TEST(RadiotapTest, PadsChannelToTwoOctets) {
  RadiotapRepr r;
  r.rate_500kbps = 2;  // 1 Mbit/s
  r.channel = RadiotapChannel::For(5180, RadiotapModulation::kOfdm);
  const Bytes expected = {
      0x00, 0x00, 0x0e, 0x00,  // version, pad, it_len = 14
      0x0c, 0x00, 0x00, 0x00,  // present: Rate, Channel
      0x02,                    // Rate at offset 8
      0x00,                    // pad: Channel must start at an even offset
      0x3c, 0x14, 0x40, 0x01,  // 5180 MHz, 5 GHz|OFDM
  };
  Bytes buf(r.BufferLen(), 0xee);
  r.Emit(buf);
  EXPECT_EQ(buf, expected);
  auto back = RadiotapRepr::Parse(*RadiotapView::Check(buf));
  ASSERT_TRUE(back);
  EXPECT_EQ(*back, r);
}

TEST(RadiotapTest, ChannelFlags) {
  EXPECT_EQ(RadiotapChannel::For(2412, RadiotapModulation::kCck).flags, 0x00a0);
  EXPECT_EQ(RadiotapChannel::For(2412, RadiotapModulation::kOfdm).flags, 0x00c0);
  EXPECT_EQ(RadiotapChannel::For(5180, RadiotapModulation::kCck).flags, 0x0140);
}

TEST(RadiotapTest, SkipsKnownFieldsItDoesNotKeep) {
  const Bytes b = {
      0x00, 0x00, 0x10, 0x00,  // it_len = 16
      0x32, 0x40, 0x00, 0x00,  // present: Flags(1), FHSS(4), dBm signal(5), RX flags(14)
      0x10,                    // Flags at 8
      0x01, 0x02,              // FHSS at 9 (1-aligned)
      0xd0,                    // dBm signal at 11 = -48
      0x00, 0x00, 0x00, 0x00,  // RX flags at 12 (2-aligned); padded to 16 is fine
      0xaa,                    // payload
  };
  auto view = RadiotapView::Check(b);
  ASSERT_TRUE(view);
  ASSERT_EQ(view->Payload().size(), 1u);
  auto r = RadiotapRepr::Parse(*view);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->flags, kRadiotapFlagFcs);
  EXPECT_EQ(r->antenna_signal_dbm, -48);
  EXPECT_FALSE(r->channel);
}

TEST(RadiotapTest, ErrorCases) {
  auto parse = [](const Bytes& b) {
    auto v = RadiotapView::Check(b);
    return v ? RadiotapRepr::Parse(*v) : Result<RadiotapRepr>(Unexpected(v.error()));
  };
  EXPECT_EQ(parse({0x01, 0, 8, 0, 0, 0, 0, 0}).error(), ParseError::kUnsupported);  // version 1
  EXPECT_EQ(parse({0, 0, 7, 0, 0, 0, 0, 0}).error(), ParseError::kMalformed);       // it_len < 8
  EXPECT_EQ(parse({0, 0, 9, 0, 0, 0, 0, 0}).error(), ParseError::kTruncated);       // it_len > size
  EXPECT_EQ(parse({0, 0, 8, 0, 0x04, 0, 0, 0}).error(), ParseError::kMalformed);    // Rate past end
  EXPECT_EQ(parse({0, 0, 9, 0, 0, 0, 0x80, 0, 0}).error(),
            ParseError::kUnsupported);  // bit 23 (HE): size unknown here
  EXPECT_EQ(parse({0, 0, 8, 0, 0, 0, 0, 0x20}).error(),
            ParseError::kUnsupported);  // radiotap namespace switch
  // Extended bitmap that announces nothing more, then Flags: accepted.
  auto ext = parse({0, 0, 13, 0, 0x02, 0, 0, 0x80, 0, 0, 0, 0, 0x10});
  ASSERT_TRUE(ext);
  EXPECT_EQ(ext->flags, kRadiotapFlagFcs);
  // Extended bitmap missing.
  EXPECT_EQ(parse({0, 0, 8, 0, 0, 0, 0, 0x80}).error(), ParseError::kMalformed);
  for (size_t n = 0; n < 8; ++n) EXPECT_EQ(parse(Bytes(n, 0)).error(), ParseError::kTruncated);
}

}  // namespace
}  // namespace swarmnet::wire
