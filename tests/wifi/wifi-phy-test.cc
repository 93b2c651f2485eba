// The PHY and channel together: reception thresholds, SINR-based errors
// against the analytical error model, capture, half duplex, carrier sense,
// propagation delay and the spatial index.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "swarmnet/core/mobility-model.h"
#include "swarmnet/core/simulation.h"
#include "swarmnet/wifi/channel/wireless-channel.h"
#include "swarmnet/wifi/phy/error-rate.h"
#include "swarmnet/wifi/phy/noise.h"
#include "swarmnet/wifi/phy/wifi-phy.h"
#include "swarmnet/wifi/propagation/friis-loss.h"
#include "swarmnet/wifi/propagation/log-distance-loss.h"
#include "swarmnet/wifi/propagation/two-ray-ground-loss.h"

namespace swarmnet {
namespace {

constexpr double kC = 299792458.0;

// A small world: nodes at fixed positions on one channel with a loss chain.
struct World {
  Simulation sim;
  WirelessChannel* channel = nullptr;
  std::vector<std::unique_ptr<ConstantPositionMobility>> mob;
  std::vector<std::unique_ptr<WifiPhy>> phys;

  explicit World(std::unique_ptr<PropagationLossChain> chain = nullptr,
                 WirelessChannelConfig cfg = {}) {
    if (!chain) {
      chain = std::make_unique<PropagationLossChain>();
      chain->Emplace<FriisLoss>();
    }
    channel =
        &sim.Make<WirelessChannel>(sim, std::move(chain), ConstantSpeedPropagationDelay(), cfg);
  }
  WifiPhy& Add(Vec2 p, WifiPhyConfig cfg = {}) {
    mob.push_back(std::make_unique<ConstantPositionMobility>(p));
    phys.push_back(std::make_unique<WifiPhy>(sim, cfg, static_cast<uint32_t>(phys.size())));
    channel->Attach(*phys.back(), *mob.back());
    return *phys.back();
  }
};

const WifiMode& Mode(WifiStandard s, double mbps) { return *FindMode(s, mbps); }

struct RxLog {
  int ok = 0;
  std::vector<RxDropReason> drops;
  std::vector<RxInfo> infos;
  std::vector<Time> ok_times;
  void Watch(Simulation& sim, WifiPhy& phy) {
    phy.rx_ok.Connect([this, &sim](const Packet&, const RxInfo& i) {
      ++ok;
      infos.push_back(i);
      ok_times.push_back(sim.Now());
    });
    phy.rx_drop.Connect([this](const Packet&, RxDropReason r) { drops.push_back(r); });
  }
};

TEST(WifiPhy, ReceivesWithFriisPowerAndPropagationDelay) {
  World w;
  WifiPhy& a = w.Add({0, 0});
  WifiPhy& b = w.Add({30, 40});  // 50 m
  RxLog log;
  log.Watch(w.sim, b);
  const WifiMode& m = Mode(WifiStandard::k80211b, 1);
  a.Send(Packet(1000), m);
  w.sim.Run();
  ASSERT_EQ(log.ok, 1);
  // Friis at 50 m, 2412 MHz (channel 1), computed independently here.
  const double lambda = kC / 2412e6;
  const double expect_dbm = 16.0206 - 20 * std::log10(4 * M_PI * 50 / lambda);
  EXPECT_NEAR(log.infos[0].rx_power_dbm, expect_dbm, 1e-6);
  // Ends after delay + PPDU duration: 192 us + 1000*8 us at 1 Mb/s.
  const Time delay = NanoSeconds(static_cast<int64_t>(std::llround(50 / kC * 1e9)));
  EXPECT_EQ(log.ok_times[0], delay + MicroSeconds(192 + 8000));
  EXPECT_EQ(b.GetCounters().rx_ok, 1u);
}

TEST(WifiPhy, BelowSensitivityIsNotDecoded) {
  World w;
  WifiPhy& a = w.Add({0, 0});
  WifiPhyConfig deaf;
  deaf.rx_sensitivity_dbm = -40;  // Friis at 50 m gives about -58 dBm
  WifiPhy& b = w.Add({50, 0}, deaf);
  RxLog log;
  log.Watch(w.sim, b);
  a.Send(Packet(100), Mode(WifiStandard::k80211b, 1));
  w.sim.Run();
  EXPECT_EQ(log.ok, 0);
  ASSERT_EQ(log.drops.size(), 1u);
  EXPECT_EQ(log.drops[0], RxDropReason::kBelowSensitivity);
}

// The fraction of frames received at a fixed SNR matches the analytical
// frame success rate (binomial test at ~4.5 sigma).
TEST(WifiPhy, SuccessFractionMatchesErrorModel) {
  for (double mbps : {1.0, 11.0}) {
    auto chain = std::make_unique<PropagationLossChain>();
    chain->Emplace<LogDistanceLoss>();
    World w(std::move(chain));
    const WifiMode& m = Mode(WifiStandard::k80211b, mbps);
    // Find a distance where the 500-byte frame success rate is ~0.5.
    WifiPhyConfig cfg;
    WifiPhy& a = w.Add({0, 0}, cfg);
    double lo = 1, hi = 5000, d = 0;
    const double noise_w = a.NoiseW();
    auto psr_at = [&](double dist) {
      const double loss = 46.6777 + 30 * std::log10(dist);
      const double sinr = DbmToW(cfg.tx_power_dbm - loss) / noise_w;
      return FrameSuccessRate(m, Preamble::kLong, sinr, 500);
    };
    for (int i = 0; i < 100; ++i) {
      d = 0.5 * (lo + hi);
      (psr_at(d) > 0.5 ? lo : hi) = d;
    }
    WifiPhy& b = w.Add({d, 0}, cfg);
    RxLog log;
    log.Watch(w.sim, b);
    const int n = 2000;
    for (int i = 0; i < n; ++i)
      w.sim.ScheduleAt(MilliSeconds(10) * i, [&] { a.Send(Packet(500), m); });
    w.sim.Run();
    const double p = psr_at(d);
    const double sigma = std::sqrt(p * (1 - p) / n);
    EXPECT_NEAR(static_cast<double>(log.ok) / n, p, 4.5 * sigma)
        << mbps << " Mb/s at " << d << " m";
    EXPECT_EQ(log.ok + static_cast<int>(log.drops.size()), n);
  }
}

// Two frames of the same mode from a (node 0, first) and c (node 1, `late`
// later) at receiver b (node 2), with the PHY config `rx` at b; b's log.
struct TwoFrames {
  World w;
  RxLog log;
  WifiPhy* b = nullptr;
  TwoFrames(Vec2 first_at, Vec2 second_at, const WifiPhyConfig& rx, const WifiMode& m, Time late,
            uint32_t bytes = 500) {
    WifiPhy& a = w.Add(first_at);
    WifiPhy& c = w.Add(second_at);
    b = &w.Add({0, 0}, rx);
    log.Watch(w.sim, *b);
    a.Send(Packet(bytes), m);
    w.sim.Schedule(late, [&c, &m, bytes] { c.Send(Packet(bytes), m); });
    w.sim.Run();
  }
};

WifiPhyConfig Rx(InterferenceModel i, CaptureModel c, double margin_db = 10) {
  WifiPhyConfig cfg;
  cfg.interference = i;
  cfg.capture = c;
  cfg.capture_margin_db = margin_db;
  return cfg;
}

TEST(WifiPhy, DefaultsAreNoiseLikeInterferenceAndSimpleCapture) {
  const WifiPhyConfig cfg;
  EXPECT_EQ(cfg.interference, InterferenceModel::kNoiseLike);
  EXPECT_EQ(cfg.capture, CaptureModel::kSimple);
  EXPECT_EQ(cfg.capture_margin_db, 10);
  EXPECT_EQ(EnumToString(InterferenceModel::kNoDespreading), "no-despreading");
  EXPECT_EQ(EnumToString(CaptureModel::kCollision), "collision");
}

// Equal power, the second frame after the first's header. No despreading
// gain for interference: a 0 dB 11 Mbit/s tail ruins the first frame.
TEST(WifiPhy, NoDespreadingEqualPowerCollisionDestroysBothAndLateFrameIsBusyRx) {
  TwoFrames t({-20, 0}, {20, 0}, Rx(InterferenceModel::kNoDespreading, CaptureModel::kNone),
              Mode(WifiStandard::k80211b, 11), MicroSeconds(300), 1000);
  EXPECT_EQ(t.log.ok, 0);
  ASSERT_EQ(t.log.drops.size(), 2u);
  EXPECT_EQ(t.log.drops[0], RxDropReason::kBusyRx);  // c's frame: receiver locked on a's
  EXPECT_EQ(t.log.drops[1], RxDropReason::kSinr);    // a's frame: 0 dB SINR over its tail
}

// At 1 Mbit/s the two interference models part: with the despreading gain
// (noise-like, ns-3) the first frame decodes at 0 dB SINR (Eb/N0 = 22, i.e.
// 13.4 dB); without it, only a 20 dB weaker interferer lets it through.
TEST(WifiPhy, InterferenceModelDecidesAnEqualPowerOneMbitOverlap) {
  const WifiMode& m = Mode(WifiStandard::k80211b, 1);
  for (InterferenceModel im : {InterferenceModel::kNoiseLike, InterferenceModel::kNoDespreading}) {
    for (double interferer_x : {20.0, 200.0}) {  // equal power / 20 dB weaker (Friis)
      TwoFrames t({-20, 0}, {interferer_x, 0}, Rx(im, CaptureModel::kNone), m, MicroSeconds(300));
      const bool expect_ok = im == InterferenceModel::kNoiseLike || interferer_x == 200.0;
      ASSERT_EQ(t.log.ok, expect_ok ? 1 : 0) << EnumToString(im) << " " << interferer_x;
      if (expect_ok) {
        EXPECT_EQ(t.log.infos[0].tx_node, 0u);
      }
    }
  }
}

// min_sinr_db is the SINR the decision used: P / (N + I) noise-like,
// P / (N + 22 I) without despreading gain, over the 22 MHz noise.
TEST(WifiPhy, MinSinrIsTheSinrOfTheDecision) {
  const WifiMode& m = Mode(WifiStandard::k80211b, 1);
  for (InterferenceModel im : {InterferenceModel::kNoiseLike, InterferenceModel::kNoDespreading}) {
    TwoFrames t({-20, 0}, {200, 0}, Rx(im, CaptureModel::kNone), m, MicroSeconds(300));
    ASSERT_EQ(t.log.ok, 1) << EnumToString(im);
    const RxInfo& info = t.log.infos[0];
    const double p = DbmToW(info.rx_power_dbm);
    const double n = t.b->NoiseW(m);
    // The interferer's power at b, from Friis at 200 m (same as a's at 20 m, -20 dB).
    const double i = p * std::pow(20.0 / 200.0, 2);
    const double g = im == InterferenceModel::kNoiseLike ? 1 : 22;
    EXPECT_NEAR(info.min_sinr_db, RatioToDb(p / (n + g * i)), 1e-9) << EnumToString(im);
    EXPECT_NEAR(info.snr_db, RatioToDb(p / n), 1e-9);
    EXPECT_LT(info.min_sinr_db, info.snr_db);
  }
}

// ns-2 CPThresh: the frame being received survives a later one that is at
// least the margin weaker; a stronger (or not weak enough) later frame
// destroys both, even after the header.
TEST(WifiPhy, MarginCaptureKeepsTheFirstOnlyIfMarginStrongerElseBothAreLost) {
  const WifiMode& m = Mode(WifiStandard::k80211b, 2);
  {  // later frame 20 dB weaker: kept
    TwoFrames t({-20, 0}, {200, 0}, Rx(InterferenceModel::kNoiseLike, CaptureModel::kMargin), m,
                MicroSeconds(400));
    ASSERT_EQ(t.log.ok, 1);
    EXPECT_EQ(t.log.infos[0].tx_node, 0u);
    ASSERT_EQ(t.log.drops.size(), 1u);
    EXPECT_EQ(t.log.drops[0], RxDropReason::kBusyRx);
  }
  {  // 20 dB weaker, but the margin is 25 dB: both lost
    TwoFrames t({-20, 0}, {200, 0}, Rx(InterferenceModel::kNoiseLike, CaptureModel::kMargin, 25), m,
                MicroSeconds(400));
    EXPECT_EQ(t.log.ok, 0);
    ASSERT_EQ(t.log.drops.size(), 2u);
    EXPECT_EQ(t.log.drops[0], RxDropReason::kCollision);
    EXPECT_EQ(t.log.drops[1], RxDropReason::kCollision);
    EXPECT_EQ(t.b->GetCounters().drop_collision, 2u);
  }
  {  // later frame ~26 dB stronger, inside the preamble: ns-2 does not capture it
    TwoFrames t({-100, 0}, {5, 0}, Rx(InterferenceModel::kNoiseLike, CaptureModel::kMargin), m,
                MicroSeconds(10));
    EXPECT_EQ(t.log.ok, 0);
    EXPECT_EQ(t.b->GetCounters().drop_collision, 2u);
    EXPECT_EQ(t.b->GetCounters().captures, 0u);
  }
}

// ns-3 SimpleFrameCaptureModel: a later frame more than the margin stronger
// takes over within 16 us of the first frame's start, not after.
TEST(WifiPhy, SimpleCaptureSwitchesOnlyWithinTheWindowAndAboveTheMargin) {
  const WifiMode& m = Mode(WifiStandard::k80211b, 2);
  // Propagation: 100 m is 333.6 ns, 5 m 16.7 ns; send offsets account for it.
  for (int64_t late_us : {10, 20}) {
    TwoFrames t({-100, 0}, {5, 0}, Rx(InterferenceModel::kNoiseLike, CaptureModel::kSimple), m,
                MicroSeconds(late_us));
    if (late_us == 10) {
      EXPECT_EQ(t.b->GetCounters().captures, 1u);
      ASSERT_EQ(t.log.ok, 1);
      EXPECT_EQ(t.log.infos[0].tx_node, 1u);
      ASSERT_FALSE(t.log.drops.empty());
      EXPECT_EQ(t.log.drops[0], RxDropReason::kCaptured);
    } else {
      EXPECT_EQ(t.b->GetCounters().captures, 0u);
      EXPECT_EQ(t.log.ok, 0);  // the weak one is ruined by the strong tail, the strong one ignored
    }
  }
  // Margin 30 dB > the ~26 dB difference: no capture even inside the window.
  TwoFrames t({-100, 0}, {5, 0}, Rx(InterferenceModel::kNoiseLike, CaptureModel::kSimple, 30), m,
              MicroSeconds(10));
  EXPECT_EQ(t.b->GetCounters().captures, 0u);
}

// Bianchi's assumption: any overlap with another detected signal destroys
// the frame, whatever the powers (a 20 dB weaker interferer here), and the
// frame that arrived second is lost as well.
TEST(WifiPhy, CollisionCaptureDestroysEveryOverlappingFrame) {
  const WifiMode& m = Mode(WifiStandard::k80211b, 1);
  TwoFrames t({-20, 0}, {200, 0}, Rx(InterferenceModel::kNoiseLike, CaptureModel::kCollision), m,
              MicroSeconds(400));
  EXPECT_EQ(t.log.ok, 0);
  ASSERT_EQ(t.log.drops.size(), 2u);
  EXPECT_EQ(t.log.drops[0], RxDropReason::kCollision);
  EXPECT_EQ(t.log.drops[1], RxDropReason::kCollision);
  // Without overlap both get through.
  TwoFrames apart({-20, 0}, {200, 0}, Rx(InterferenceModel::kNoiseLike, CaptureModel::kCollision),
                  m, MilliSeconds(10));
  EXPECT_EQ(apart.log.ok, 2);
}

// A signal already on air when the reception starts (it arrived while the
// receiver was transmitting) also collides under kCollision, but not under
// kNone with the despreading gain.
TEST(WifiPhy, CollisionCaptureCountsASignalAlreadyOnAir) {
  for (CaptureModel cm : {CaptureModel::kCollision, CaptureModel::kNone}) {
    World w;
    WifiPhy& a = w.Add({-20, 0});
    WifiPhy& c = w.Add({200, 0});
    WifiPhy& b = w.Add({0, 0}, Rx(InterferenceModel::kNoiseLike, cm));
    RxLog log;
    log.Watch(w.sim, b);
    const WifiMode& m = Mode(WifiStandard::k80211b, 1);
    b.Send(Packet(20), m);                                               // b busy for 352 us
    w.sim.Schedule(MicroSeconds(100), [&] { c.Send(Packet(500), m); });  // arrives during b's tx
    w.sim.Schedule(MicroSeconds(600), [&] { a.Send(Packet(100), m); });  // after b's tx
    w.sim.Run();
    EXPECT_EQ(log.ok, cm == CaptureModel::kCollision ? 0 : 1) << EnumToString(cm);
  }
}

// 802.11g: an OFDM frame's SNR is over the 20 MHz noise bandwidth, a DSSS
// frame's over 22 MHz, on the same PHY.
TEST(WifiPhy, Ieee80211gUsesEachModesNoiseBandwidth) {
  World w;
  WifiPhyConfig g;
  g.standard = WifiStandard::k80211g;
  WifiPhy& a = w.Add({0, 0}, g);
  WifiPhy& b = w.Add({30, 0}, g);
  RxLog log;
  log.Watch(w.sim, b);
  const WifiMode& ofdm = Mode(WifiStandard::k80211g, 6);
  const WifiMode& dsss = Mode(WifiStandard::k80211g, 1);
  EXPECT_DOUBLE_EQ(b.NoiseW(ofdm), NoiseFloorW(20e6, g.noise_figure_db));
  EXPECT_DOUBLE_EQ(b.NoiseW(dsss), NoiseFloorW(22e6, g.noise_figure_db));
  a.Send(Packet(100), ofdm);
  w.sim.Schedule(MilliSeconds(5), [&] { a.Send(Packet(100), dsss); });
  w.sim.Run();
  ASSERT_EQ(log.ok, 2);
  EXPECT_NEAR(log.infos[0].snr_db - log.infos[1].snr_db, RatioToDb(22.0 / 20.0), 1e-9);
  EXPECT_NEAR(log.infos[0].snr_db, log.infos[0].rx_power_dbm - WToDbm(b.NoiseW(ofdm)), 1e-9);
}

TEST(WifiPhy, HalfDuplexDropsWhileTransmitting) {
  World w;
  WifiPhy& a = w.Add({0, 0});
  WifiPhy& b = w.Add({10, 0});
  RxLog log;
  log.Watch(w.sim, b);
  const WifiMode& m = Mode(WifiStandard::k80211b, 1);
  b.Send(Packet(500), m);
  a.Send(Packet(100), m);
  w.sim.Run();
  EXPECT_EQ(log.ok, 0);
  ASSERT_EQ(log.drops.size(), 1u);
  EXPECT_EQ(log.drops[0], RxDropReason::kBusyTx);
  EXPECT_THROW(
      {
        a.Send(Packet(10), m);
        a.Send(Packet(10), m);
      },
      std::logic_error);
}

struct BusyRecorder : WifiPhyListener {
  std::vector<std::pair<char, Time>> calls;
  Simulation* sim;
  void OnRxStart(Time d) override { calls.push_back({'r', d}); }
  void OnRxEnd(bool ok) override { calls.push_back({ok ? 'k' : 'e', sim->Now()}); }
  void OnTxStart(Time d) override { calls.push_back({'t', d}); }
  void OnCcaBusy(Time d) override { calls.push_back({'c', d}); }
};

TEST(WifiPhy, CarrierSenseAfterTxCoversTheRestOfADetectedFrame) {
  World w;
  WifiPhy& a = w.Add({0, 0});
  WifiPhy& b = w.Add({3, 0});
  BusyRecorder rec;
  rec.sim = &w.sim;
  b.AddListener(&rec);
  const WifiMode& m = Mode(WifiStandard::k80211b, 1);
  b.Send(Packet(14), m);  // 304 us
  w.sim.Schedule(MicroSeconds(100), [&] { a.Send(Packet(1000), m); });
  Time until;
  w.sim.Schedule(MicroSeconds(305), [&] {
    EXPECT_EQ(b.State(), WifiPhyState::kCcaBusy);
    until = w.sim.Now();
  });
  w.sim.Run();
  ASSERT_GE(rec.calls.size(), 2u);
  EXPECT_EQ(rec.calls[0].first, 't');
  EXPECT_EQ(rec.calls[0].second, MicroSeconds(304));
  EXPECT_EQ(rec.calls[1].first, 'c');
  // a's frame: starts at 100 us + 10 ns delay, lasts 8192 us; b's TX ended at 304 us.
  EXPECT_EQ(rec.calls[1].second,
            MicroSeconds(100) + NanoSeconds(10) + MicroSeconds(8192) - MicroSeconds(304));
  // The last event (a's end of TX) is 10 ns before the signal ends at b.
  EXPECT_EQ(b.State(), WifiPhyState::kCcaBusy);
  w.sim.RunUntil(MilliSeconds(9));
  EXPECT_EQ(b.State(), WifiPhyState::kIdle);
}

TEST(WifiPhy, RadioOffDropsEverything) {
  World w;
  WifiPhy& a = w.Add({0, 0});
  WifiPhy& b = w.Add({10, 0});
  b.SetOff(true);
  RxLog log;
  log.Watch(w.sim, b);
  a.Send(Packet(100), Mode(WifiStandard::k80211b, 1));
  w.sim.Run();
  EXPECT_EQ(log.ok, 0);
  EXPECT_EQ(b.GetCounters().drop_off, 1u);
  EXPECT_EQ(b.State(), WifiPhyState::kOff);
}

TEST(WifiPhy, BadConfigIsAClearError) {
  Simulation sim;
  WifiPhyConfig c;
  c.channel_number = 99;
  try {
    WifiPhy p(sim, c, 0);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("channel_number 99"), std::string::npos) << e.what();
  }
  c = WifiPhyConfig();
  c.tx_power_dbm = 99;
  try {
    WifiPhy p(sim, c, 0);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "WifiPhyConfig: tx_power_dbm must be in [-50, 50] dBm");
  }
}

