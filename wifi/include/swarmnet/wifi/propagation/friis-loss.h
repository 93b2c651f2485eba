// Free-space path loss (Friis 1946, "A note on a simple transmission
// formula", Proc. IRE 34(5); the form of ns-3's FriisPropagationLossModel):
//
//   L = 20 log10(4 pi d / lambda) + L_sys   [dB]
//
// with isotropic antennas (gains belong to the PHY) and d the horizontal
// distance between the ends.
//
// Near field: the formula holds only in the far field (d well beyond a few
// wavelengths) and goes to -infinity as d -> 0. As ns-3 does (its MinLoss
// attribute), the result is floored at `min_loss_db`, default 0 dB, which is
// the same as clamping d to lambda / (4 pi) (~1 cm at 2.4 GHz) when
// L_sys = 0. So the loss is never negative, never NaN, and d = 0 gives exactly
// the floor.
#pragma once

#include "swarmnet/wifi/propagation/propagation-loss.h"

namespace swarmnet {

struct FriisOptions {
  // Lumped system loss L_sys >= 0 dB (cables, connectors; ns-2's L_ = 1 and
  // ns-3's SystemLoss = 1 are both 0 dB).
  double system_loss_db = 0;
  // Floor of the result, >= 0 dB (see the near-field note above).
  double min_loss_db = 0;
};

class FriisLoss final : public PropagationLossModel {
 public:
  // Throws std::invalid_argument for a negative or non-finite option.
  explicit FriisLoss(FriisOptions options = {});

  const FriisOptions& Options() const { return options_; }

  double LossDb(const LinkEnds& link, double frequency_hz) const override;
  double MinLossDb(const LinkBound& b) const override {
    return LossDbAt(b.distance_m, b.frequency_hz);
  }
  // The same law at an explicit distance (m), for models built on it.
  double LossDbAt(double distance_m, double frequency_hz) const;
  const char* Name() const override { return "friis"; }

 private:
  FriisOptions options_;
};

}  // namespace swarmnet
