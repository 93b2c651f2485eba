// Predicted SNR from the channel's own distance law and obstruction model.
#include "swarmnet/wifi/propagation/propagation-link-predictor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace swarmnet {

namespace {
PropagationChainConfig DistanceLawOnly(PropagationChainConfig c) {
  c.obstacles = nullptr;
  c.shadowing_sigma_db = 0;
  return c;
}
}  // namespace

PropagationLinkPredictor::PropagationLinkPredictor(LinkPredictorConfig config)
    : config_(config),
      distance_law_(BuildPropagationChain(DistanceLawOnly(config.chain), 0, 0)),
      wavelength_m_(WavelengthM(config.frequency_hz)) {
  if (!std::isfinite(config.tx_power_dbm) || !std::isfinite(config.noise_floor_dbm)) {
    throw std::invalid_argument(
        "PropagationLinkPredictor: tx_power_dbm and noise_floor_dbm must be finite");
  }
  if (!(config.gradient_step_m > 0) || !std::isfinite(config.gradient_step_m)) {
    throw std::invalid_argument("PropagationLinkPredictor: gradient_step_m must be > 0");
  }
}

PropagationLinkPredictor::~PropagationLinkPredictor() = default;

double PropagationLinkPredictor::PathLossDb(Vec2 a, Vec2 b) const {
  LinkEnds link{
      .tx = a, .rx = b, .tx_height_m = config_.tx_height_m, .rx_height_m = config_.rx_height_m};
  return distance_law_.loss->LossDb(link, config_.frequency_hz);
}

double PropagationLinkPredictor::ObstructionDb(Vec2 a, Vec2 b,
                                               std::span<const Obstacle* const> known) const {
  if (known.empty() || !config_.use_obstacles) return 0;
  if (!cached_loss_ ||
      !std::equal(known.begin(), known.end(), cached_known_.begin(), cached_known_.end())) {
    std::vector<Obstacle> copies;
    copies.reserve(known.size());
    for (const Obstacle* o : known) copies.push_back(*o);
    cached_loss_.reset();
    cached_set_ = std::make_unique<ObstacleSet>(std::move(copies));
    cached_loss_ =
        std::make_unique<FresnelObstructionLoss>(*cached_set_, config_.chain.obstruction);
    cached_known_.assign(known.begin(), known.end());
  }
  return cached_loss_->LossDb(a, b, wavelength_m_);
}

double PropagationLinkPredictor::SnrDb(Vec2 a, Vec2 b,
                                       std::span<const Obstacle* const> known) const {
  return config_.tx_power_dbm - PathLossDb(a, b) - ObstructionDb(a, b, known) -
         config_.noise_floor_dbm;
}

}  // namespace swarmnet