// The grid finds exactly the receivers a brute-force scan would.
TEST(WirelessChannel, SpatialIndexMatchesBruteForce) {
  auto chain = std::make_unique<PropagationLossChain>();
  chain->Emplace<LogDistanceLoss>();
  WirelessChannelConfig cfg;
  cfg.delivery_floor_dbm = -100;
  World w(std::move(chain), cfg);
  RandomStream rng(1, 1, "placement");
  const int n = 400;
  for (int i = 0; i < n; ++i) w.Add({rng.Uniform(0, 3000), rng.Uniform(0, 3000)});
  std::vector<int> got(n, 0);
  w.channel->delivery.Connect([&](uint32_t, uint32_t rx, double) { ++got[rx]; });
  const WifiMode& m = Mode(WifiStandard::k80211b, 1);
  WifiPhy& tx = *w.phys[17];
  tx.Send(Packet(20), m);
  w.sim.Run();
  int expected_count = 0;
  for (int i = 0; i < n; ++i) {
    if (i == 17) continue;
    const double d = Distance(w.mob[17]->Position(Time()), w.mob[i]->Position(Time()));
    const double rx = 16.0206 - (46.6777 + 30 * std::log10(std::max(d, 1.0)));
    const int expect = rx >= -100 ? 1 : 0;
    expected_count += expect;
    EXPECT_EQ(got[i], expect) << "node " << i << " at " << d << " m, " << rx << " dBm";
  }
  EXPECT_GT(expected_count, 3);
  EXPECT_LT(w.channel->GetCounters().candidates, static_cast<uint64_t>(n - 1));
}

