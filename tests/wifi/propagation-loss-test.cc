// Path-loss models against independent references: the ITU-R P.525 free-space
// formula, ns-3's documented defaults, ns-2's WaveLAN thresholds, and the
// statistics of the normal distribution.
#include "swarmnet/wifi/propagation/propagation-loss.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/alloc-counter.h"
#include "swarmnet/core/geometry/obstacle-set.h"
#include "swarmnet/core/geometry/obstacle.h"
#include "swarmnet/wifi/ns2-wavelan.h"
#include "swarmnet/wifi/propagation/fresnel-obstruction.h"
#include "swarmnet/wifi/propagation/friis-loss.h"
#include "swarmnet/wifi/propagation/log-distance-loss.h"
#include "swarmnet/wifi/propagation/log-normal-shadowing.h"
#include "swarmnet/wifi/propagation/obstruction-loss-model.h"
#include "swarmnet/wifi/propagation/two-ray-ground-loss.h"

namespace swarmnet {
namespace {

LinkEnds At(double distance_m, double height_m = 1.5) {
  return {.tx = {0, 0}, .rx = {distance_m, 0}, .tx_height_m = height_m, .rx_height_m = height_m};
}

// ---------------------------------------------------------------- Friis

TEST(FriisLossTest, OneMetreAt2400MHz) {
  // 20 log10(4 pi / lambda), computed here as 20 log10(4 pi f) - 20 log10(c)
  // rather than through the model's d / lambda: 40.0520 dB.
  const double want = 20 * std::log10(4 * std::numbers::pi * 2.4e9) - 20 * std::log10(299792458.0);
  EXPECT_NEAR(want, 40.05, 0.005);
  EXPECT_NEAR(FriisLoss().LossDb(At(1), 2.4e9), want, 1e-9);
}

TEST(FriisLossTest, MatchesItuP525Formula) {
  // ITU-R P.525-4 eq. (4): L_bf = 32.45 + 20 log10 f(MHz) + 20 log10 d(km)
  // (32.45 = 20 log10(4 pi 1e9 / c), rounded; hence the 3 mdB tolerance).
  const FriisLoss friis;
  for (double f_mhz : {914.0, 2412.0, 5180.0}) {
    for (double d_km : {0.01, 0.1, 0.25, 1.0}) {
      const double want = 32.45 + 20 * std::log10(f_mhz) + 20 * std::log10(d_km);
      EXPECT_NEAR(friis.LossDb(At(d_km * 1000), f_mhz * 1e6), want, 3e-3) << f_mhz << " " << d_km;
    }
  }
  // 2.4 GHz at 100 m: 80.05 dB, the usual quoted figure.
  EXPECT_NEAR(friis.LossDb(At(100), 2.4e9), 80.05, 0.01);
}

TEST(FriisLossTest, InverseSquareLawAndSystemLoss) {
  const FriisLoss friis;
  // Doubling the distance costs 20 log10 2 = 6.0206 dB.
  EXPECT_NEAR(friis.LossDb(At(80), 2.4e9) - friis.LossDb(At(40), 2.4e9), 6.0206, 1e-4);
  const FriisLoss lossy({.system_loss_db = 3});
  EXPECT_NEAR(lossy.LossDb(At(40), 2.4e9) - friis.LossDb(At(40), 2.4e9), 3, 1e-12);
  // 2D: only the horizontal separation counts, along any direction.
  const LinkEnds diagonal{.tx = {1, 2}, .rx = {4, 6}};  // 5 m
  EXPECT_DOUBLE_EQ(friis.LossDb(diagonal, 2.4e9), friis.LossDb(At(5), 2.4e9));
}

TEST(FriisLossTest, NearFieldIsFlooredNeverNegativeOrNaN) {
  const FriisLoss friis;
  const double lambda = 299792458.0 / 2.4e9;
  // d = lambda / (4 pi) is where the law crosses 0 dB.
  EXPECT_NEAR(friis.LossDb(At(lambda / (4 * std::numbers::pi)), 2.4e9), 0, 1e-9);
  for (double d : {0.0, 1e-300, 1e-6, 1e-3, lambda / (8 * std::numbers::pi)}) {
    EXPECT_EQ(friis.LossDb(At(d), 2.4e9), 0) << d;
  }
  EXPECT_GT(friis.LossDb(At(0.02), 2.4e9), 0);
  const FriisLoss floored({.min_loss_db = 20});
  EXPECT_EQ(floored.LossDb(At(0), 2.4e9), 20);
  EXPECT_EQ(floored.LossDb(At(0.05), 2.4e9), 20);  // the law gives 14.0 dB here
  EXPECT_DOUBLE_EQ(floored.LossDb(At(100), 2.4e9), friis.LossDb(At(100), 2.4e9));
}

TEST(FriisLossTest, RejectsBadInput) {
  EXPECT_THROW(FriisLoss({.system_loss_db = -1}), std::invalid_argument);
  EXPECT_THROW(FriisLoss({.min_loss_db = std::numeric_limits<double>::quiet_NaN()}),
               std::invalid_argument);
  const FriisLoss friis;
  EXPECT_THROW(friis.LossDb(At(10), 0), std::invalid_argument);
  EXPECT_THROW(friis.LossDb(At(10), -2.4e9), std::invalid_argument);
  EXPECT_THROW(friis.LossDb(At(10), std::numeric_limits<double>::infinity()),
               std::invalid_argument);
}

// ---------------------------------------------------------------- log-distance

TEST(LogDistanceLossTest, DefaultReferenceLossIsNs3FriisAt5150MHz) {
  // ns-3 documents L0 = 46.6777 dB as Friis at 1 m for 5.15 GHz. That figure
  // follows from c = 3e8 m/s: 20 log10(4 pi 5.15e9 / 3e8) = 46.6779 dB.
  const double ns3_friis = 20 * std::log10(4 * std::numbers::pi * 5.15e9 / 3e8);
  EXPECT_NEAR(ns3_friis, 46.6777, 3e-4);
  EXPECT_EQ(LogDistanceLoss().Options().reference_loss_db, 46.6777);
  // With the exact c (as FriisLoss uses) it is 46.6839 dB: the default sits
  // 0.0062 dB below true free space at 1 m, kept for parity with ns-3.
  const double exact = FriisLoss().LossDb(At(1), 5.15e9);
  EXPECT_NEAR(exact, 46.6839, 1e-4);
  EXPECT_NEAR(exact - 46.6777, 20 * std::log10(3e8 / 299792458.0), 3e-4);
}

TEST(LogDistanceLossTest, DefaultsAt10And100Metres) {
  // n = 3: +30 dB per decade beyond d0 = 1 m.
  const LogDistanceLoss model;
  EXPECT_NEAR(model.LossDb(At(10), 5.15e9), 76.6777, 1e-9);
  EXPECT_NEAR(model.LossDb(At(100), 5.15e9), 106.6777, 1e-9);
  // The frequency is not used: L0 fixes it.
  EXPECT_EQ(model.LossDb(At(100), 2.4e9), model.LossDb(At(100), 5.15e9));
}

TEST(LogDistanceLossTest, InsideReferenceDistanceIsL0) {
  const LogDistanceLoss model(
      {.exponent = 3.5, .reference_distance_m = 10, .reference_loss_db = 60});
  for (double d : {0.0, 0.5, 9.99, 10.0}) EXPECT_EQ(model.LossDb(At(d), 2.4e9), 60) << d;
  // 35 dB per decade: 100 m is 35 dB above 10 m; 20 m is 35 log10 2 = 10.536 dB above.
  EXPECT_NEAR(model.LossDb(At(100), 2.4e9), 95, 1e-9);
  EXPECT_NEAR(model.LossDb(At(20), 2.4e9), 70.536, 1e-3);
}

TEST(LogDistanceLossTest, ExponentTwoFromFrequencyIsFriis) {
  // n = 2 with L0 = Friis(d0) reproduces free space beyond d0.
  const auto model = LogDistanceLoss::ForFrequency(2.4e9, 2, 1);
  const FriisLoss friis;
  for (double d : {1.0, 3.0, 47.0, 1234.0}) {
    EXPECT_NEAR(model.LossDb(At(d), 2.4e9), friis.LossDb(At(d), 2.4e9), 1e-9) << d;
  }
  EXPECT_THROW(LogDistanceLoss({.reference_distance_m = 0}), std::invalid_argument);
  EXPECT_THROW(LogDistanceLoss({.exponent = -1}), std::invalid_argument);
}

// ---------------------------------------------------------------- two-ray ground

TEST(TwoRayGroundLossTest, CrossoverDistance) {
  // dc = 4 pi ht hr f / c = 4 pi 2.25 914e6 / 299792458 = 86.2021 m.
  EXPECT_NEAR(TwoRayGroundLoss::CrossoverDistanceM(1.5, 1.5, 914e6), 86.2021, 1e-4);
}

TEST(TwoRayGroundLossTest, FriisBelowCrossoverAndContinuousAtIt) {
  const TwoRayGroundLoss two_ray;
  const FriisLoss friis;
  const double dc = TwoRayGroundLoss::CrossoverDistanceM(1.5, 1.5, 914e6);
  for (double d : {0.0, 1.0, 10.0, 50.0, dc * 0.999}) {
    EXPECT_EQ(two_ray.LossDb(At(d), 914e6), friis.LossDb(At(d), 914e6)) << d;
  }
  // Both branches at dc agree, and the loss is continuous across it.
  EXPECT_NEAR(two_ray.LossDb(At(dc), 914e6), friis.LossDb(At(dc), 914e6), 1e-9);
  EXPECT_NEAR(two_ray.LossDb(At(dc * (1 + 1e-9)), 914e6),
              two_ray.LossDb(At(dc * (1 - 1e-9)), 914e6), 1e-6);
  // Beyond dc: 40 dB per decade, 12.04 dB per doubling, frequency-free.
  EXPECT_NEAR(two_ray.LossDb(At(400), 914e6) - two_ray.LossDb(At(200), 914e6), 12.0412, 1e-4);
  EXPECT_EQ(two_ray.LossDb(At(400), 914e6), two_ray.LossDb(At(400), 900e6));
}

TEST(TwoRayGroundLossTest, Ns2WaveLanThresholds) {
  // ns-2's default WirelessPhy: RXThresh_ 3.652e-10 W is the received power at
  // 250 m and CSThresh_ 1.559e-11 W at 550 m, under two-ray ground with
  // Pt = 0.28183815 W, Gt = Gr = 1, ht = hr = 1.5 m, 914 MHz, L = 1.
  using P = Ns2WaveLanPreset;
  const TwoRayGroundLoss two_ray({.system_loss_db = P::kSystemLossDb});
  auto rx_w = [&](double d) {
    return P::kTxPowerW *
           std::pow(10.0, -two_ray.LossDb(At(d, P::kAntennaHeightM), P::kFrequencyHz) / 10);
  };
  EXPECT_NEAR(rx_w(P::kRxRangeM) / P::kRxThresholdW, 1, 0.005);
  EXPECT_NEAR(rx_w(P::kCsRangeM) / P::kCsThresholdW, 1, 0.005);
  // Both ranges are in the reflected-ray regime, so the frequency is not what
  // makes them match.
  EXPECT_GT(P::kRxRangeM, TwoRayGroundLoss::CrossoverDistanceM(1.5, 1.5, P::kFrequencyHz));
}

TEST(TwoRayGroundLossTest, PresetDbmMatchWatts) {
  using P = Ns2WaveLanPreset;
  auto dbm = [](double w) { return 10 * std::log10(w * 1e3); };
  EXPECT_NEAR(P::kTxPowerDbm, dbm(P::kTxPowerW), 1e-6);
  EXPECT_NEAR(P::kTxPowerDbm, 24.5, 1e-5);
  EXPECT_NEAR(P::kRxThresholdDbm, dbm(P::kRxThresholdW), 1e-6);
  EXPECT_NEAR(P::kCsThresholdDbm, dbm(P::kCsThresholdW), 1e-6);
}

TEST(TwoRayGroundLossTest, UnequalHeights) {
  // ht = 3, hr = 1: dc = 4 pi 3 f / c; beyond it L = 40 log10 d - 20 log10 3.
  const TwoRayGroundLoss two_ray({.system_loss_db = 1});
  const LinkEnds link{.tx = {0, 0}, .rx = {0, 500}, .tx_height_m = 3, .rx_height_m = 1};
  EXPECT_NEAR(two_ray.LossDb(link, 2.4e9), 40 * std::log10(500.0) - 20 * std::log10(3.0) + 1, 1e-9);
  LinkEnds bad = link;
  bad.rx_height_m = 0;
  EXPECT_THROW(two_ray.LossDb(bad, 2.4e9), std::invalid_argument);
}

// ---------------------------------------------------------------- shadowing

LinkEnds Between(uint32_t a, uint32_t b) {
  return {.tx = {0, 0}, .rx = {100, 0}, .tx_node = a, .rx_node = b};
}

TEST(LogNormalShadowingTest, PerLinkDrawsAreNormalWithSigma) {
  const double sigma = 6;
  const LogNormalShadowing model(1, 1, {.sigma_db = sigma});
  std::vector<double> x;
  for (uint32_t a = 0; a < 200; ++a) {
    for (uint32_t b = a + 1; b < 200; ++b) x.push_back(model.LossDb(Between(a, b), 2.4e9));
  }
  const double n = static_cast<double>(x.size());  // 19900 links
  double mean = 0;
  for (double v : x) mean += v;
  mean /= n;
  double var = 0;
  for (double v : x) var += (v - mean) * (v - mean);
  const double sd = std::sqrt(var / (n - 1));
  // 4 standard errors: sigma / sqrt(n) for the mean, ~sigma / sqrt(2 n) for sd.
  EXPECT_NEAR(mean, 0, 4 * sigma / std::sqrt(n));
  EXPECT_NEAR(sd, sigma, 4 * sigma / std::sqrt(2 * n));
  // Kolmogorov-Smirnov against N(0, sigma^2); 1.63 / sqrt(n) is the 1% level.
  std::sort(x.begin(), x.end());
  const boost::math::normal_distribution<double> normal(0, sigma);
  double d = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    const double f = boost::math::cdf(normal, x[i]);
    d = std::max({d, f - static_cast<double>(i) / n, static_cast<double>(i + 1) / n - f});
  }
  EXPECT_LT(d, 1.63 / std::sqrt(n));
}

TEST(LogNormalShadowingTest, SymmetricReproducibleAndOrderFree) {
  const LogNormalShadowing model(7, 3);
  EXPECT_TRUE(model.IsCacheable());
  EXPECT_EQ(model.SigmaDb(), 4);
  std::vector<double> forward;
  for (uint32_t a = 0; a < 30; ++a) {
    for (uint32_t b = 0; b < 30; ++b) {
      const double v = model.LossDb(Between(a, b), 2.4e9);
      EXPECT_EQ(v, model.LossDb(Between(b, a), 2.4e9)) << a << " " << b;  // reciprocal
      EXPECT_EQ(v, model.LossDb(Between(a, b), 5e9));                     // a link keeps its draw
      forward.push_back(v);
    }
  }
  // A second model with the same seed and run, evaluated backwards.
  const LogNormalShadowing again(7, 3);
  size_t i = forward.size();
  for (uint32_t a = 30; a-- > 0;) {
    for (uint32_t b = 30; b-- > 0;) EXPECT_EQ(again.LossDb(Between(a, b), 2.4e9), forward[--i]);
  }
  // Another run (or seed, or stream name) gives other draws.
  const LogNormalShadowing other_run(7, 4);
  const LogNormalShadowing other_seed(8, 3);
  const LogNormalShadowing other_name(7, 3, {.stream_name = "shadowing-2"});
  int same_run = 0, same_seed = 0, same_name = 0;
  for (uint32_t b = 1; b < 30; ++b) {
    const double v = model.LossDb(Between(0, b), 2.4e9);
    same_run += v == other_run.LossDb(Between(0, b), 2.4e9);
    same_seed += v == other_seed.LossDb(Between(0, b), 2.4e9);
    same_name += v == other_name.LossDb(Between(0, b), 2.4e9);
  }
  EXPECT_EQ(same_run, 0);
  EXPECT_EQ(same_seed, 0);
  EXPECT_EQ(same_name, 0);
  // Distinct links differ.
  EXPECT_NE(model.LossDb(Between(1, 2), 2.4e9), model.LossDb(Between(1, 3), 2.4e9));
}

TEST(LogNormalShadowingTest, LinkKeyIsUnorderedAndInjective) {
  static_assert(LogNormalShadowing::LinkKey(3, 9) == LogNormalShadowing::LinkKey(9, 3));
  static_assert(LogNormalShadowing::LinkKey(1, 2) != LogNormalShadowing::LinkKey(2, 2));
  static_assert(LogNormalShadowing::LinkKey(0, 0xffffffffu) == 0xffffffffull);
  static_assert(LogNormalShadowing::LinkKey(1, 0) == 1);
  static_assert(LogNormalShadowing::LinkKey(1, 1) == 0x100000001ull);
}

TEST(LogNormalShadowingTest, PerPacketRedrawsEveryCall) {
  const LogNormalShadowing model(1, 1, {.sigma_db = 8, .per_packet = true});
  EXPECT_FALSE(model.IsCacheable());
  const LinkEnds link = Between(4, 5);
  std::vector<double> x;
  for (int i = 0; i < 20000; ++i) x.push_back(model.LossDb(link, 2.4e9));
  EXPECT_NE(x[0], x[1]);
  const double n = static_cast<double>(x.size());
  double mean = 0, sq = 0;
  for (double v : x) mean += v;
  mean /= n;
  for (double v : x) sq += (v - mean) * (v - mean);
  EXPECT_NEAR(mean, 0, 4 * 8 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sq / (n - 1)), 8, 4 * 8 / std::sqrt(2 * n));
  // The sequence itself is reproducible from (seed, run).
  const LogNormalShadowing again(1, 1, {.sigma_db = 8, .per_packet = true});
  for (int i = 0; i < 100; ++i) EXPECT_EQ(again.LossDb(Between(9, 9), 2.4e9), x[size_t(i)]);
}

