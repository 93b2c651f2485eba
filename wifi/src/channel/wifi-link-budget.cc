#include "swarmnet/wifi/channel/wifi-link-budget.h"

#include <cmath>
#include <stdexcept>

#include "swarmnet/wifi/channel/wireless-channel.h"
#include "swarmnet/wifi/device/wifi-net-device.h"

namespace swarmnet {

namespace {
const WifiNetDevice& AsWifi(const NetDevice& d) {
  const auto* w = dynamic_cast<const WifiNetDevice*>(&d);
  if (w == nullptr) throw std::invalid_argument("WifiLinkBudget: device is not a WifiNetDevice");
  return *w;
}
}  // namespace

double WifiLinkBudget::FrameSuccessRate(const NetDevice& from, const NetDevice& to,
                                        uint32_t frame_bytes) const {
  const WifiPhy& tx = AsWifi(from).Phy();
  const WifiPhy& rx = AsWifi(to).Phy();
  WirelessChannel* ch = tx.GetChannel();
  if (ch == nullptr || ch != rx.GetChannel()) {
    throw std::invalid_argument("WifiLinkBudget: the devices are not on one channel");
  }
  const double rx_dbm = ch->RxPowerDbm(tx, rx, tx.Config().tx_power_dbm);
  if (rx_dbm < rx.Config().rx_sensitivity_dbm) return 0;
  const double snr = std::pow(10.0, rx_dbm / 10.0) * 1e-3 / rx.NoiseW();
  return swarmnet::FrameSuccessRate(mode_, preamble_, snr, frame_bytes);
}

}  // namespace swarmnet
