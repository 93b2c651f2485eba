// The wifi side of LinkQualityPredictor (core/link-quality-predictor.h):
// the SNR a vehicle predicts for a link from two positions and the obstacles
// it knows, by the same distance law and Fresnel-zone obstruction model the
// channel uses (BuildPropagationChain, FresnelObstructionLoss), against the
// receiver's noise floor. What it leaves out, because a vehicle cannot know
// it: the per-link shadowing draw (its mean, 0 dB, is used), interference,
// and obstacles it has not sensed or been told about.
//
// Not for concurrent use: it keeps the ObstacleSet it last built from a
// `known` list, rebuilt when the list changes (pointers or count).
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "swarmnet/core/geometry/obstacle-set.h"
#include "swarmnet/core/link-quality-predictor.h"
#include "swarmnet/wifi/phy/noise.h"
#include "swarmnet/wifi/propagation/fresnel-obstruction.h"
#include "swarmnet/wifi/propagation/propagation-chain.h"

namespace swarmnet {

struct LinkPredictorConfig {
  // The distance law and obstruction options; `obstacles` and
  // `shadowing_sigma_db` are ignored (known obstacles come per call; the
  // shadowing draw is unknown).
  PropagationChainConfig chain;
  double tx_power_dbm = 16.0206;  // ns-3's default, 40 mW
  double frequency_hz = 2.412e9;
  // k T0 B F over the DSSS noise bandwidth (22 MHz) with ns-3's 7 dB noise
  // figure, as WifiPhy has for 802.11b; about -93.6 dBm.
  double noise_floor_dbm = NoiseFloorDbm(22e6, kDefaultNoiseFigureDb);
  double tx_height_m = 1.5;
  double rx_height_m = 1.5;
  double gradient_step_m = 0.01;  // the default central-difference gradient's step
  bool use_obstacles = true;      // false: no obstruction term (a channel without one)
};

class PropagationLinkPredictor final : public LinkQualityPredictor {
 public:
  // Throws std::invalid_argument for a non-finite power, noise floor or
  // frequency, a non-positive frequency or gradient step, or a bad chain option.
  explicit PropagationLinkPredictor(LinkPredictorConfig config = {});
  ~PropagationLinkPredictor() override;

  double SnrDb(Vec2 a, Vec2 b, std::span<const Obstacle* const> known) const override;
  double GradientStep() const override { return config_.gradient_step_m; }

  // The two loss terms [dB] the prediction subtracts from the transmit power.
  double PathLossDb(Vec2 a, Vec2 b) const;
  double ObstructionDb(Vec2 a, Vec2 b, std::span<const Obstacle* const> known) const;

  const LinkPredictorConfig& Config() const { return config_; }

 private:
  LinkPredictorConfig config_;
  PropagationChain distance_law_;
  double wavelength_m_;
  // The obstacle set of the last `known` list and its obstruction model.
  mutable std::vector<const Obstacle*> cached_known_;
  mutable std::unique_ptr<ObstacleSet> cached_set_;
  mutable std::unique_ptr<FresnelObstructionLoss> cached_loss_;
};

}  // namespace swarmnet
