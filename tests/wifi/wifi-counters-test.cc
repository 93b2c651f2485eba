// The wifi counters describe their fields once (CounterField tables): every
// member is in the table under its own name, summing and walking use it, and
// every drop is counted where its trace fires.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "swarmnet/core/counter-fields.h"
#include "swarmnet/core/mobility-model.h"
#include "swarmnet/core/simulation.h"
#include "swarmnet/wifi/helper/wifi-helper.h"

namespace swarmnet {
namespace {

static_assert(CountersCovered<DcfMac::Counters>());
static_assert(CountersCovered<WifiPhy::Counters>());
static_assert(CountersCovered<WirelessChannel::Counters>());

// Each field's member is distinct, and the table's i-th member is the i-th
// uint64_t of the struct: names follow declaration order, so a name cannot
// point at a neighbour's member.
template <class C>
void ExpectTableIsTheStruct() {
  C c{};
  auto* words = reinterpret_cast<uint64_t*>(&c);
  for (size_t i = 0; i < C::kFields.size(); ++i) {
    EXPECT_EQ(&(c.*(C::kFields[i].member)), &words[i]) << C::kFields[i].name;
  }
}

TEST(WifiCounters, TablesFollowTheMembers) {
  ExpectTableIsTheStruct<DcfMac::Counters>();
  ExpectTableIsTheStruct<WifiPhy::Counters>();
  ExpectTableIsTheStruct<WirelessChannel::Counters>();
}

template <class C>
std::vector<std::string> Names() {
  std::vector<std::string> out;
  ForEachCounter(C{}, [&](std::string_view name, uint64_t) { out.emplace_back(name); });
  return out;
}

TEST(WifiCounters, NamesAreTheMemberNames) {
  // The results database already stores the MAC's under these names.
  EXPECT_EQ(Names<DcfMac::Counters>(),
            (std::vector<std::string>{"data_tx", "broadcast_tx", "unicast_delivered", "retries",
                                      "ack_timeouts", "cts_timeouts", "rts_tx", "cts_rx", "ack_tx",
                                      "cts_tx", "drop_queue_full", "drop_retry_limit", "rx_data",
                                      "rx_duplicates", "rx_errors", "nav_updates", "nav_resets"}));
  EXPECT_EQ(
      Names<WifiPhy::Counters>(),
      (std::vector<std::string>{"tx", "rx_ok", "drop_below_sensitivity", "drop_sinr",
                                "drop_busy_rx", "drop_busy_tx", "drop_captured", "drop_collision",
                                "drop_aborted_by_tx", "drop_off", "drop_fault", "captures"}));
  EXPECT_EQ(Names<WirelessChannel::Counters>(),
            (std::vector<std::string>{"transmissions", "deliveries", "candidates", "below_floor",
                                      "loss_cache_hits", "loss_cache_misses", "grid_refreshes",
                                      "loss_cache_flushes"}));
}

TEST(WifiCounters, AddCountersSumsEveryField) {
  DcfMac::Counters a{}, b{};
  uint64_t v = 1;
  for (const auto& f : DcfMac::Counters::kFields) {
    a.*(f.member) = v;
    b.*(f.member) = 100 * v++;
  }
  AddCounters(a, b);
  v = 1;
  for (const auto& f : DcfMac::Counters::kFields) EXPECT_EQ(a.*(f.member), 101 * v++) << f.name;
}

struct CountersNet {
  Simulation sim;
  NodeContainer nodes;
  std::vector<WifiNetDevice*> dev;
  explicit CountersNet(std::vector<Vec2> at, WifiHelper wifi = {}) {
    nodes = NodeContainer::Create(sim, at.size());
    for (size_t i = 0; i < at.size(); ++i) {
      nodes[i].Install<MobilityModel>(std::make_unique<ConstantPositionMobility>(at[i]));
    }
    WifiChannelHelper ch;
    ch.law = PathLossLaw::kFriis;
    dev = wifi.Install(ch.Create(sim), nodes);
  }
};

TEST(WifiCounters, EveryMacDropIsCountedWhereItsTraceFires) {
  WifiHelper w;
  w.mac.queue_limit = 2;
  CountersNet net({{0, 0}, {5000, 0}}, w);  // out of range: every frame reaches the retry limit
  DcfMac& mac = net.dev[0]->Mac();
  std::map<MacDropReason, uint64_t> traced;
  mac.drop.Connect([&](const Packet&, MacDropReason r) { ++traced[r]; });
  net.sim.ScheduleNow([&] {
    // One in flight, two queued, the rest refused.
    for (int i = 0; i < 5; ++i) net.dev[0]->Send(Packet(100), net.dev[1]->Address(), 0x0800);
  });
  net.sim.Run();
  EXPECT_EQ(traced[MacDropReason::kQueueFull], 2u);
  EXPECT_EQ(traced[MacDropReason::kRetryLimit], 3u);
  EXPECT_EQ(mac.GetCounters().drop_queue_full, traced[MacDropReason::kQueueFull]);
  EXPECT_EQ(mac.GetCounters().drop_retry_limit, traced[MacDropReason::kRetryLimit]);
}

TEST(WifiCounters, EveryPhyDropIsCountedWhereItsTraceFires) {
  // Node 2 is beyond sensitivity of node 0; node 1 is switched off for a while.
  CountersNet net({{0, 0}, {10, 0}, {20000, 0}});
  std::vector<std::map<RxDropReason, uint64_t>> traced(3);
  for (size_t i = 0; i < 3; ++i) {
    net.dev[i]->Phy().rx_drop.Connect(
        [&traced, i](const Packet&, RxDropReason r) { ++traced[i][r]; });
  }
  net.sim.ScheduleNow([&] {
    net.dev[1]->SetLinkUp(false);
    net.dev[0]->Send(Packet(200), Mac48Address::Broadcast(), 0x0800);
  });
  net.sim.ScheduleAt(MilliSeconds(10), [&] {
    net.dev[1]->SetLinkUp(true);
    // Both send at once: each is transmitting when the other's frame arrives.
    net.dev[0]->Send(Packet(200), Mac48Address::Broadcast(), 0x0800);
    net.dev[1]->Send(Packet(200), Mac48Address::Broadcast(), 0x0800);
  });
  net.sim.Run();
  for (size_t i = 0; i < 3; ++i) {
    const WifiPhy::Counters& c = net.dev[i]->Phy().GetCounters();
    std::map<RxDropReason, uint64_t> counted = {
        {RxDropReason::kBelowSensitivity, c.drop_below_sensitivity},
        {RxDropReason::kSinr, c.drop_sinr},
        {RxDropReason::kBusyRx, c.drop_busy_rx},
        {RxDropReason::kBusyTx, c.drop_busy_tx},
        {RxDropReason::kCaptured, c.drop_captured},
        {RxDropReason::kCollision, c.drop_collision},
        {RxDropReason::kAbortedByTx, c.drop_aborted_by_tx},
        {RxDropReason::kOff, c.drop_off}};
    for (const auto& [reason, n] : counted) {
      EXPECT_EQ(n, traced[i][reason]) << "node " << i << " " << EnumToString(reason);
    }
  }
  EXPECT_EQ(traced[1][RxDropReason::kOff], 1u);
  EXPECT_GE(traced[2][RxDropReason::kBelowSensitivity], 1u);
  EXPECT_GE(traced[0][RxDropReason::kBusyTx] + traced[1][RxDropReason::kBusyTx], 1u);
}

}  // namespace
}  // namespace swarmnet
