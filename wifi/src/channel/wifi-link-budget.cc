#include "swarmnet/wifi/channel/wifi-link-budget.h"

#include <algorithm>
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

WifiLinkBudget::Report WifiLinkBudget::Inspect(const NetDevice& from, const NetDevice& to,
                                               uint32_t frame_bytes) const {
  const WifiPhy& tx = AsWifi(from).Phy();
  const WifiPhy& rx = AsWifi(to).Phy();
  const WirelessChannel* ch = tx.GetChannel();
  if (ch == nullptr || ch != rx.GetChannel()) {
    throw std::invalid_argument("WifiLinkBudget: the devices are not on one channel");
  }
  const WirelessChannel::LinkTerms terms = ch->InspectLink(tx, rx);
  Report r;
  r.path_loss_db = terms.path_loss_db;
  r.obstruction_db = terms.obstruction_db;
  r.total_loss_db = terms.total_loss_db;
  // The same sum as WirelessChannel::RxPowerDbm.
  r.rx_power_dbm = tx.Config().tx_power_dbm + tx.Config().tx_gain_db + rx.Config().rx_gain_db -
                   terms.total_loss_db;
  const double snr = std::pow(10.0, r.rx_power_dbm / 10.0) * 1e-3 / rx.NoiseW();
  r.snr_db = 10 * std::log10(snr);
  r.success = r.rx_power_dbm < rx.Config().rx_sensitivity_dbm
                  ? 0
                  : swarmnet::FrameSuccessRate(mode_, preamble_, snr, frame_bytes);
  return r;
}

double WifiLinkBudget::MaxLinkRangeM(const std::vector<const NetDevice*>& devices) {
  if (devices.empty()) return 0;
  const WirelessChannel* ch = AsWifi(*devices.front()).Phy().GetChannel();
  if (ch == nullptr) throw std::invalid_argument("WifiLinkBudget: a device has no channel");
  double eirp = -1e300, floor = 1e300;
  for (const NetDevice* d : devices) {
    const WifiPhy& p = AsWifi(*d).Phy();
    if (p.GetChannel() != ch) {
      throw std::invalid_argument("WifiLinkBudget: the devices are not on one channel");
    }
    eirp = std::max(eirp, p.Config().tx_power_dbm + p.Config().tx_gain_db);
    floor = std::min(floor, p.Config().rx_sensitivity_dbm - p.Config().rx_gain_db);
  }
  return ch->RangeForLossM(eirp - floor);
}

}  // namespace swarmnet
