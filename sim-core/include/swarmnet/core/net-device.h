// The interface between a node's protocol stack and a network interface
// (implemented by the wifi module's WifiNetDevice).
#pragma once

#include <cstdint>

#include "swarmnet/core/inline-function.h"
#include "swarmnet/core/mac48-address.h"
#include "swarmnet/core/packet.h"
#include "swarmnet/core/traced-callback.h"

namespace swarmnet {

class Node;
class Channel;

// How a received frame was addressed, from the receiver's point of view.
enum class PacketType : uint8_t { kHost, kBroadcast, kMulticast, kOtherHost };

class NetDevice {
 public:
  // (device, packet without link-layer headers, EtherType, source, destination, type)
  using ReceiveCallback =
      InlineFunction<void(NetDevice&, Packet, uint16_t, Mac48Address, Mac48Address, PacketType),
                     32>;

  virtual ~NetDevice() = default;

  virtual Mac48Address Address() const = 0;
  virtual uint16_t Mtu() const = 0;
  virtual bool IsLinkUp() const = 0;
  // Switches the link on or off, e.g. the radio of a destroyed vehicle. A
  // device that is down neither sends (Send returns false) nor receives, and
  // IsLinkUp() is false until it is switched on again.
  virtual void SetLinkUp(bool up) = 0;
  virtual Channel* GetChannel() const = 0;
  // Queues `packet` (a network-layer datagram) for `dest`. Returns false if
  // the device dropped it at once (queue full, link down).
  virtual bool Send(Packet packet, Mac48Address dest, uint16_t ethertype) = 0;

  // Link-layer transmit feedback: (next hop, the packet exactly as it was
  // handed to Send -- no link-layer headers --, its EtherType, delivered).
  // Fired once for each unicast packet Send accepted, when the link layer
  // knows its fate: delivered = the next hop acknowledged it, false = given up
  // after the retry limit. Not fired for broadcast or multicast packets, nor
  // by devices that get no acknowledgements.
  TracedCallback<Mac48Address, const Packet&, uint16_t, bool> tx_status;

  // Frames for this host, broadcast or multicast.
  void SetReceiveCallback(ReceiveCallback cb) { rx_ = std::move(cb); }
  // Every decoded frame, including those for other hosts (overhearing).
  void SetPromiscReceiveCallback(ReceiveCallback cb) { promisc_rx_ = std::move(cb); }
  bool IsPromiscuous() const { return static_cast<bool>(promisc_rx_); }

  Node* GetNode() const { return node_; }
  uint32_t IfIndex() const { return ifindex_; }

 protected:
  // Called by implementations for each frame they accept.
  void DeliverUp(Packet p, uint16_t ethertype, Mac48Address from, Mac48Address to,
                 PacketType type) {
    if (promisc_rx_) promisc_rx_(*this, p, ethertype, from, to, type);
    if (type != PacketType::kOtherHost && rx_) rx_(*this, std::move(p), ethertype, from, to, type);
  }

 private:
  friend class Node;
  Node* node_ = nullptr;
  uint32_t ifindex_ = 0;
  ReceiveCallback rx_;
  ReceiveCallback promisc_rx_;
};

}  // namespace swarmnet
