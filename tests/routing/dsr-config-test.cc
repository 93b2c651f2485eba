// DsrConfig defaults against the table of RFC 4728 §9 and Validate's ranges.
#include "swarmnet/routing/dsr/dsr-config.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace swarmnet {
namespace {

TEST(DsrConfig, DefaultsAreRfc4728Section9) {
  const DsrConfig c;
  // RFC 4728 §9, in its units.
  EXPECT_EQ(c.discovery_hop_limit, 255);
  EXPECT_EQ(c.broadcast_jitter, MilliSeconds(10));
  EXPECT_EQ(c.route_cache_timeout, Seconds(300));
  EXPECT_EQ(c.send_buffer_timeout, Seconds(30));
  EXPECT_EQ(c.request_table_size, 64u);
  EXPECT_EQ(c.request_table_ids, 16u);
  EXPECT_EQ(c.max_request_rexmt, 16u);
  EXPECT_EQ(c.max_request_period, Seconds(10));
  EXPECT_EQ(c.request_period, MilliSeconds(500));
  EXPECT_EQ(c.nonprop_request_timeout, MilliSeconds(30));
  EXPECT_EQ(c.grat_reply_holdoff, Seconds(1));
  EXPECT_EQ(c.max_salvage_count, 15u);
  // ns-3 DsrRouting MaxSendBuffLen / MaxCacheLen.
  EXPECT_EQ(c.send_buffer_capacity, 64u);
  EXPECT_EQ(c.route_cache_capacity, 64u);
  EXPECT_TRUE(c.promiscuous_listening);
  EXPECT_TRUE(c.gratuitous_replies);
  EXPECT_NO_THROW(c.Validate());
}

// The message names the field, so a user knows what to fix.
void ExpectRejected(const DsrConfig& c, const std::string& field) {
  try {
    c.Validate();
    ADD_FAILURE() << "accepted bad " << field;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

TEST(DsrConfig, ValidateNamesTheBadField) {
  DsrConfig c;
  c.discovery_hop_limit = 0;
  ExpectRejected(c, "discovery_hop_limit");
  c = {};
  c.broadcast_jitter = -MilliSeconds(1);
  ExpectRejected(c, "broadcast_jitter");
  c = {};
  c.broadcast_jitter = Time();  // no jitter is allowed
  EXPECT_NO_THROW(c.Validate());
  c = {};
  c.route_cache_timeout = Time();
  ExpectRejected(c, "route_cache_timeout");
  c = {};
  c.send_buffer_timeout = -Seconds(1);
  ExpectRejected(c, "send_buffer_timeout");
  c = {};
  c.request_table_size = 0;
  ExpectRejected(c, "request_table_size");
  c = {};
  c.request_table_ids = 0;
  ExpectRejected(c, "request_table_ids");
  c = {};
  c.max_request_period = MilliSeconds(499);
  ExpectRejected(c, "max_request_period");
  c = {};
  c.max_request_period = MilliSeconds(500);  // equal: no doubling, allowed
  EXPECT_NO_THROW(c.Validate());
  c = {};
  c.nonprop_request_timeout = Time();
  ExpectRejected(c, "nonprop_request_timeout");
  c = {};
  c.max_salvage_count = 16;  // does not fit the 4-bit Salvage field
  ExpectRejected(c, "max_salvage_count");
  c = {};
  c.send_buffer_capacity = 0;
  ExpectRejected(c, "send_buffer_capacity");
  c = {};
  c.route_cache_capacity = 0;
  ExpectRejected(c, "route_cache_capacity");
}

}  // namespace
}  // namespace swarmnet
