// Log-distance path loss (Rappaport, "Wireless Communications", 2nd ed.,
// Sec. 4.9.1, eq. 4.68; the form and defaults of ns-3's
// LogDistancePropagationLossModel):
//
//   L = L0 + 10 n log10(d / d0)   for d > d0,
//   L = L0                        for d <= d0,
//
// where L0 is the loss at the reference distance d0 and n the path-loss
// exponent (2 in free space, ~2.7-3.5 urban, 4-6 obstructed indoor).
//
// L0 is a fixed number, so the carrier frequency passed to LossDb is ignored
// (as in ns-3); ForFrequency() derives L0 from Friis at d0 for a given carrier.
// The default L0 = 46.6777 dB is ns-3's: Friis at 1 m for 5.15 GHz computed
// with c = 3e8 m/s (46.6779 dB; with the exact c it is 46.6839 dB, 0.006 dB
// more). It is kept so results compare with ns-3's.
#pragma once

#include "swarmnet/wifi/propagation/propagation-loss.h"

namespace swarmnet {

struct LogDistanceOptions {
  double exponent = 3;                 // n, >= 0
  double reference_distance_m = 1;     // d0 > 0
  double reference_loss_db = 46.6777;  // L0 >= 0
};

class LogDistanceLoss final : public PropagationLossModel {
 public:
  // Throws std::invalid_argument for an out-of-range or non-finite option.
  explicit LogDistanceLoss(LogDistanceOptions options = {});
  // L0 = Friis loss at d0 for this carrier (exact c, no system loss).
  static LogDistanceLoss ForFrequency(double frequency_hz, double exponent = 3,
                                      double reference_distance_m = 1);

  const LogDistanceOptions& Options() const { return options_; }

  double LossDb(const LinkEnds& link, double frequency_hz) const override;
  double MinLossDb(const LinkBound& b) const override { return LossDbAt(b.distance_m); }
  double LossDbAt(double distance_m) const;
  const char* Name() const override { return "log-distance"; }

 private:
  LogDistanceOptions options_;
};

}  // namespace swarmnet
