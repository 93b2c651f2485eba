// What the simulator's channel makes of one link, term by term: the same
// propagation chain (BuildPropagationChain), Fresnel obstruction, noise and
// error-rate models the PHY uses, evaluated for two points and a set of
// circular obstacles. `swarmnet link` prints it (docs/swarmnet-link.md); a
// script can call it to check a placement before it runs a simulation.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "swarmnet/core/geometry/obstacle.h"
#include "swarmnet/core/geometry/vec2.h"
#include "swarmnet/wifi/phy/frame-duration.h"
#include "swarmnet/wifi/phy/wifi-mode.h"
#include "swarmnet/wifi/phy/wifi-phy.h"
#include "swarmnet/wifi/propagation/fresnel-obstruction.h"
#include "swarmnet/wifi/propagation/propagation-chain.h"

namespace swarmnet {

struct LinkQuery {
  Vec2 from, to;
  std::vector<Obstacle> obstacles;
  WifiStandard standard = WifiStandard::k80211b;
  // Carrier: `frequency_hz` when > 0, else `channel` of the standard (0: 1,
  // or 36 for 802.11a, as WifiPhyConfig).
  uint32_t channel = 0;
  double frequency_hz = 0;
  double tx_power_dbm = WifiPhyConfig{}.tx_power_dbm;
  double noise_figure_db = WifiPhyConfig{}.noise_figure_db;
  double antenna_height_m = LinkEnds{}.tx_height_m;
  // The chain; its `obstacles` pointer is set to `obstacles` above.
  PropagationChainConfig chain;
  uint32_t packet_bytes = 1000;  // PSDU length for the success rates
  Preamble preamble = Preamble::kLong;
};

struct LinkReport {
  struct Rate {
    const WifiMode* mode;
    double noise_dbm;  // over this mode's noise bandwidth
    double snr_db;
    double success_rate;
  };
  LinkQuery query;
  double distance_m = 0;
  std::optional<uint32_t> channel;  // nullopt when frequency_hz was given
  double frequency_hz = 0;
  double wavelength_m = 0;
  std::vector<std::pair<std::string, double>> terms;  // chain order
  double path_loss_db = 0;                            // the distance law's term
  double obstruction_loss_db = 0;
  double total_loss_db = 0;
  std::vector<EdgeReport> edges;  // EdgeReport::obstacle_id indexes query.obstacles
  double rx_power_dbm = 0;
  double noise_bandwidth_hz = 0;  // of the standard's lowest mandatory rate
  double noise_dbm = 0;
  double snr_db = 0;
  std::vector<Rate> rates;  // every rate of the standard
};

// Throws std::invalid_argument when from == to, the channel is not one of
// the standard's, or an option of the chain is out of range.
LinkReport ComputeLinkReport(const LinkQuery& query);

}  // namespace swarmnet
