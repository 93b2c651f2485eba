#include "swarmnet/core/node.h"

#include <gtest/gtest.h>

#include "swarmnet/core/node-container.h"
#include "swarmnet/core/simulation.h"

namespace swarmnet {
namespace {

// A loopback-ish device: frames sent go straight up on the same node.
class EchoDevice : public NetDevice {
 public:
  explicit EchoDevice(Mac48Address a) : addr_(a) {}
  Mac48Address Address() const override { return addr_; }
  uint16_t Mtu() const override { return 1500; }
  bool IsLinkUp() const override { return up_; }
  void SetLinkUp(bool up) override { up_ = up; }
  Channel* GetChannel() const override { return nullptr; }
  bool Send(Packet p, Mac48Address dest, uint16_t ethertype) override {
    if (!up_) return false;
    const PacketType t = dest.IsBroadcast() ? PacketType::kBroadcast
                         : dest == addr_    ? PacketType::kHost
                                            : PacketType::kOtherHost;
    DeliverUp(std::move(p), ethertype, addr_, dest, t);
    return true;
  }

 private:
  Mac48Address addr_;
  bool up_ = true;
};

struct Counter : NodeComponent {
  int value = 0;
};

TEST(Node, DemuxesByEtherTypeAndHonoursPromiscuity) {
  Simulation sim;
  Node& n = sim.CreateNode();
  NetDevice& dev = n.AddDevice(std::make_unique<EchoDevice>(Mac48Address::FromNodeIndex(0)));
  EXPECT_EQ(dev.GetNode(), &n);
  int ip = 0, arp = 0, any = 0, promisc = 0;
  n.RegisterProtocolHandler(
      0x0800, [&](NetDevice&, Packet, uint16_t, Mac48Address, Mac48Address, PacketType) { ++ip; });
  n.RegisterProtocolHandler(
      0x0806, [&](NetDevice&, Packet, uint16_t, Mac48Address, Mac48Address, PacketType) { ++arp; });
  n.RegisterProtocolHandler(
      0, [&](NetDevice&, Packet, uint16_t, Mac48Address, Mac48Address, PacketType) { ++any; });
  n.RegisterProtocolHandler(
      0x0800,
      [&](NetDevice&, Packet, uint16_t, Mac48Address, Mac48Address, PacketType t) {
        if (t == PacketType::kOtherHost) ++promisc;
      },
      /*promiscuous=*/true);
  dev.Send(Packet(10), Mac48Address::FromNodeIndex(0), 0x0800);
  dev.Send(Packet(10), Mac48Address::Broadcast(), 0x0806);
  dev.Send(Packet(10), Mac48Address::FromNodeIndex(5), 0x0800);  // for another host
  EXPECT_EQ(ip, 1);
  EXPECT_EQ(arp, 1);
  EXPECT_EQ(any, 2);
  EXPECT_EQ(promisc, 1);
}

TEST(Node, ComponentsByType) {
  Simulation sim;
  Node& n = sim.CreateNode();
  EXPECT_EQ(n.Find<Counter>(), nullptr);
  EXPECT_THROW(n.Get<Counter>(), std::logic_error);
  n.Install(std::make_unique<Counter>()).value = 3;
  EXPECT_EQ(n.Get<Counter>().value, 3);
  EXPECT_THROW(n.Install(std::make_unique<Counter>()), std::logic_error);
}

TEST(NodeContainer, CreatesAndIterates) {
  Simulation sim;
  NodeContainer c = NodeContainer::Create(sim, 5);
  EXPECT_EQ(c.Size(), 5u);
  uint32_t expect = 0;
  for (Node* n : c) EXPECT_EQ(n->Id(), expect++);
  NodeContainer d{&c.Get(1), &c.Get(3)};
  c.Add(d);
  EXPECT_EQ(c.Size(), 7u);
  EXPECT_EQ(c[6].Id(), 3u);
}

}  // namespace
}  // namespace swarmnet
