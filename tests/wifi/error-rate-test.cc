#include "swarmnet/wifi/phy/error-rate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <boost/math/distributions/non_central_chi_squared.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/special_functions/bessel.hpp>

#include "swarmnet/wifi/phy/noise.h"

namespace swarmnet {
namespace {

const WifiMode& ModeB(double mbps) { return *FindMode(WifiStandard::k80211b, mbps); }
const WifiMode& ModeA(double mbps) { return *FindMode(WifiStandard::k80211a, mbps); }

// Gaussian tail through Boost's normal distribution: an implementation of
// Q independent of the erfc the model calls.
double Q(double x) {
  return boost::math::cdf(boost::math::complement(boost::math::normal_distribution<>(), x));
}

TEST(ErrorRateTest, DbpskReferencePoints) {
  // Pb = 1/2 exp(-Eb/N0): at 10 dB, 0.5 e^-10 = 2.2700e-5.
  EXPECT_NEAR(DbpskBer(10.0), 2.26999649e-5, 1e-12);
  EXPECT_DOUBLE_EQ(DbpskBer(0.0), 0.5);
  EXPECT_DOUBLE_EQ(DbpskBer(-3.0), 0.5);  // negative SNR is clamped to zero
}

TEST(ErrorRateTest, CoherentBerMatchesQFunction) {
  for (double db = -5; db <= 12; db += 0.5) {
    const double g = DbToRatio(db);
    // BPSK: Q(sqrt(2 Eb/N0)); QPSK per bit: the same at Es = 2 Eb.
    EXPECT_NEAR(BpskBer(g) / Q(std::sqrt(2 * g)), 1.0, 1e-9) << db;
    EXPECT_NEAR(QpskBer(2 * g) / Q(std::sqrt(2 * g)), 1.0, 1e-9) << db;
    // Square M-QAM: per-rail sqrt(M)-PAM SER 2 (1 - 1/sqrtM) Q(sqrt(3 Es/((M-1) N0)))
    // divided by the log2(sqrtM) Gray-coded bits of a rail.
    for (uint32_t m : {16u, 64u}) {
      const double rail = std::sqrt(double(m));
      const double pam_ser = 2 * (1 - 1 / rail) * Q(std::sqrt(3 * g / (m - 1.0)));
      EXPECT_NEAR(SquareQamBer(m, g) / (pam_ser / std::log2(rail)), 1.0, 1e-9) << m << " " << db;
    }
  }
  // Textbook point: BPSK reaches 1e-5 at Eb/N0 = 9.6 dB.
  EXPECT_NEAR(BpskBer(DbToRatio(9.6)), 1.0e-5, 0.1e-5);
  EXPECT_THROW(SquareQamBer(32, 1.0), std::invalid_argument);
}

// Exact Gray-coded DQPSK BER (Proakis ch. 5):
//   Pb = Q1(a, b) - 1/2 I0(a b) exp(-(a^2 + b^2) / 2),
// with Marcum's Q1(a, b) = P(X > b^2) for X noncentral chi-square, 2 degrees
// of freedom, noncentrality a^2.
double ExactDqpskBer(double g) {
  const double a = std::sqrt(2 * g * (1 - 1 / std::sqrt(2.0)));
  const double b = std::sqrt(2 * g * (1 + 1 / std::sqrt(2.0)));
  const boost::math::non_central_chi_squared_distribution<> x(2.0, a * a);
  const double q1 = boost::math::cdf(boost::math::complement(x, b * b));
  // I0(z) e^-z is bounded; fold the exponentials to avoid overflow.
  const double bessel = boost::math::cyl_bessel_i(0, a * b) * std::exp(-a * b);
  return q1 - 0.5 * bessel * std::exp(a * b - 0.5 * (a * a + b * b));
}

TEST(ErrorRateTest, DqpskApproximationTracksExactMarcumQ) {
  // The asymptotic form over-estimates the exact BER (it is conservative) by
  // a relative error that shrinks like 1/gamma: ~10 % at 8 dB, where 802.11b
  // 2 Mbit/s frames begin to get through, ~3 % at 14 dB, < 1 % at 20 dB.
  double prev_ratio = 2.0;
  for (double db = 6.0; db <= 20.0; db += 2.0) {
    const double g = DbToRatio(db);
    const double ratio = DqpskBer(g) / ExactDqpskBer(g);
    EXPECT_GT(ratio, 1.0) << db << " dB";
    EXPECT_LT(ratio, prev_ratio) << db << " dB";
    prev_ratio = ratio;
  }
  EXPECT_NEAR(DqpskBer(DbToRatio(8.0)) / ExactDqpskBer(DbToRatio(8.0)), 1.0, 0.12);
  EXPECT_NEAR(DqpskBer(DbToRatio(14.0)) / ExactDqpskBer(DbToRatio(14.0)), 1.0, 0.035);
  EXPECT_NEAR(DqpskBer(DbToRatio(20.0)) / ExactDqpskBer(DbToRatio(20.0)), 1.0, 0.01);
  // Differential detection costs ~2.3 dB against coherent QPSK at moderate
  // BER: DQPSK at 12 dB is worse than QPSK at 10 dB but better than QPSK at 9 dB.
  const double dqpsk12 = ExactDqpskBer(DbToRatio(12.0));
  EXPECT_GT(dqpsk12, QpskBer(2 * DbToRatio(10.0)));
  EXPECT_LT(dqpsk12, QpskBer(2 * DbToRatio(9.0)));
  EXPECT_DOUBLE_EQ(DqpskBer(0.0), 0.5);
  EXPECT_LE(DqpskBer(0.01), 0.5);
}

TEST(ErrorRateTest, BiorthogonalSerSpecialCases) {
  for (double db = -6; db <= 16; db += 1) {
    const double es = DbToRatio(db);
    // M = 2 is antipodal signalling: Q(sqrt(2 Es/N0)).
    EXPECT_NEAR(BiorthogonalSer(2, es) / Q(std::sqrt(2 * es)), 1.0, 1e-9) << db;
    // M = 4 biorthogonal is QPSK of symbol energy Es: each rail carries Es/2,
    // SER = 1 - (1 - q)^2 = q (2 - q), q = Q(sqrt(Es/N0)). This exercises the
    // quadrature.
    const double p = Q(std::sqrt(es));
    EXPECT_NEAR(BiorthogonalSer(4, es) / (p * (2 - p)), 1.0, 1e-8) << db;
    // M = 16: the union bound over 14 orthogonal neighbours at distance
    // sqrt(2 Es) and the antipode at 2 sqrt(Es) caps the SER and is tight
    // at high SNR.
    const double bound = 14 * Q(std::sqrt(es)) + Q(std::sqrt(2 * es));
    const double ser = BiorthogonalSer(16, es);
    EXPECT_LE(ser, bound * (1 + 1e-9)) << db;
    if (db >= 12) {
      EXPECT_GT(ser, 0.9 * bound) << db;
    }
  }
  EXPECT_NEAR(BiorthogonalSer(16, 0.0), 15.0 / 16.0, 1e-12);
  EXPECT_EQ(BiorthogonalSer(16, 1e6), 0.0);
  EXPECT_THROW(BiorthogonalSer(3, 1.0), std::invalid_argument);
}

// The union bound of ConvolutionalBerBound, written out term by term with
// the distances and weights listed separately (not a shared table).
double ReferenceCodedBer(double p, int rate_id) {
  const double d = std::sqrt(4 * p * (1 - p));
  double sum = 0;
  if (rate_id == 12) {
    const double c[] = {36, 211, 1404, 11633, 77433, 502690, 3322763, 21292910, 134365911};
    for (int i = 0; i < 9; ++i) sum += c[i] * std::pow(d, 10 + 2 * i);
    return std::min(1.0, 0.5 * sum);
  }
  if (rate_id == 23) {
    const double c[] = {3, 70, 285, 1276, 6160, 27128, 117019, 498860, 2103891, 8784123};
    for (int i = 0; i < 10; ++i) sum += c[i] * std::pow(d, 6 + i);
    return std::min(1.0, sum / 4);
  }
  const double c[] = {42, 201, 1492, 10469, 62935, 379644, 2253373, 13073811, 75152755, 428005675};
  for (int i = 0; i < 10; ++i) sum += c[i] * std::pow(d, 5 + i);
  return std::min(1.0, sum / 6);
}

TEST(ErrorRateTest, ConvolutionalBoundMatchesTermByTermSum) {
  for (double p : {1e-6, 1e-5, 1e-4, 1e-3, 3e-3, 1e-2, 2e-2, 0.05, 0.2, 0.5}) {
    EXPECT_NEAR(ConvolutionalBerBound(p, 1, 2) / ReferenceCodedBer(p, 12), 1.0, 1e-12) << p;
    EXPECT_NEAR(ConvolutionalBerBound(p, 2, 3) / ReferenceCodedBer(p, 23), 1.0, 1e-12) << p;
    EXPECT_NEAR(ConvolutionalBerBound(p, 3, 4) / ReferenceCodedBer(p, 34), 1.0, 1e-12) << p;
  }
  // At small p the first term dominates: Pb ~ c_dfree/(2k) (4p)^(dfree/2).
  const double p = 1e-9;
  EXPECT_NEAR(ConvolutionalBerBound(p, 1, 2) / (0.5 * 36 * std::pow(4 * p, 5)), 1.0, 1e-3);
  EXPECT_NEAR(ConvolutionalBerBound(p, 3, 4) / (42.0 / 6 * std::pow(4 * p, 2.5)), 1.0, 1e-3);
  EXPECT_THROW(ConvolutionalBerBound(1e-3, 5, 6), std::invalid_argument);
}

// ns-3 src/wifi/test/wifi-error-rate-models-test.cc, NIST case: 2000-byte
// chunks, SNR in dB -> success probability, with ns-3's tolerances. ns-3
// generated these with ofdm-validation.cc (Pei & Henderson 2010).
TEST(ErrorRateTest, NistModelMatchesNs3ReferenceValues) {
  struct Point {
    double mbps, snr_db, ps, tol;
  };
  const Point points[] = {
      {6, 2.5, 2.04e-10, 1e-10}, {6, 3.0, 0.020, 0.001},    {6, 4.0, 0.885, 0.001},
      {6, 5.0, 0.997, 0.001},    {9, 6.0, 0.097, 0.001},    {9, 7.0, 0.918, 0.001},
      {9, 8.0, 0.998, 0.001},    {9, 9.0, 0.999, 0.001},    {12, 6.0, 0.0174, 0.001},
      {12, 7.0, 0.881, 0.001},   {12, 8.0, 0.997, 0.001},   {12, 9.0, 0.999, 0.001},
      {18, 8.5, 2.85e-6, 1e-6},  {18, 9.5, 0.623, 0.001},   {18, 10.5, 0.985, 0.001},
      {18, 11.5, 0.999, 0.001},  {24, 12.0, 2.22e-7, 1e-7}, {24, 13.0, 0.495, 0.001},
      {24, 14.0, 0.974, 0.001},  {24, 15.0, 0.999, 0.001},  {36, 15.5, 0.012, 0.001},
      {36, 16.5, 0.818, 0.001},  {36, 17.5, 0.993, 0.001},  {36, 18.5, 0.999, 0.001},
      {48, 20.0, 1.3e-4, 1e-4},  {48, 21.0, 0.649, 0.001},  {48, 22.0, 0.983, 0.001},
      {48, 23.0, 0.999, 0.001},  {54, 21.0, 5.44e-8, 1e-8}, {54, 22.0, 0.410, 0.001},
      {54, 23.0, 0.958, 0.001},  {54, 24.0, 0.999, 0.001},
  };
  for (const Point& pt : points) {
    const double ps = ChunkSuccessRate(ModeA(pt.mbps), DbToRatio(pt.snr_db), 2000 * 8);
    EXPECT_NEAR(ps, pt.ps, pt.tol) << pt.mbps << " Mbit/s at " << pt.snr_db << " dB";
  }
}

// ns-3 wifi-error-rate-models-test.cc, DSSS case: a 1024-byte payload with
// 40 + 14 bytes of headers; the received power is turned into SINR against
// -100.5522786 dBm thermal noise in 22 MHz plus a 7 dB noise figure.
// Values from the 802.11b validation program of Pei's DSSS model (GSL CCK).
TEST(ErrorRateTest, DsssModelMatchesNs3ReferenceValues) {
  const uint64_t bits = (1024 + 40 + 14) * 8;
  auto sinr = [](double rss_dbm) { return DbToRatio(rss_dbm - (-100.5522786 + 7)); };
  struct Point {
    double mbps, rss_dbm, ps, tol;
  };
  const Point points[] = {
      {1, -105, 0, 1e-13},         {1, -100, 1.5e-13, 1e-13}, {1, -99, 0.0003, 0.0001},
      {1, -98, 0.202, 0.005},      {1, -97, 0.813, 0.005},    {1, -96, 0.984, 0.005},
      {1, -95, 0.999, 0.001},      {1, -90, 1, 0.001},        {2, -96, 0, 1e-13},
      {2, -95, 4.5e-6, 1e-6},      {2, -94, 0.036, 0.005},    {2, -93, 0.519, 0.005},
      {2, -92, 0.915, 0.005},      {2, -91, 0.993, 0.005},    {2, -90, 0.999, 0.001},
      {2, -89, 1, 0.001},          {5.5, -94, 0, 1e-13},      {5.5, -93, 6.6e-14, 5e-14},
      {5.5, -92, 0.0001, 0.00005}, {5.5, -91, 0.132, 0.005},  {5.5, -90, 0.744, 0.005},
      {5.5, -89, 0.974, 0.005},    {5.5, -88, 0.999, 0.001},  {5.5, -87, 1, 0.001},
      {11, -91, 0, 1e-14},         {11, -90, 4.7e-14, 1e-14}, {11, -89, 8.85e-5, 1e-5},
      {11, -88, 0.128, 0.005},     {11, -87, 0.739, 0.005},   {11, -86, 0.973, 0.005},
      {11, -85, 0.999, 0.001},     {11, -84, 1, 0.001},
  };
  for (const Point& pt : points) {
    const double ps = ChunkSuccessRate(ModeB(pt.mbps), sinr(pt.rss_dbm), bits);
    EXPECT_NEAR(ps, pt.ps, pt.tol) << pt.mbps << " Mbit/s at " << pt.rss_dbm << " dBm";
  }
}

TEST(ErrorRateTest, SuccessIsMonotoneInSinrAndBoundedForEveryMode) {
  for (WifiStandard s : {WifiStandard::k80211b, WifiStandard::k80211a, WifiStandard::k80211g}) {
    for (const WifiMode& m : ModesFor(s)) {
      double prev = 0.0;
      for (double db = -20; db <= 40; db += 0.25) {
        const double ps = ChunkSuccessRate(m, DbToRatio(db), 8000);
        ASSERT_GE(ps, 0.0) << m.name << " " << db;
        ASSERT_LE(ps, 1.0) << m.name << " " << db;
        ASSERT_GE(ps, prev - 1e-15) << m.name << " at " << db << " dB";
        prev = ps;
      }
      EXPECT_GT(prev, 0.999999) << m.name;  // 40 dB decodes every mode
      EXPECT_LT(ChunkSuccessRate(m, DbToRatio(-10), 8000), 1e-12) << m.name;
      // Limits and hostile inputs.
      EXPECT_EQ(ChunkSuccessRate(m, std::numeric_limits<double>::infinity(), 8000), 1.0);
      EXPECT_LT(ChunkSuccessRate(m, 0.0, 8000), 1e-12) << m.name;
      EXPECT_LT(ChunkSuccessRate(m, -1.0, 8000), 1e-12) << m.name;
      EXPECT_LT(ChunkSuccessRate(m, std::numeric_limits<double>::quiet_NaN(), 8000), 1e-12);
      EXPECT_EQ(ChunkSuccessRate(m, 0.0, 0), 1.0);
      // More bits can only lose more.
      EXPECT_LE(ChunkSuccessRate(m, DbToRatio(12), 16000),
                ChunkSuccessRate(m, DbToRatio(12), 8000));
    }
  }
}

TEST(ErrorRateTest, FasterModesNeedMoreSinr) {
  // The SINR for 90 % success of a 1500-byte frame rises with the rate
  // within each family.
  auto threshold_db = [](const WifiMode& m) {
    for (double db = -10; db <= 40; db += 0.01) {
      if (ChunkSuccessRate(m, DbToRatio(db), 12000) >= 0.9) return db;
    }
    return 99.0;
  };
  for (WifiStandard s : {WifiStandard::k80211b, WifiStandard::k80211a}) {
    double prev = -99;
    for (const WifiMode& m : ModesFor(s)) {
      const double t = threshold_db(m);
      EXPECT_GT(t, prev) << m.name;
      prev = t;
    }
  }
  // 6 Mbit/s, 1000-byte frames: 10 % PER at 3.85 dB SNR in this model
  // (ns-3's NIST curve for 2000 bytes crosses 88.5 % success at 4 dB).
  const double t6 = [&] {
    for (double db = 0; db <= 10; db += 0.01)
      if (ChunkSuccessRate(ModeA(6), DbToRatio(db), 8000) >= 0.9) return db;
    return 99.0;
  }();
  EXPECT_GT(t6, 3.0);
  EXPECT_LT(t6, 4.5);
}

TEST(ErrorRateTest, FrameSuccessIsHeaderTimesPayload) {
  const double sinr = DbToRatio(6.0);
  // DSSS long PLCP: 48 header bits at 1 Mbit/s DBPSK.
  EXPECT_DOUBLE_EQ(FrameSuccessRate(ModeB(11), Preamble::kLong, sinr, 1500),
                   ChunkSuccessRate(ModeB(1), sinr, 48) * ChunkSuccessRate(ModeB(11), sinr, 12000));
  // Short PLCP: the header at 2 Mbit/s DQPSK.
  EXPECT_DOUBLE_EQ(FrameSuccessRate(ModeB(11), Preamble::kShort, sinr, 1500),
                   ChunkSuccessRate(ModeB(2), sinr, 48) * ChunkSuccessRate(ModeB(11), sinr, 12000));
  // OFDM: SIGNAL at 6 Mbit/s, payload charged in whole symbols.
  EXPECT_EQ(PayloadErrorBits(ModeA(54), 1500), 56u * 216u);
  EXPECT_DOUBLE_EQ(FrameSuccessRate(ModeA(54), Preamble::kLong, DbToRatio(22), 1500),
                   ChunkSuccessRate(ModeA(6), DbToRatio(22), 24) *
                       ChunkSuccessRate(ModeA(54), DbToRatio(22), 56 * 216));
  // The robust header hardly ever fails where the payload gets through.
  EXPECT_GT(ChunkSuccessRate(ModeB(1), DbToRatio(2), 48), 0.999);
}

}  // namespace
}  // namespace swarmnet
