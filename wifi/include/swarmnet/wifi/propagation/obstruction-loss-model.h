// Adapts FresnelObstructionLoss (knife-edge diffraction by the obstacles in a
// link's first Fresnel zone; docs/models/obstruction-loss.md) to the
// PropagationLossModel interface, so it can be a term of a chain after a
// distance law: FresnelObstructionLoss gives an excess loss, >= 0 dB.
//
// The wavelength is lambda = c / f with the exact c. The loss depends only on
// the two positions and the obstacles: it is cacheable, and StateVersion() is
// the obstacle set's version, so a channel drops its cached losses when an
// obstacle is added mid-run. A link with an airborne end (LinkEnds::Airborne)
// has no obstruction loss: obstacles are assumed lower than the flight
// altitude.
#pragma once

#include <memory>

#include "swarmnet/wifi/propagation/fresnel-obstruction.h"
#include "swarmnet/wifi/propagation/propagation-loss.h"

namespace swarmnet {

class ObstructionLossModel final : public PropagationLossModel {
 public:
  // Keeps a reference: `obstruction` must outlive this model.
  explicit ObstructionLossModel(const FresnelObstructionLoss& obstruction)
      : obstruction_(&obstruction) {}
  // A temporary would dangle.
  explicit ObstructionLossModel(const FresnelObstructionLoss&&) = delete;
  // Owns its FresnelObstructionLoss over `obstacles`, which must outlive
  // this model.
  ObstructionLossModel(const ObstacleSet& obstacles, ObstructionConfig config)
      : owned_(std::make_unique<FresnelObstructionLoss>(obstacles, config)),
        obstruction_(owned_.get()) {}
  ObstructionLossModel(const ObstacleSet&&, ObstructionConfig) = delete;

  const FresnelObstructionLoss& Obstruction() const { return *obstruction_; }

  double LossDb(const LinkEnds& link, double frequency_hz) const override;
  // FresnelObstructionLoss::LossBoundDb (a lower bound found before the
  // whole Deygout construction once the loss is known to reach enough_db).
  double LossBoundDb(const LinkEnds& link, double frequency_hz, double enough_db,
                     bool* exact) const override;
  // Diffraction changes on the scale of the Fresnel-zone radius (metres at
  // tens of metres of link), not with every centimetre an end moves.
  bool ReusableNearby() const override { return true; }
  uint64_t StateVersion() const override { return obstruction_->ObstaclesVersion(); }
  const char* Name() const override { return "fresnel-obstruction"; }

 private:
  std::unique_ptr<const FresnelObstructionLoss> owned_;  // null when referring to another's
  const FresnelObstructionLoss* obstruction_;
};

}  // namespace swarmnet
