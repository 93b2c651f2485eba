// The DSR Route Request Table (RFC 4728 §4.3): the discovery back-off of
// §3.3.3/§8.2.1 (30 ms non-propagating, then 500 ms doubling to the 10 s
// cap, 1 + MaxRequestRexmt requests in all), duplicate suppression with the
// 16-id window and the 64-initiator bound, and our 16-bit identification.
#include "swarmnet/routing/dsr/dsr-request-table.h"

#include <gtest/gtest.h>

#include <vector>

namespace swarmnet {
namespace {

const Ipv4Address kTarget(10, 0, 0, 9);
Ipv4Address TableNode(uint32_t i) { return Ipv4Address(0x0A000000u + i); }

TEST(DsrRequestTable, BackoffSequenceAndGiveUp) {
  DsrRequestTable table{DsrConfig{}};
  // Expected waits, worked by hand from RFC 4728 §9 defaults.
  const std::vector<Time> expected{
      MilliSeconds(30), MilliSeconds(500), Seconds(1),  Seconds(2),  Seconds(4),  Seconds(8),
      Seconds(10),      Seconds(10),       Seconds(10), Seconds(10), Seconds(10), Seconds(10),
      Seconds(10),      Seconds(10),       Seconds(10), Seconds(10), Seconds(10)};
  ASSERT_EQ(expected.size(), 17u);  // 1 + MaxRequestRexmt (16)
  Time now;
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_FALSE(table.ShouldGiveUp(kTarget)) << i;
    EXPECT_EQ(table.NextHopLimit(kTarget), i == 0 ? 1 : 255) << i;
    EXPECT_EQ(table.NextTimeout(kTarget), expected[i]) << i;
    EXPECT_EQ(table.OnRequestSent(kTarget, now), expected[i]) << i;
    EXPECT_EQ(table.RetryAt(kTarget), now + expected[i]) << i;
    now += expected[i];
  }
  EXPECT_EQ(table.RequestsSent(kTarget), 17u);
  EXPECT_TRUE(table.ShouldGiveUp(kTarget));
  table.Reset(kTarget);
  EXPECT_FALSE(table.ShouldGiveUp(kTarget));
  EXPECT_EQ(table.RetryAt(kTarget), std::nullopt);
  EXPECT_EQ(table.NextHopLimit(kTarget), 1);
  EXPECT_EQ(table.OnRequestSent(kTarget, now), MilliSeconds(30));
}

TEST(DsrRequestTable, BackoffFollowsTheConfiguration) {
  DsrConfig c;
  c.nonprop_request_timeout = MilliSeconds(40);
  c.request_period = MilliSeconds(300);
  c.max_request_period = MilliSeconds(1000);
  c.max_request_rexmt = 3;
  c.discovery_hop_limit = 16;
  DsrRequestTable table(c);
  EXPECT_EQ(table.OnRequestSent(kTarget, Time()), MilliSeconds(40));
  EXPECT_EQ(table.NextHopLimit(kTarget), 16);
  EXPECT_EQ(table.OnRequestSent(kTarget, Time()), MilliSeconds(300));
  EXPECT_EQ(table.OnRequestSent(kTarget, Time()), MilliSeconds(600));
  EXPECT_FALSE(table.ShouldGiveUp(kTarget));
  EXPECT_EQ(table.OnRequestSent(kTarget, Time()), MilliSeconds(1000));  // 1200 capped
  EXPECT_TRUE(table.ShouldGiveUp(kTarget));
  // Targets are independent.
  EXPECT_EQ(table.RequestsSent(TableNode(3)), 0u);
  EXPECT_EQ(table.DiscoveriesUnderWay(), 1u);
}

TEST(DsrRequestTable, SuppressesDuplicatesWithinTheIdWindow) {
  DsrRequestTable table{DsrConfig{}};  // 16 ids per initiator
  const Ipv4Address init = TableNode(1);
  EXPECT_FALSE(table.SeenBefore(init, 7, kTarget));
  EXPECT_TRUE(table.SeenBefore(init, 7, kTarget));
  // Same id, other target, or other initiator: a different request.
  EXPECT_FALSE(table.SeenBefore(init, 7, TableNode(50)));
  EXPECT_FALSE(table.SeenBefore(TableNode(2), 7, kTarget));
  DsrRequestTable w{DsrConfig{}};
  for (uint16_t id = 0; id < 16; ++id) EXPECT_FALSE(w.SeenBefore(init, id, kTarget));
  for (uint16_t id = 0; id < 16; ++id) EXPECT_TRUE(w.SeenBefore(init, id, kTarget)) << id;
  // A 17th pushes out the oldest (id 0) only.
  EXPECT_FALSE(w.SeenBefore(init, 16, kTarget));
  EXPECT_TRUE(w.SeenBefore(init, 1, kTarget));
  EXPECT_FALSE(w.SeenBefore(init, 0, kTarget));  // forgotten, so new again (and re-recorded)
  EXPECT_FALSE(w.SeenBefore(init, 1, kTarget));  // 0's return pushed out 1
  EXPECT_TRUE(w.SeenBefore(init, 16, kTarget));
}

// The window is a ring: after it has wrapped more than once, exactly the last
// request_table_ids pairs are remembered.
TEST(DsrRequestTable, IdWindowKeepsTheLastPairsAfterWrappingTwice) {
  DsrConfig c;
  c.request_table_ids = 3;
  DsrRequestTable t{c};
  const Ipv4Address init = TableNode(1);
  for (uint16_t id = 0; id < 8; ++id) EXPECT_FALSE(t.SeenBefore(init, id, kTarget)) << id;
  for (uint16_t id = 5; id < 8; ++id) EXPECT_TRUE(t.SeenBefore(init, id, kTarget)) << id;
  EXPECT_FALSE(t.SeenBefore(init, 4, kTarget));  // forgotten; now replaces 5, the oldest
  EXPECT_FALSE(t.SeenBefore(init, 5, kTarget));
  EXPECT_TRUE(t.SeenBefore(init, 4, kTarget));
  EXPECT_TRUE(t.SeenBefore(init, 7, kTarget));  // 6 was replaced by 5, 7 is still there
  EXPECT_FALSE(t.SeenBefore(init, 6, kTarget));
}

TEST(DsrRequestTable, KeepsAtMostRequestTableSizeInitiatorsLeastRecentlyUsedOut) {
  DsrRequestTable table{DsrConfig{}};  // 64 initiators
  for (uint32_t i = 1; i <= 64; ++i) EXPECT_FALSE(table.SeenBefore(TableNode(i), 1, kTarget));
  EXPECT_EQ(table.InitiatorCount(), 64u);
  // Touch node 1, so node 2 is now the least recently used.
  EXPECT_TRUE(table.SeenBefore(TableNode(1), 1, kTarget));
  EXPECT_FALSE(table.SeenBefore(TableNode(65), 1, kTarget));
  EXPECT_EQ(table.InitiatorCount(), 64u);
  EXPECT_TRUE(table.SeenBefore(TableNode(1), 1, kTarget));
  EXPECT_TRUE(table.SeenBefore(TableNode(3), 1, kTarget));
  EXPECT_FALSE(table.SeenBefore(TableNode(2), 1, kTarget));  // was evicted; now back, evicting 4
  EXPECT_FALSE(table.SeenBefore(TableNode(4), 1, kTarget));
  EXPECT_EQ(table.InitiatorCount(), 64u);
}

TEST(DsrRequestTable, IdentificationCountsAndWrapsAt16Bits) {
  DsrRequestTable table(DsrConfig{}, 65534);
  EXPECT_EQ(table.NextIdentification(), 65534);
  EXPECT_EQ(table.NextIdentification(), 65535);
  EXPECT_EQ(table.NextIdentification(), 0);
  EXPECT_EQ(table.NextIdentification(), 1);
  DsrRequestTable fresh{DsrConfig{}};
  for (int i = 0; i < 65536; ++i) fresh.NextIdentification();
  EXPECT_EQ(fresh.NextIdentification(), 0);  // full cycle
}

TEST(DsrRequestTable, RejectsAnInvalidConfig) {
  DsrConfig c;
  c.request_table_size = 0;
  EXPECT_THROW(DsrRequestTable{c}, std::invalid_argument);
}

}  // namespace
}  // namespace swarmnet
