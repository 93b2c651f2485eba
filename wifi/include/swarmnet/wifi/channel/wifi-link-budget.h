// The wifi module's answer to LinkBudget: received power by the channel's
// propagation chain (obstruction included), SNR against the receiver's noise
// floor, and the PHY error model's frame success rate at one fixed mode --
// the control rate, for the controller's ideal exchange. No interference.
#pragma once

#include "swarmnet/core/link-budget.h"
#include "swarmnet/wifi/phy/error-rate.h"
#include "swarmnet/wifi/phy/wifi-mode.h"

namespace swarmnet {

class WifiNetDevice;

class WifiLinkBudget final : public LinkBudget {
 public:
  explicit WifiLinkBudget(const WifiMode& mode, Preamble preamble = Preamble::kLong)
      : mode_(mode), preamble_(preamble) {}

  // Both devices must be WifiNetDevices on one WirelessChannel
  // (std::invalid_argument otherwise).
  double FrameSuccessRate(const NetDevice& from, const NetDevice& to,
                          uint32_t frame_bytes) const override;

  const WifiMode& Mode() const { return mode_; }

 private:
  const WifiMode& mode_;
  Preamble preamble_;
};

}  // namespace swarmnet
