#include "swarmnet/experiment/link-report.h"

#include <stdexcept>
#include <string>

#include "swarmnet/core/geometry/obstacle-set.h"
#include "swarmnet/wifi/phy/error-rate.h"
#include "swarmnet/wifi/phy/noise.h"

namespace swarmnet {

LinkReport ComputeLinkReport(const LinkQuery& q) {
  LinkReport b;
  b.query = q;
  b.distance_m = Distance(q.from, q.to);
  if (!(b.distance_m > 0)) {
    throw std::invalid_argument("the two ends are the same point; a link needs a distance > 0");
  }
  if (q.frequency_hz > 0) {
    b.frequency_hz = q.frequency_hz;
  } else {
    const bool five = q.standard == WifiStandard::k80211a;
    const uint32_t ch = q.channel != 0 ? q.channel : (five ? 36 : 1);
    const auto mhz = ChannelCenterFrequencyMhz(q.standard, ch);
    if (!mhz) {
      throw std::invalid_argument(
          "channel " + std::to_string(ch) + " is not a channel of " +
          std::string(StandardName(q.standard)) +
          (five ? " (allowed: 36..64, 100..144, 149..165 in steps of 4)"
                : (q.standard == WifiStandard::k80211b ? " (allowed: 1..14)"
                                                       : " (allowed: 1..13)")));
    }
    b.channel = ch;
    b.frequency_hz = *mhz * 1e6;
  }
  b.wavelength_m = WavelengthM(b.frequency_hz);

  ObstacleSet world;
  for (const Obstacle& o : q.obstacles) world.Add(o);
  PropagationChainConfig config = q.chain;
  config.obstacles = &world;
  // No shadowing draws are made for a single evaluation: seed and run only
  // key them.
  const PropagationChain chain = BuildPropagationChain(config, 1, 1);
  const LinkEnds link{.tx = q.from,
                      .rx = q.to,
                      .tx_height_m = q.antenna_height_m,
                      .rx_height_m = q.antenna_height_m};
  std::vector<double> per_term;
  b.total_loss_db = chain.loss->LossDb(link, b.frequency_hz, &per_term);
  for (size_t i = 0; i < chain.loss->Size(); ++i) {
    b.terms.emplace_back(chain.loss->Term(i).Name(), per_term[i]);
  }
  b.path_loss_db = per_term.front();
  b.obstruction_loss_db = per_term.back();
  chain.obstruction->LossDb(q.from, q.to, b.wavelength_m, &b.edges);

  b.rx_power_dbm = q.tx_power_dbm - b.total_loss_db;
  b.noise_bandwidth_hz = NoiseBandwidthHz(LowestMandatoryMode(q.standard));
  b.noise_dbm = NoiseFloorDbm(b.noise_bandwidth_hz, q.noise_figure_db);
  b.snr_db = b.rx_power_dbm - b.noise_dbm;
  for (const WifiMode& mode : ModesFor(q.standard)) {
    const double noise = NoiseFloorDbm(NoiseBandwidthHz(mode), q.noise_figure_db);
    const double snr = b.rx_power_dbm - noise;
    const double success =
        FrameSuccessRate(mode, EffectivePreamble(mode, q.preamble), DbToRatio(snr), q.packet_bytes);
    b.rates.push_back({&mode, noise, snr, success});
  }
  return b;
}

}  // namespace swarmnet
