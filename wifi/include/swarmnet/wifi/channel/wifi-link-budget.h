// The wifi module's answer to LinkBudget: received power by the channel's
// propagation chain (obstruction included), SNR against the receiver's noise
// floor, and the PHY error model's frame success rate at one fixed mode --
// the control rate, for the controller's ideal exchange. No interference.
#pragma once

#include <vector>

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

  // The same answer with the terms behind it, for link-graph reports:
  // success as FrameSuccessRate (0 below the receiver's sensitivity), SNR
  // against the receiver's noise floor, and the loss split as
  // WirelessChannel::InspectLink. Changes no state of the channel (no
  // loss-cache entry or counter), unlike FrameSuccessRate.
  struct Report {
    double success = 0, snr_db = 0, rx_power_dbm = 0;
    double path_loss_db = 0, obstruction_db = 0, total_loss_db = 0;
  };
  Report Inspect(const NetDevice& from, const NetDevice& to, uint32_t frame_bytes) const;
  // No pair of `devices` (WifiNetDevices on one channel) farther apart than
  // this has a success rate above 0: the strongest transmitter cannot reach
  // the most sensitive receiver's sensitivity beyond it.
  static double MaxLinkRangeM(const std::vector<const NetDevice*>& devices);

 private:
  const WifiMode& mode_;
  Preamble preamble_;
};

}  // namespace swarmnet
