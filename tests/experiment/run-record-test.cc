#include "swarmnet/experiment/results/run-record.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace swarmnet::results {
namespace {

RunSpec Spec() { return {"paper-flows", 7, 3, {{"speed", "2"}, {"algorithm", "dsr"}}, ""}; }

TEST(RunSpecKey, IsStableAndIndependentOfParamOrder) {
  const RunSpec a = Spec();
  RunSpec b = a;
  std::swap(b.params[0], b.params[1]);
  EXPECT_EQ(a.Key(), b.Key());
  EXPECT_EQ(a.Key(), "paper-flows|algorithm=dsr,speed=2|seed=7|run=3");
}

TEST(RunSpecKey, DiffersInEveryField) {
  const std::string base = Spec().Key();
  RunSpec s = Spec();
  s.scenario = "other";
  EXPECT_NE(s.Key(), base);
  s = Spec();
  s.seed = 8;
  EXPECT_NE(s.Key(), base);
  s = Spec();
  s.run = 4;
  EXPECT_NE(s.Key(), base);
  s = Spec();
  s.params[0].second = "3";
  EXPECT_NE(s.Key(), base);
}

TEST(RunSpecKey, SeparatorsInValuesCannotForgeAnotherKey) {
  // Without escaping both would read "s|a=1,b=2|seed=1|run=1".
  const RunSpec one{"s", 1, 1, {{"a", "1,b=2"}}, ""};
  const RunSpec two{"s", 1, 1, {{"a", "1"}, {"b", "2"}}, ""};
  EXPECT_NE(one.Key(), two.Key());
  const RunSpec pipe{"s|a=1", 1, 1, {}, ""};
  const RunSpec plain{"s", 1, 1, {{"a", "1"}}, ""};
  EXPECT_NE(pipe.Key(), plain.Key());
}

RunRecord FullRecord() {
  RunRecord r;
  r.scenario = "paper-flows";
  r.algorithm = "dsr";
  r.seed = 7;
  r.run = 3;
  r.sim_time_s = 60;
  r.wall_time_s = 1.25;
  r.events = 123456789;
  r.started_at = "2024-05-01T12:00:00Z";
  r.swarmnet_version = "0.1.0";
  r.params = {{"speed", "2"}, {"algorithm", "dsr"}};
  r.flows = {{1, 0, 5, 100, 90, 90 * 512, 0.0123},
             {2, 1, 4, 10, 0, 0, std::numeric_limits<double>::quiet_NaN()}};
  r.flow_snapshots = {{1, 0, 0, 10, 4000, 3200.5}, {1, 1, 10, 20, 0, 0}};
  r.trajectories = {{0, 0, 0, 1.5, -2.25, true}, {0, 1, 10, 3.1, 0.1, false}};
  r.vehicle_events = {{3, 12.5, "destroyed"}};
  r.node_stats = {{0, "mac", "retries", 17}, {0, "routing", "route_errors", 2}};
  r.world = {{"obstacle", 1, 50, 50, 10, ""}, {"polygon", 2, 0, 0, 0, "0 0,10 0,10 10"}};
  return r;
}

TEST(RunRecordJson, RoundTripsEveryFieldIncludingNaN) {
  const RunRecord r = FullRecord();
  const RunRecord back = RunRecordFromJson(ToJson(r));
  EXPECT_TRUE(SameRecord(r, back));
  EXPECT_TRUE(std::isnan(back.flows[1].mean_delay_s));
  EXPECT_EQ(back.trajectories[1].alive, false);
  EXPECT_EQ(back.world[1].geometry, "0 0,10 0,10 10");
}

TEST(RunRecordJson, SameRecordNoticesADifference) {
  RunRecord other = FullRecord();
  other.trajectories[1].y = 0.2;
  EXPECT_FALSE(SameRecord(FullRecord(), other));
  other = FullRecord();
  other.flows[1].mean_delay_s = 0;  // NaN vs 0
  EXPECT_FALSE(SameRecord(FullRecord(), other));
}

TEST(RunRecordJson, MalformedInputNamesTheProblem) {
  EXPECT_THROW(RunRecordFromJson("{not json"), std::runtime_error);
  try {
    RunRecordFromJson(R"({"scenario": "x"})");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("algorithm"), std::string::npos) << e.what();
  }
}

TEST(FailedRecord, CarriesTheSpecIdentityAndError) {
  const RunRecord r = FailedRecord(Spec(), "boom");
  EXPECT_EQ(r.status, "failed");
  EXPECT_EQ(r.error, "boom");
  EXPECT_EQ(r.seed, 7u);
  EXPECT_EQ(r.run, 3u);
  EXPECT_EQ(r.scenario, "paper-flows");
  EXPECT_EQ(r.params, Spec().params);
  EXPECT_EQ(r.started_at.size(), 20u);  // YYYY-MM-DDTHH:MM:SSZ
}

}  // namespace
}  // namespace swarmnet::results

namespace swarmnet::results {
namespace {
// The resolved scenario's digest is part of the identity: an edited base is a
// new run, an unchanged one the same (issue #14).
TEST(RunSpecKey, ContentDigestIsPartOfTheKey) {
  RunSpec a = Spec(), b = Spec();
  EXPECT_EQ(a.Key(), b.Key());
  a.content = "0123456789abcdef";
  EXPECT_NE(a.Key(), b.Key());
  EXPECT_EQ(a.Key(), b.Key() + "|content=0123456789abcdef");
  b.content = a.content;
  EXPECT_EQ(a.Key(), b.Key());
}
}  // namespace
}  // namespace swarmnet::results