TEST(LogNormalShadowingTest, ZeroSigmaAndBadSigma) {
  const LogNormalShadowing zero(1, 1, {.sigma_db = 0});
  EXPECT_EQ(zero.LossDb(Between(1, 2), 2.4e9), 0);
  EXPECT_THROW(LogNormalShadowing(1, 1, {.sigma_db = -1}), std::invalid_argument);
  EXPECT_THROW(LogNormalShadowing(1, 1, {.sigma_db = std::numeric_limits<double>::infinity()}),
               std::invalid_argument);
}

// ---------------------------------------------------------------- obstruction adapter

TEST(ObstructionLossModelTest, WavelengthFromFrequency) {
  // The hand-worked case of fresnel-obstruction-test.cc (P.526 eq. 32 at
  // lambda = c / 2.4 GHz): circle R = 3 at (10, 0.5) across a 20 m link,
  // 25.8489 dB.
  ObstacleSet world;
  world.Add(Obstacle::Circle({10, 0.5}, 3));
  const FresnelObstructionLoss fresnel(world, {.knife_edge = KnifeEdgeMethod::kApprox});
  const ObstructionLossModel model(fresnel);
  const LinkEnds link{.tx = {0, 0}, .rx = {20, 0}};
  EXPECT_NEAR(model.LossDb(link, 2.4e9), 25.8489, 1e-3);
  EXPECT_EQ(model.LossDb(link, 5.2e9), fresnel.LossDb({0, 0}, {20, 0}, 299792458.0 / 5.2e9));
  EXPECT_TRUE(model.IsCacheable());
  EXPECT_STREQ(model.Name(), "fresnel-obstruction");
  EXPECT_THROW(model.LossDb(link, 0), std::invalid_argument);
}