// A node moving on a straight line from where it was attached, telling the
// channel nothing more: the grid keeps its start until a refresh.
class DriftingMobility : public MobilityModel {
 public:
  DriftingMobility(Vec2 start, Vec2 velocity) : start_(start), v_(velocity) {}
  Vec2 Position(Time now) const override { return start_ + now.Seconds() * v_; }
  Vec2 Velocity(Time) const override { return v_; }
  double MaxSpeed() const override { return Norm(v_); }

 private:
  Vec2 start_, v_;
};

// The channel rejects a candidate from the position the grid stored for it,
// before asking its mobility model: nodes that have drifted since they were
// binned (up to 40 m here, below the refresh threshold) must still be found
// exactly as a brute-force scan of their true positions would, those that
// drifted into range as much as those that drifted out.
TEST(WirelessChannel, StaleGridPositionsLoseNoReceiver) {
  auto chain = std::make_unique<PropagationLossChain>();
  chain->Emplace<LogDistanceLoss>();
  WirelessChannelConfig cfg;
  cfg.delivery_floor_dbm = -90;  // about 95 m under this law
  cfg.refresh_drift_m = 50;
  Simulation sim;
  WirelessChannel& channel =
      sim.Make<WirelessChannel>(sim, std::move(chain), ConstantSpeedPropagationDelay(), cfg);
  RandomStream rng(3, 1, "drift");
  const int n = 300;
  std::vector<std::unique_ptr<DriftingMobility>> mob;
  std::vector<std::unique_ptr<WifiPhy>> phys;
  for (int i = 0; i < n; ++i) {
    const Vec2 start{rng.Uniform(-400, 400), rng.Uniform(-400, 400)};
    // Every node at 10 m/s: half towards the transmitter's corner, half away.
    Vec2 v = (i % 2 == 0 ? -1.0 : 1.0) * start;
    v = Norm(v) > 0 ? v * (10 / Norm(v)) : Vec2{10, 0};
    if (i == 0) v = {0, 0};  // the transmitter stays at its start
    mob.push_back(std::make_unique<DriftingMobility>(i == 0 ? Vec2{} : start, v));
    phys.push_back(std::make_unique<WifiPhy>(sim, WifiPhyConfig{}, static_cast<uint32_t>(i)));
    channel.Attach(*phys.back(), *mob.back());
  }
  std::vector<int> got(n, 0);
  channel.delivery.Connect([&](uint32_t, uint32_t rx, double) { ++got[rx]; });
  const Time at = Seconds(2);  // 20 m drift, inside the 50 m before a refresh
  sim.ScheduleAt(at, [&] { phys[0]->Send(Packet(20), Mode(WifiStandard::k80211b, 1)); });
  sim.RunUntil(at + MilliSeconds(1));
  EXPECT_EQ(channel.GetCounters().grid_refreshes, 0u);
  int expected = 0, moved_in = 0;
  for (int i = 1; i < n; ++i) {
    const double d = Distance(Vec2{}, mob[i]->Position(at));
    const double rx = 16.0206 - (46.6777 + 30 * std::log10(std::max(d, 1.0)));
    const int expect = rx >= -90 ? 1 : 0;
    expected += expect;
    if (expect == 1 && Distance(Vec2{}, mob[i]->Position(Time())) > channel.MaxRangeM()) ++moved_in;
    EXPECT_EQ(got[i], expect) << "node " << i << " at " << d << " m, " << rx << " dBm";
  }
  EXPECT_GT(expected, 10);
  EXPECT_GT(moved_in, 0) << "no node drifted into range: the test would not test the filter";
}

