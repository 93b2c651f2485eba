// Adaptive ARF: M. Lacage, M. H. Manshaei, T. Turletti, "IEEE 802.11 Rate
// Adaptation: A Practical Approach", ACM MSWiM 2004, Section 4.1.
//
// ARF with a per-destination success threshold that learns how long a rate
// holds: when a probe (the first attempt after going up) fails, the
// threshold doubles, up to 50; a fall-back after 2 consecutive failures
// resets it to 10. The timer threshold scales the same way (x2 on a failed
// probe, back to 15 on a normal fall-back), as in ns-3's AarfWifiManager,
// otherwise the timer would keep probing every 15 attempts and undo the
// adaptation.
#pragma once

#include <cstdint>
#include <span>

#include "swarmnet/wifi/mac/arf-rate-manager.h"

namespace swarmnet {

struct AarfParams {
  uint32_t min_success_threshold = 10;
  uint32_t max_success_threshold = 50;  // the paper's bound (ns-3 defaults to 60)
  uint32_t success_k = 2;
  uint32_t min_timer_threshold = 15;
  uint32_t timer_k = 2;
};

class AarfRateManager final : public ArfRateManager {
 public:
  explicit AarfRateManager(WifiStandard standard, AarfParams params = {});
  explicit AarfRateManager(std::span<const WifiMode> modes, AarfParams params = {});

  const char* Name() const override { return EnumToString(RateControl::kAarf).data(); }

  // The destination's current success threshold (for traces and tests).
  uint32_t SuccessThreshold(Mac48Address dest);
  uint32_t TimerThreshold(Mac48Address dest);

 private:
  void OnProbeFailed(Station& station) override;
  void OnFallback(Station& station) override;

  AarfParams aarf_;
};

}  // namespace swarmnet
