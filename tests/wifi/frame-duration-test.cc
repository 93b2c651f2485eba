#include "swarmnet/wifi/phy/frame-duration.h"

#include <gtest/gtest.h>

namespace swarmnet {
namespace {

const WifiMode& B(double mbps) { return *FindMode(WifiStandard::k80211b, mbps); }
const WifiMode& A(double mbps) { return *FindMode(WifiStandard::k80211a, mbps); }
const WifiMode& G(double mbps) { return *FindMode(WifiStandard::k80211g, mbps); }

// Durations are whole microseconds; comparing integers keeps failure output
// readable and proves there is no sub-microsecond residue.
int64_t InUs(Time t) {
  EXPECT_EQ(t.NanoSeconds() % 1000, 0) << t.NanoSeconds() << " ns";
  return t.NanoSeconds() / 1000;
}

int64_t PpduUs(const WifiMode& m, Preamble p, uint32_t bytes) {
  return InUs(PpduDuration(m, p, bytes));
}

TEST(FrameDurationTest, DsssWorkedValues) {
  // 192 us long PLCP + 8 L / R, rounded up to whole microseconds.
  EXPECT_EQ(PpduUs(B(1), Preamble::kLong, 1536), 192 + 12288);  // 12480
  EXPECT_EQ(PpduUs(B(1), Preamble::kLong, kAckBytes), 304);
  EXPECT_EQ(PpduUs(B(2), Preamble::kLong, kAckBytes), 248);
  EXPECT_EQ(PpduUs(B(2), Preamble::kShort, kAckBytes), 96 + 56);
  EXPECT_EQ(PpduUs(B(11), Preamble::kLong, 1500), 192 + 1091);  // ceil(12000 / 11) = 1091
  EXPECT_EQ(PpduUs(B(11), Preamble::kShort, 1500), 96 + 1091);
  EXPECT_EQ(PpduUs(B(5.5), Preamble::kLong, 1500), 192 + 2182);  // 12000 / 5.5 = 2181.8
}

TEST(FrameDurationTest, DsssMatchesNs3TxDurationTest) {
  // ns-3 src/wifi/test/tx-duration-test.cc reference values.
  const uint32_t sizes[] = {1023, 1024, 1025, 1026};
  const int64_t us11[] = {744, 745, 746, 747};
  const int64_t us55[] = {1488, 1490, 1491, 1493};
  const int64_t us2[] = {4092, 4096, 4100, 4104};
  const int64_t us1[] = {8184, 8192, 8200, 8208};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(InUs(PayloadDuration(B(11), sizes[i])), us11[i]);
    EXPECT_EQ(PpduUs(B(11), Preamble::kShort, sizes[i]), us11[i] + 96);
    EXPECT_EQ(PpduUs(B(11), Preamble::kLong, sizes[i]), us11[i] + 192);
    EXPECT_EQ(PpduUs(B(5.5), Preamble::kShort, sizes[i]), us55[i] + 96);
    EXPECT_EQ(PpduUs(B(5.5), Preamble::kLong, sizes[i]), us55[i] + 192);
    EXPECT_EQ(PpduUs(B(2), Preamble::kShort, sizes[i]), us2[i] + 96);
    EXPECT_EQ(PpduUs(B(2), Preamble::kLong, sizes[i]), us2[i] + 192);
    // 1 Mbit/s cannot use the short PLCP: it is sent with the long one.
    EXPECT_EQ(PpduUs(B(1), Preamble::kShort, sizes[i]), us1[i] + 192);
    EXPECT_EQ(PpduUs(B(1), Preamble::kLong, sizes[i]), us1[i] + 192);
  }
  EXPECT_EQ(PpduUs(B(11), Preamble::kLong, 1536), 1310);
  EXPECT_EQ(PpduUs(B(11), Preamble::kLong, 76), 248);
  EXPECT_EQ(PpduUs(B(11), Preamble::kLong, 14), 203);
}

TEST(FrameDurationTest, CckLengthExtension) {
  // The example LENGTH calculations for CCK in 802.11-2016 Clause 16
  // (802.11b-1999 §18.2.3.5): octets -> LENGTH, length extension bit.
  struct Row {
    uint32_t octets, length;
    bool ext;
  };
  for (Row r : {Row{1023, 744, false}, Row{1024, 745, false}, Row{1025, 746, false},
                Row{1026, 747, true}}) {
    const DsssLengthField f = DsssLength(B(11), r.octets);
    EXPECT_EQ(f.length_us, r.length) << r.octets;
    EXPECT_EQ(f.length_extension, r.ext) << r.octets;
  }
  // Only 11 Mbit/s needs the bit: slower rates take >= 1 us per octet.
  EXPECT_FALSE(DsssLength(B(5.5), 1026).length_extension);
  // The receiver recovers the octet count for every size and rate.
  for (double rate : {1.0, 2.0, 5.5, 11.0}) {
    for (uint32_t octets = 1; octets <= 2400; ++octets) {
      const DsssLengthField f = DsssLength(B(rate), octets);
      ASSERT_EQ(DsssPsduBytes(B(rate), f), octets) << rate << " Mbit/s";
      ASSERT_EQ(f.length_us, InUs(PayloadDuration(B(rate), octets)));
    }
  }
  EXPECT_THROW(DsssLength(A(6), 100), std::invalid_argument);
}

TEST(FrameDurationTest, OfdmWorkedValues) {
  // 16 us preamble + 4 us SIGNAL + 4 us * ceil((16 + 8 L + 6) / N_DBPS).
  EXPECT_EQ(PpduUs(A(6), Preamble::kLong, kAckBytes), 44);  // ceil(134 / 24) = 6 symbols
  EXPECT_EQ(OfdmSymbolCount(A(6), kAckBytes), 6u);
  EXPECT_EQ(OfdmSymbolCount(A(54), 1500), 56u);              // 12022 / 216 = 55.66
  EXPECT_EQ(PpduUs(A(54), Preamble::kLong, 1500), 244);      // 20 + 4 * 56
  EXPECT_EQ(PpduUs(A(24), Preamble::kLong, kAckBytes), 28);  // ceil(134 / 96) = 2
  // ns-3 tx-duration-test.cc reference values.
  EXPECT_EQ(PpduUs(A(54), Preamble::kLong, 1536), 248);
  EXPECT_EQ(PpduUs(A(54), Preamble::kLong, 76), 32);
  EXPECT_EQ(PpduUs(A(54), Preamble::kLong, 14), 24);
  // The preamble choice is meaningless for OFDM.
  EXPECT_EQ(PpduUs(A(54), Preamble::kShort, 1536), 248);
  // The OFDM frame-encoding example annex (Annex I of 802.11-2016): a
  // 100-octet PSDU at 36 Mbit/s fills 6 DATA symbols with 42 pad bits.
  EXPECT_EQ(OfdmSymbolCount(A(36), 100), 6u);
  EXPECT_EQ(OfdmSymbolCount(A(36), 100) * 144u - (16 + 800 + 6), 42u);
}

TEST(FrameDurationTest, ErpOfdmAddsSignalExtension) {
  // ns-3 tx-duration-test.cc: ERP-OFDM = OFDM + 6 us.
  EXPECT_EQ(PpduUs(G(54), Preamble::kLong, 1536), 254);
  EXPECT_EQ(PpduUs(G(54), Preamble::kLong, 76), 38);
  EXPECT_EQ(PpduUs(G(54), Preamble::kLong, 14), 30);
  EXPECT_EQ(InUs(SignalExtension(G(6))), 6);
  EXPECT_EQ(InUs(SignalExtension(A(6))), 0);
  EXPECT_EQ(InUs(SignalExtension(G(11))), 0);
  // ERP-DSSS frames are plain HR/DSSS frames.
  EXPECT_EQ(PpduUs(G(11), Preamble::kLong, 1500), 1283);
}

TEST(FrameDurationTest, PlcpParts) {
  EXPECT_EQ(InUs(PreambleDuration(B(2), Preamble::kLong)), 144);
  EXPECT_EQ(InUs(PlcpHeaderDuration(B(2), Preamble::kLong)), 48);
  EXPECT_EQ(InUs(PreambleDuration(B(2), Preamble::kShort)), 72);
  EXPECT_EQ(InUs(PlcpHeaderDuration(B(2), Preamble::kShort)), 24);
  EXPECT_EQ(InUs(PreambleDuration(A(6), Preamble::kLong)), 16);
  EXPECT_EQ(InUs(PlcpHeaderDuration(A(6), Preamble::kLong)), 4);
  EXPECT_EQ(PlcpHeaderBits(B(11)), 48u);
  EXPECT_EQ(PlcpHeaderBits(A(54)), 24u);
  // Header bits over header time is the header mode's rate.
  for (const WifiMode* m : {&B(1), &B(2), &B(11), &A(54), &G(54), &G(11)}) {
    for (Preamble p : {Preamble::kLong, Preamble::kShort}) {
      const WifiMode& h = PlcpHeaderMode(*m, p);
      EXPECT_EQ(h.standard, m->standard);
      EXPECT_DOUBLE_EQ(PlcpHeaderBits(*m) / PlcpHeaderDuration(*m, p).Seconds(),
                       static_cast<double>(h.data_rate_bps))
          << m->name;
    }
  }
  EXPECT_EQ(PlcpHeaderMode(B(11), Preamble::kShort).name, "DsssRate2Mbps");
  EXPECT_EQ(PlcpHeaderMode(B(11), Preamble::kLong).name, "DsssRate1Mbps");
  EXPECT_EQ(PlcpHeaderMode(B(1), Preamble::kShort).name, "DsssRate1Mbps");
  EXPECT_EQ(PlcpHeaderMode(G(54), Preamble::kLong).name, "ErpOfdmRate6Mbps");
  EXPECT_EQ(EffectivePreamble(B(1), Preamble::kShort), Preamble::kLong);
  EXPECT_EQ(EffectivePreamble(B(2), Preamble::kShort), Preamble::kShort);
}

TEST(FrameDurationTest, MacTiming) {
  const MacTiming b = MacTimingFor(WifiStandard::k80211b);
  EXPECT_EQ(InUs(b.slot), 20);
  EXPECT_EQ(InUs(b.sifs), 10);
  EXPECT_EQ(InUs(b.difs), 50);
  EXPECT_EQ(InUs(b.eifs), 10 + 50 + 304);  // 364 us, the commonly quoted 802.11b EIFS
  EXPECT_EQ(b.cw_min, 31u);
  EXPECT_EQ(b.cw_max, 1023u);

  const MacTiming a = MacTimingFor(WifiStandard::k80211a);
  EXPECT_EQ(InUs(a.slot), 9);
  EXPECT_EQ(InUs(a.sifs), 16);
  EXPECT_EQ(InUs(a.difs), 34);
  EXPECT_EQ(InUs(a.eifs), 16 + 34 + 44);  // 94 us
  EXPECT_EQ(a.cw_min, 15u);
  EXPECT_EQ(a.cw_max, 1023u);

  const MacTiming g_long = MacTimingFor(WifiStandard::k80211g, ErpSlot::kLong);
  EXPECT_EQ(InUs(g_long.slot), 20);
  EXPECT_EQ(InUs(g_long.sifs), 10);
  EXPECT_EQ(InUs(g_long.difs), 50);
  EXPECT_EQ(InUs(g_long.eifs), 364);  // ACK at 1 Mbit/s, the lowest mandatory ERP rate
  EXPECT_EQ(g_long.cw_min, 31u);
  const MacTiming g_short = MacTimingFor(WifiStandard::k80211g, ErpSlot::kShort);
  EXPECT_EQ(InUs(g_short.slot), 9);
  EXPECT_EQ(InUs(g_short.difs), 28);
  EXPECT_EQ(InUs(g_short.eifs), 10 + 28 + 304);
  EXPECT_EQ(g_short.cw_min, 15u);
  // The slot choice only exists for ERP.
  EXPECT_EQ(InUs(MacTimingFor(WifiStandard::k80211b, ErpSlot::kShort).slot), 20);
}

}  // namespace
}  // namespace swarmnet