TEST(WirelessChannel, LossIsCachedWhileNodesStayPut) {
  World w;
  WifiPhy& a = w.Add({0, 0});
  w.Add({10, 0});
  const WifiMode& m = Mode(WifiStandard::k80211b, 1);
  for (int i = 0; i < 5; ++i)
    w.sim.ScheduleAt(MilliSeconds(20) * i, [&] { a.Send(Packet(10), m); });
  w.sim.Run();
  EXPECT_EQ(w.channel->GetCounters().loss_cache_misses, 1u);
  EXPECT_EQ(w.channel->GetCounters().loss_cache_hits, 4u);
  w.mob[1]->SetPosition({20, 0});  // moving invalidates
  a.Send(Packet(10), m);
  w.sim.Run();
  EXPECT_EQ(w.channel->GetCounters().loss_cache_misses, 2u);
}

}  // namespace
}  // namespace swarmnet

namespace swarmnet {
namespace {

// ns-2's WaveLAN setup: with two-ray ground and 1.5 m antennas a 2 Mbit/s
// frame is decoded up to 250 m and sensed (carrier busy) up to 550 m.
TEST(WifiPhy, Ns2WaveLanPresetHas250mRangeAnd550mCarrierSense) {
  auto chain = std::make_unique<PropagationLossChain>();
  chain->Emplace<TwoRayGroundLoss>();
  World w(std::move(chain));
  const WifiPhyConfig c = WifiPhyConfig::Ns2WaveLan();
  EXPECT_DOUBLE_EQ(c.FrequencyHz(), 914e6);
  WifiPhy& a = w.Add({0, 0}, c);
  WifiPhy& in = w.Add({249, 0}, c);
  WifiPhy& out = w.Add({0, 251}, c);
  WifiPhy& sensed = w.Add({-549, 0}, c);
  WifiPhy& far = w.Add({0, -560}, c);
  RxLog log_in, log_out;
  log_in.Watch(w.sim, in);
  log_out.Watch(w.sim, out);
  a.Send(Packet(500), Mode(WifiStandard::k80211b, 2));
  w.sim.Schedule(MicroSeconds(500), [&] {
    EXPECT_EQ(sensed.State(), WifiPhyState::kCcaBusy);
    EXPECT_EQ(far.State(), WifiPhyState::kIdle);
  });
  w.sim.Run();
  EXPECT_EQ(log_in.ok, 1);
  EXPECT_EQ(log_out.ok, 0);
  ASSERT_EQ(log_out.drops.size(), 1u);
  EXPECT_EQ(log_out.drops[0], RxDropReason::kBelowSensitivity);
}

}  // namespace
}  // namespace swarmnet
