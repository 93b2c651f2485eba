// WifiNetDevice through the neutral NetDevice interface: transmit feedback
// (once per unicast Send, with the packet as it was handed over and its
// EtherType, whether acknowledged or given up after the retry limit) and
// switching the link off and on.
#include "swarmnet/wifi/device/wifi-net-device.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "swarmnet/core/mobility-model.h"
#include "swarmnet/core/simulation.h"
#include "swarmnet/wifi/helper/wifi-helper.h"

namespace swarmnet {
namespace {

struct TxReport {
  Mac48Address next_hop;
  std::vector<uint8_t> bytes;
  uint16_t ethertype;
  bool delivered;
};

struct DeviceNet {
  Simulation sim;
  NodeContainer nodes;
  std::vector<WifiNetDevice*> dev;
  std::vector<int> received;
  std::vector<TxReport> reports;  // node 0's tx_status

  explicit DeviceNet(std::vector<Vec2> positions) {
    nodes = NodeContainer::Create(sim, positions.size());
    for (size_t i = 0; i < positions.size(); ++i) {
      nodes[i].Install<MobilityModel>(std::make_unique<ConstantPositionMobility>(positions[i]));
    }
    WifiChannelHelper ch;
    ch.law = PathLossLaw::kFriis;
    dev = WifiHelper{}.Install(ch.Create(sim), nodes);
    received.assign(positions.size(), 0);
    for (size_t i = 0; i < positions.size(); ++i) {
      nodes[i].RegisterProtocolHandler(0, [this, i](NetDevice&, Packet, uint16_t, Mac48Address,
                                                    Mac48Address, PacketType) { ++received[i]; });
    }
    NetDevice& d0 = *dev[0];  // only through the neutral interface
    d0.tx_status.Connect([this](Mac48Address hop, const Packet& p, uint16_t type, bool ok) {
      reports.push_back({hop, {p.Bytes().begin(), p.Bytes().end()}, type, ok});
    });
  }
};

std::vector<uint8_t> Pattern(size_t n, uint8_t seed) {
  std::vector<uint8_t> b(n);
  for (size_t i = 0; i < n; ++i) b[i] = static_cast<uint8_t>(seed + 7 * i);
  return b;
}

TEST(WifiNetDevice, TxStatusReportsEachAcknowledgedSendOnceAsHandedOver) {
  DeviceNet net({{0, 0}, {10, 0}});
  const auto a = Pattern(300, 1), b = Pattern(45, 9);
  const Mac48Address to = net.dev[1]->Address();
  net.sim.ScheduleAt(MilliSeconds(1), [&] {
    EXPECT_TRUE(net.dev[0]->Send(Packet::FromBytes(a), to, 0x0800));
    EXPECT_TRUE(net.dev[0]->Send(Packet::FromBytes(b), to, 0x88B5));
  });
  net.sim.Run();
  EXPECT_EQ(net.received[1], 2);
  ASSERT_EQ(net.reports.size(), 2u);
  EXPECT_EQ(net.reports[0].next_hop, to);
  EXPECT_EQ(net.reports[0].bytes, a);  // no LLC/SNAP, no MAC header, no FCS
  EXPECT_EQ(net.reports[0].ethertype, 0x0800);
  EXPECT_TRUE(net.reports[0].delivered);
  EXPECT_EQ(net.reports[1].bytes, b);
  EXPECT_EQ(net.reports[1].ethertype, 0x88B5);
  EXPECT_TRUE(net.reports[1].delivered);
}

TEST(WifiNetDevice, TxStatusReportsAFailureAfterTheRetryLimitOnce) {
  // 5 km with Friis at 16 dBm is far below the -101 dBm sensitivity.
  DeviceNet net({{0, 0}, {5000, 0}});
  const auto a = Pattern(200, 3);
  net.sim.ScheduleNow(
      [&] { net.dev[0]->Send(Packet::FromBytes(a), net.dev[1]->Address(), 0x0806); });
  net.sim.Run();
  EXPECT_EQ(net.dev[0]->Mac().GetCounters().data_tx, 7u);  // every attempt, one report
  ASSERT_EQ(net.reports.size(), 1u);
  EXPECT_EQ(net.reports[0].next_hop, net.dev[1]->Address());
  EXPECT_EQ(net.reports[0].bytes, a);
  EXPECT_EQ(net.reports[0].ethertype, 0x0806);
  EXPECT_FALSE(net.reports[0].delivered);
}

TEST(WifiNetDevice, BroadcastsGetNoTxStatus) {
  DeviceNet net({{0, 0}, {10, 0}});
  net.sim.ScheduleNow([&] { net.dev[0]->Send(Packet(100), Mac48Address::Broadcast(), 0x0800); });
  net.sim.Run();
  EXPECT_EQ(net.received[1], 1);
  EXPECT_TRUE(net.reports.empty());
}

TEST(WifiNetDevice, ALinkSwitchedOffNeitherSendsNorReceives) {
  DeviceNet net({{0, 0}, {10, 0}});
  NetDevice& d0 = *net.dev[0];
  NetDevice& d1 = *net.dev[1];
  EXPECT_TRUE(d0.IsLinkUp());

  d0.SetLinkUp(false);
  EXPECT_FALSE(d0.IsLinkUp());
  EXPECT_EQ(net.dev[0]->Phy().State(), WifiPhyState::kOff);
  EXPECT_FALSE(d0.Send(Packet(100), d1.Address(), 0x0800));
  net.sim.Run();
  EXPECT_EQ(net.dev[0]->Phy().GetCounters().tx, 0u);
  EXPECT_TRUE(net.reports.empty());

  // Node 1 sends to the switched-off node 0: the frame reaches its PHY, which
  // drops it, so nothing is acknowledged and nothing goes up.
  net.sim.ScheduleNow([&] { d1.Send(Packet(100), d0.Address(), 0x0800); });
  net.sim.Run();
  EXPECT_EQ(net.received[0], 0);
  EXPECT_GE(net.dev[0]->Phy().GetCounters().drop_off, 1u);
  EXPECT_EQ(net.dev[1]->Mac().GetCounters().unicast_delivered, 0u);
  EXPECT_EQ(net.dev[1]->Mac().GetCounters().drop_retry_limit, 1u);

  d0.SetLinkUp(true);
  EXPECT_TRUE(d0.IsLinkUp());
  net.sim.ScheduleNow([&] { d0.Send(Packet(100), d1.Address(), 0x0800); });
  net.sim.Run();
  EXPECT_EQ(net.received[1], 1);
  ASSERT_EQ(net.reports.size(), 1u);
  EXPECT_TRUE(net.reports[0].delivered);
}

}  // namespace
}  // namespace swarmnet
