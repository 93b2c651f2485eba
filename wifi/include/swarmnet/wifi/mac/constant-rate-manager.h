// Every data frame at one fixed mode, whatever the feedback (ns-3's
// ConstantRateWifiManager). The reference case for validation runs, where
// rate adaptation would only blur the comparison with analytical models.
#pragma once

#include "swarmnet/wifi/mac/rate-manager.h"

namespace swarmnet {

class ConstantRateManager final : public RateManager {
 public:
  // `data_mode` must outlive the manager; the modes of ModesFor() do.
  explicit ConstantRateManager(const WifiMode& data_mode) : mode_(&data_mode) {}

  const WifiMode& DataMode(Mac48Address) override { return *mode_; }
  const char* Name() const override { return EnumToString(RateControl::kConstant).data(); }

 private:
  const WifiMode* mode_;
};

}  // namespace swarmnet