// ---------------------------------------------------------------- chain

// A term with a fixed value, to see exactly what the chain adds.
class ConstantLoss final : public PropagationLossModel {
 public:
  explicit ConstantLoss(double db, bool cacheable = true) : db_(db), cacheable_(cacheable) {}
  double LossDb(const LinkEnds&, double) const override { return db_; }
  bool IsCacheable() const override { return cacheable_; }
  const char* Name() const override { return "constant"; }

 private:
  double db_;
  bool cacheable_;
};

TEST(PropagationLossChainTest, SumsTermsInOrderWithBreakdown) {
  PropagationLossChain chain;
  EXPECT_TRUE(chain.Empty());
  EXPECT_EQ(chain.LossDb(At(10), 2.4e9), 0);
  chain.Emplace<FriisLoss>();
  chain.Add(std::make_unique<ConstantLoss>(7.5));
  chain.Emplace<LogNormalShadowing>(uint64_t{1}, uint64_t{1});
  ASSERT_EQ(chain.Size(), 3u);
  EXPECT_STREQ(chain.Term(0).Name(), "friis");
  EXPECT_STREQ(chain.Term(1).Name(), "constant");
  EXPECT_STREQ(chain.Term(2).Name(), "log-normal-shadowing");
  EXPECT_THROW(chain.Term(3), std::out_of_range);

  const LinkEnds link{.tx = {0, 0}, .rx = {60, 80}, .tx_node = 2, .rx_node = 5};  // 100 m
  const double friis = FriisLoss().LossDb(link, 2.4e9);
  const double shadow = LogNormalShadowing(1, 1).LossDb(link, 2.4e9);
  EXPECT_NE(shadow, 0);
  EXPECT_DOUBLE_EQ(chain.LossDb(link, 2.4e9), friis + 7.5 + shadow);
  std::vector<double> parts{1, 2, 3, 4, 5};  // stale contents are replaced
  EXPECT_DOUBLE_EQ(chain.LossDb(link, 2.4e9, &parts), friis + 7.5 + shadow);
  ASSERT_EQ(parts.size(), 3u);
  EXPECT_EQ(parts[0], friis);
  EXPECT_EQ(parts[1], 7.5);
  EXPECT_EQ(parts[2], shadow);
  EXPECT_THROW(chain.Add(nullptr), std::invalid_argument);
}