namespace swarmnet::results {
namespace {
// Every field and every row type set, none at its default, so a field the
// binary form dropped or confused with its neighbour shows in SameRecord.
RunRecord EveryField() {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  RunRecord r;
  r.scenario = "fig2";
  r.algorithm = "alg2";
  r.status = "failed";
  r.error = std::string("with \0 inside and \xff", 20);
  r.seed = 0xFFFFFFFFFFFFFFFFull;
  r.run = 42;
  r.sim_time_s = 10.5;
  r.wall_time_s = nan;
  r.events = 987654321012ull;
  r.started_at = "2026-12-18T11:00:00Z";
  r.swarmnet_version = "1.2.3";
  r.params = {{"controller.algorithm", "2"}, {"", ""}};
  r.flows = {{1, 2, 3, 4, 5, 6, nan}, {-7, 8, 9, 10, 11, 12, 0.25}};
  r.flow_snapshots = {{1, 2, 3.5, 4.5, 5, nan}};
  r.trajectories = {{1, 2, 3.5, -4.5, 5.5, false}, {6, 7, 8, 9, 10, true}};
  r.vehicle_events = {{3, 1.5, "destroyed"}};
  r.node_stats = {{4, "mac", "retries", 17.5}, {5, "", "x", nan}};
  r.world = {{"polygon", 9, 1.5, 2.5, 3.5, "0 0,10 0,10 10"}};
  r.faults = {{1, "drop", -1, 2, 3, 4.5, -1, 0.5, 7, 1e-5, true, 11, 12, 13, 14, 15, 16}};
  r.link_snapshots = {{1, 2, 3, 0.5, 0.25, 12.5, nan, 80.5, 3.5, true, false}};
  r.connectivity = {{1, 2.5, 3, 4, 5, 6, 0.75, nan, 7, 8}};
  r.articulation_points = {{3, 4}, {5, 6}};
  r.route_snapshots = {{1, 2, -1, ""}, {3, 4, 2, "0 2 5"}};
  r.knowledge_snapshots = {{1, 2, 3, 4.5, nan}};
  r.threat_snapshots = {{1, 2, 3.5, 4.5, 5.5}};
  r.relay_events = {{1.5, "dispatch", 7, 2.5, 3.5}};
  r.relay_nodes = {{7, 30.5, 120.25, 40.5, 99}};
  return r;
}

TEST(RunRecordBinary, RoundTripsEveryFieldIncludingNaN) {
  const RunRecord r = EveryField();
  const RunRecord back = DecodeRunRecord(EncodeRunRecord(r));
  EXPECT_TRUE(SameRecord(r, back));
  EXPECT_EQ(back.error.size(), 20u);
  EXPECT_TRUE(std::isnan(back.wall_time_s));
  EXPECT_TRUE(SameRecord(FullRecord(), DecodeRunRecord(EncodeRunRecord(FullRecord()))));
  EXPECT_TRUE(SameRecord(RunRecord{}, DecodeRunRecord(EncodeRunRecord(RunRecord{}))));
  // What the JSON form carries, the binary form carries too.
  EXPECT_EQ(ToJson(back), ToJson(r));
}

TEST(RunRecordBinary, EveryFieldMatters) {
  // Each change to one field changes the bytes: nothing is left out.
  const std::string base = EncodeRunRecord(EveryField());
  RunRecord r = EveryField();
  r.relay_nodes[0].frames = 98;
  EXPECT_NE(EncodeRunRecord(r), base);
  r = EveryField();
  r.faults[0].ups = 17;
  EXPECT_NE(EncodeRunRecord(r), base);
  r = EveryField();
  r.link_snapshots[0].bridge = true;
  EXPECT_NE(EncodeRunRecord(r), base);
  EXPECT_FALSE(SameRecord(DecodeRunRecord(EncodeRunRecord(r)), EveryField()));
}

TEST(RunRecordBinary, DamagedBytesThrowInsteadOfReadingPastTheEnd) {
  const std::string bytes = EncodeRunRecord(EveryField());
  // Every truncation is refused.
  for (size_t n = 0; n < bytes.size(); ++n)
    EXPECT_THROW(DecodeRunRecord(std::string_view(bytes).substr(0, n)), std::runtime_error) << n;
  EXPECT_THROW(DecodeRunRecord(bytes + "x"), std::runtime_error);
  EXPECT_THROW(DecodeRunRecord(ToJson(EveryField())), std::runtime_error);
  std::string bad = bytes;
  bad[0] = 'X';
  EXPECT_THROW(DecodeRunRecord(bad), std::runtime_error);
  // A count of 2^60 rows is refused before anything is allocated for it.
  std::string huge = EncodeRunRecord(RunRecord{});
  const uint64_t count = uint64_t{1} << 60;  // relay_nodes, the last count
  std::memcpy(huge.data() + huge.size() - sizeof count, &count, sizeof count);
  EXPECT_THROW(DecodeRunRecord(huge), std::runtime_error);
}
}  // namespace
}  // namespace swarmnet::results
