#include "swarmnet/experiment/results/run-record.h"

#include <gtest/gtest.h>

#include <cmath>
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
