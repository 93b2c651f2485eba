// A prediction of a link's quality from what a vehicle knows: two positions
// (its own, or one it may move to, and a partner's last known one) and the
// obstacles it has sensed or been told about -- not the channel's state.
// The communication-aware potential term (control/, issue #15) climbs it;
// the wifi module implements it with the propagation chain and Fresnel
// obstruction model the PHY uses (PropagationLinkPredictor), and experiment/
// injects that into the controller, so control/ never depends on wifi/.
#pragma once

#include <span>

#include "swarmnet/core/geometry/obstacle.h"
#include "swarmnet/core/geometry/vec2.h"

namespace swarmnet {

class LinkQualityPredictor {
 public:
  virtual ~LinkQualityPredictor() = default;

  // Predicted signal-to-noise ratio [dB] at b of a frame sent from a, with
  // obstruction from the `known` obstacles only.
  virtual double SnrDb(Vec2 a, Vec2 b, std::span<const Obstacle* const> known) const = 0;

  // Gradient of SnrDb with respect to a [dB/m]. The default is the central
  // difference with step GradientStep() along x and y (the obstruction
  // loss is only piecewise smooth: a closed form would be no more exact at
  // its kinks); models with a closed form override it.
  virtual Vec2 SnrGradientDb(Vec2 a, Vec2 b, std::span<const Obstacle* const> known) const;

  // The central-difference step [m] of the default gradient.
  virtual double GradientStep() const { return 0.01; }
};

}  // namespace swarmnet
