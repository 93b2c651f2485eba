// Two-ray ground-reflection path loss (Rappaport, "Wireless Communications",
// 2nd ed., Sec. 4.6, eq. 4.52; the switch-over form of ns-2's
// Propagation/TwoRayGround, mobile/tworayground.cc):
//
//   dc = 4 pi ht hr / lambda                               (crossover distance)
//   d <  dc:  Friis, L = 20 log10(4 pi d / lambda) + L_sys
//   d >= dc:  L = 40 log10(d) - 20 log10(ht hr) + L_sys    (Pr = Pt Gt Gr ht^2 hr^2 / (d^4 L))
//
// The two branches meet exactly at dc (substitute d = dc in either), so the
// loss is continuous. Beyond dc the loss does not depend on the carrier. Like
// Friis, the result is floored at min_loss_db (0 dB) for the near field. The
// antenna heights come from the LinkEnds; d is the horizontal distance.
// ns-2's WaveLAN setting for this law is Ns2WaveLanPreset (ns2-wavelan.h).
#pragma once

#include "swarmnet/wifi/propagation/friis-loss.h"
#include "swarmnet/wifi/propagation/propagation-loss.h"

namespace swarmnet {

struct TwoRayGroundOptions {
  double system_loss_db = 0;  // L_sys >= 0 dB, applied in both branches
  double min_loss_db = 0;     // floor, >= 0 dB
};

class TwoRayGroundLoss final : public PropagationLossModel {
 public:
  // Throws std::invalid_argument for a negative or non-finite option.
  explicit TwoRayGroundLoss(TwoRayGroundOptions options = {});

  const TwoRayGroundOptions& Options() const { return options_; }

  // Throws std::invalid_argument unless both antenna heights are finite and
  // > 0 (the reflected-ray law has log10(ht hr)).
  double LossDb(const LinkEnds& link, double frequency_hz) const override;
  // Beyond the crossover the loss falls with antenna height, and below it is
  // Friis, which two-ray never undercuts: the tallest antennas bound it.
  double MinLossDb(const LinkBound& b) const override {
    return LossDb(LinkEnds{{0, 0}, {b.distance_m, 0}, b.max_height_m, b.max_height_m, 0, 0},
                  b.frequency_hz);
  }
  const char* Name() const override { return "two-ray-ground"; }

  // dc = 4 pi ht hr / lambda (m).
  static double CrossoverDistanceM(double tx_height_m, double rx_height_m, double frequency_hz);

 private:
  TwoRayGroundOptions options_;
  FriisLoss friis_;
};

}  // namespace swarmnet
