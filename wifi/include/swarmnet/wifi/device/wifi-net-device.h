// The NetDevice a node's stack sees: LLC/SNAP encapsulation on top of the
// DCF MAC and the PHY it owns. The MAC's per-MSDU feedback reaches the stack
// as NetDevice::tx_status, with the LLC/SNAP header taken off again; the link
// is up while the PHY is on.
#pragma once

#include <memory>

#include "swarmnet/core/net-device.h"
#include "swarmnet/wifi/mac/dcf-mac.h"
#include "swarmnet/wifi/phy/wifi-phy.h"

namespace swarmnet {

class WirelessChannel;

class WifiNetDevice : public NetDevice {
 public:
  // 802.11's maximum MSDU is 2304 octets; LLC/SNAP takes 8 of them.
  static constexpr uint16_t kMtu = 2296;

  WifiNetDevice(std::unique_ptr<WifiPhy> phy, std::unique_ptr<DcfMac> mac);

  Mac48Address Address() const override { return mac_->Address(); }
  uint16_t Mtu() const override { return kMtu; }
  bool IsLinkUp() const override { return phy_->State() != WifiPhyState::kOff; }
  // Switches the PHY off (it drops every arriving frame, sends nothing) or on.
  void SetLinkUp(bool up) override { phy_->SetOff(!up); }
  Channel* GetChannel() const override;
  bool Send(Packet packet, Mac48Address dest, uint16_t ethertype) override;

  WifiPhy& Phy() { return *phy_; }
  DcfMac& Mac() { return *mac_; }
  const WifiPhy& Phy() const { return *phy_; }
  const DcfMac& Mac() const { return *mac_; }

  uint64_t RxUndecodable() const { return rx_undecodable_; }

 private:
  void FromMac(Packet msdu, Mac48Address from, Mac48Address to, bool promiscuous);
  void OnMacTxStatus(Mac48Address next_hop, const Packet& msdu, bool delivered);

  std::unique_ptr<WifiPhy> phy_;
  std::unique_ptr<DcfMac> mac_;
  uint64_t rx_undecodable_ = 0;  // MSDUs without a valid LLC/SNAP header
};

}  // namespace swarmnet
