#include "swarmnet/wifi/device/wifi-net-device.h"

#include "swarmnet/wifi/channel/wireless-channel.h"
#include "swarmnet/wifi/wire/llc-snap.h"

namespace swarmnet {

using namespace wire;  // frames, FCS and LLC/SNAP

WifiNetDevice::WifiNetDevice(std::unique_ptr<WifiPhy> phy, std::unique_ptr<DcfMac> mac)
    : phy_(std::move(phy)), mac_(std::move(mac)) {
  mac_->SetForwardUp([this](Packet p, Mac48Address from, Mac48Address to) {
    FromMac(std::move(p), from, to, false);
  });
  mac_->SetPromiscForwardUp([this](Packet p, Mac48Address from, Mac48Address to) {
    FromMac(std::move(p), from, to, true);
  });
  mac_->tx_status.Connect([this](Mac48Address hop, const Packet& msdu, bool delivered) {
    OnMacTxStatus(hop, msdu, delivered);
  });
}

Channel* WifiNetDevice::GetChannel() const { return phy_->GetChannel(); }

bool WifiNetDevice::Send(Packet packet, Mac48Address dest, uint16_t ethertype) {
  if (!IsLinkUp() || packet.Size() > kMtu) return false;
  LlcSnapRepr{ethertype}.Emit(packet.Prepend(LlcSnapView::kLen));
  return mac_->Enqueue(std::move(packet), dest);
}

void WifiNetDevice::OnMacTxStatus(Mac48Address next_hop, const Packet& msdu, bool delivered) {
  if (!tx_status.HasSinks()) return;
  // The MSDU is the LLC/SNAP header Send put in front of the packet, then
  // the packet: report the packet and the EtherType it was sent with.
  auto view = LlcSnapView::Check(msdu.Bytes());
  if (!view) return;
  auto llc = LlcSnapRepr::Parse(*view);
  if (!llc) return;
  Packet packet = msdu;  // shares the buffer: no bytes are copied
  packet.RemoveFront(LlcSnapView::kLen);
  tx_status(next_hop, packet, llc->ethertype, delivered);
}

void WifiNetDevice::FromMac(Packet msdu, Mac48Address from, Mac48Address to, bool promiscuous) {
  auto view = LlcSnapView::Check(msdu.Bytes());
  if (!view) {
    ++rx_undecodable_;
    return;
  }
  auto llc = LlcSnapRepr::Parse(*view);
  if (!llc) {
    ++rx_undecodable_;
    return;
  }
  msdu.RemoveFront(LlcSnapView::kLen);
  PacketType type = PacketType::kHost;
  if (promiscuous) {
    type = PacketType::kOtherHost;
  } else if (to.IsBroadcast()) {
    type = PacketType::kBroadcast;
  } else if (to.IsGroup()) {
    type = PacketType::kMulticast;
  }
  DeliverUp(std::move(msdu), llc->ethertype, from, to, type);
}

}  // namespace swarmnet