TEST(PropagationLossChainTest, CacheableOnlyIfEveryTermIs) {
  PropagationLossChain chain;
  EXPECT_TRUE(chain.IsCacheable());
  chain.Emplace<TwoRayGroundLoss>();
  chain.Emplace<LogNormalShadowing>(uint64_t{1}, uint64_t{1});
  EXPECT_TRUE(chain.IsCacheable());
  chain.Emplace<LogNormalShadowing>(uint64_t{1}, uint64_t{1},
                                    LogNormalShadowingOptions{.per_packet = true});
  EXPECT_FALSE(chain.IsCacheable());
  // Nested: an uncacheable term deep inside makes the outer chain uncacheable.
  PropagationLossChain outer;
  auto inner = std::make_unique<PropagationLossChain>();
  inner->Add(std::make_unique<ConstantLoss>(1, false));
  outer.Add(std::move(inner));
  outer.Add(std::make_unique<ConstantLoss>(2));
  EXPECT_FALSE(outer.IsCacheable());
  EXPECT_EQ(outer.LossDb(At(1), 2.4e9), 3);
}

TEST(PropagationLossChainTest, TotalIsFlooredAtZeroByDefault) {
  PropagationLossChain chain;
  chain.Emplace<FriisLoss>();  // 40.05 dB at 1 m, 2.4 GHz
  chain.Add(std::make_unique<ConstantLoss>(-50));
  std::vector<double> parts;
  EXPECT_EQ(chain.LossDb(At(1), 2.4e9, &parts), 0);
  EXPECT_NEAR(parts[0] + parts[1], -9.948, 1e-3);  // the breakdown stays raw
  PropagationLossChain raw(-std::numeric_limits<double>::infinity());
  raw.Emplace<FriisLoss>();
  raw.Add(std::make_unique<ConstantLoss>(-50));
  EXPECT_NEAR(raw.LossDb(At(1), 2.4e9), -9.948, 1e-3);
  EXPECT_THROW(PropagationLossChain(std::numeric_limits<double>::quiet_NaN()),
               std::invalid_argument);
}

TEST(PropagationLossChainTest, EvaluationDoesNotAllocate) {
  ObstacleSet world;
  world.Add(Obstacle::Circle({50, 1}, 2));
  const FresnelObstructionLoss fresnel(world);
  PropagationLossChain chain;
  chain.Emplace<TwoRayGroundLoss>();
  chain.Emplace<LogDistanceLoss>();
  chain.Emplace<FriisLoss>();
  chain.Emplace<LogNormalShadowing>(uint64_t{3}, uint64_t{1});
  chain.Emplace<LogNormalShadowing>(uint64_t{3}, uint64_t{1},
                                    LogNormalShadowingOptions{.per_packet = true});
  chain.Emplace<ObstructionLossModel>(fresnel);
  std::vector<double> parts;
  parts.reserve(chain.Size());
  double sink = 0;
  const test::AllocationScope scope;
  for (uint32_t i = 0; i < 1000; ++i) {
    const LinkEnds link{.tx = {0, 0}, .rx = {double(i % 300) + 0.5, 0}, .tx_node = i, .rx_node = 7};
    sink += chain.LossDb(link, 2.412e9);
    sink += chain.LossDb(link, 2.412e9, &parts);
  }
  EXPECT_EQ(scope.Count(), 0u);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace swarmnet
