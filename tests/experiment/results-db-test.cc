#include "swarmnet/experiment/results/results-db.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "results/results-schema.h"
#include "swarmnet/experiment/detail/sqlite-connection.h"
#include "temp-path.h"

namespace swarmnet::results {
namespace {

using testing::TempPath;

constexpr const char* kVersion = "0.1.0-test";

int64_t Count(ResultsDb& db, const std::string& sql) {
  SqliteStatement q(db.Connection(), sql);
  EXPECT_TRUE(q.Step()) << sql;
  return q.Int64(0);
}

// The schema as the task specifies it (docs/RESULTS.md), written out
// independently of results-schema.cc.
const std::map<std::string, std::vector<std::string>>& ExpectedColumns() {
  static const std::map<std::string, std::vector<std::string>> columns = {
      {"meta", {"key", "value"}},
      {"runs",
       {"run_id", "sweep", "run_key", "scenario", "seed", "run", "algorithm", "status", "error",
        "sim_time_s", "wall_time_s", "events", "started_at", "swarmnet_version"}},
      {"params", {"run_id", "name", "value"}},
      {"flows",
       {"run_id", "flow_id", "src_node", "dst_node", "tx_packets", "rx_packets", "rx_bytes",
        "mean_delay_s"}},
      {"flow_snapshots",
       {"run_id", "flow_id", "snapshot", "t_start_s", "t_end_s", "rx_bytes", "throughput_bps"}},
      {"trajectories", {"run_id", "node", "snapshot", "t_s", "x", "y", "alive"}},
      {"vehicle_events", {"run_id", "node", "t_s", "kind"}},
      {"node_stats", {"run_id", "node", "layer", "name", "value"}},
      {"world", {"run_id", "kind", "id", "x", "y", "radius", "geometry"}},
      {"faults",
       {"run_id", "rule", "kind", "node", "tx", "rx", "start_s", "end_s", "probability", "bits",
        "ber", "above_fcs", "matched", "dropped", "corrupted", "bits_flipped", "downs", "ups"}},
      {"link_snapshots",
       {"run_id", "snapshot", "a", "b", "success_ab", "success_ba", "snr_ab_db", "snr_ba_db",
        "path_loss_db", "obstruction_db", "linked", "bridge"}},
      {"connectivity",
       {"run_id", "snapshot", "t_s", "nodes", "links", "components", "largest_component", "lambda2",
        "lambda2_weighted", "bridges", "articulation_points"}},
      {"articulation_points", {"run_id", "snapshot", "node"}},
      {"route_snapshots", {"run_id", "flow_id", "snapshot", "hops", "path"}},
      {"knowledge_snapshots", {"run_id", "node", "snapshot", "known", "max_age_s", "mean_age_s"}},
      {"threat_snapshots", {"run_id", "threat", "snapshot", "t_s", "x", "y"}},
      {"relay_events", {"run_id", "t_s", "kind", "node", "x", "y"}},
      {"relay_nodes", {"run_id", "node", "altitude_m", "flight_distance_m", "airtime_s", "frames"}},
  };
  return columns;
}

TEST(ResultsDbSchema, HasExactlyTheSpecifiedTablesAndColumns) {
  TempPath path(".db");
  ResultsDb db(path.str(), kVersion);
  std::vector<std::string> tables;
  {
    SqliteStatement q(
        db.Connection(),
        "SELECT name FROM sqlite_schema WHERE type = 'table' AND name NOT LIKE 'sqlite_%' "
        "ORDER BY name");
    while (q.Step()) tables.push_back(q.Text(0));
  }
  std::vector<std::string> expected_tables;
  for (const auto& [name, cols] : ExpectedColumns()) expected_tables.push_back(name);
  EXPECT_EQ(tables, expected_tables);
  for (const auto& [table, cols] : ExpectedColumns()) {
    SqliteStatement info(db.Connection(), "SELECT name FROM pragma_table_info('" + table + "')");
    std::vector<std::string> got;
    while (info.Step()) got.push_back(info.Text(0));
    EXPECT_EQ(got, cols) << table;
  }
}

TEST(ResultsDbSchema, ChildTablesReferenceRunsAndAreIndexedOnRunId) {
  TempPath path(".db");
  ResultsDb db(path.str(), kVersion);
  for (const auto& [table, cols] : ExpectedColumns()) {
    if (table == "meta" || table == "runs") continue;
    SqliteStatement fk(db.Connection(),
                       "SELECT \"table\", \"from\", \"to\", on_delete FROM "
                       "pragma_foreign_key_list('" +
                           table + "')");
    ASSERT_TRUE(fk.Step()) << table << " has no foreign key";
    EXPECT_EQ(fk.Text(0), "runs");
    EXPECT_EQ(fk.Text(1), "run_id");
    EXPECT_EQ(fk.Text(2), "run_id");
    EXPECT_EQ(fk.Text(3), "CASCADE");
    // An index whose first column is run_id.
    EXPECT_GE(Count(db, "SELECT count(*) FROM pragma_index_list('" + table +
                            "') AS l, pragma_index_info(l.name) AS i WHERE i.seqno = 0 AND "
                            "i.name = 'run_id'"),
              1)
        << table;
  }
  EXPECT_EQ(Count(db,
                  "SELECT count(*) FROM pragma_index_list('runs') AS l WHERE l.\"unique\" = 1 AND "
                  "(SELECT group_concat(name) FROM pragma_index_info(l.name)) = 'sweep,run_key'"),
            1);
}

TEST(ResultsDbSchema, VersionMetaAndWal) {
  TempPath path(".db");
  ResultsDb db(path.str(), kVersion);
  EXPECT_EQ(db.SchemaVersion(), kSchemaVersion);
  SqliteStatement meta(db.Connection(), "SELECT key, value FROM meta ORDER BY key");
  std::map<std::string, std::string> kv;
  while (meta.Step()) kv[meta.Text(0)] = meta.Text(1);
  EXPECT_EQ(kv["schema_version"], std::to_string(kSchemaVersion));
  EXPECT_EQ(kv["swarmnet_version"], kVersion);
  SqliteStatement mode(db.Connection(), "PRAGMA journal_mode");
  ASSERT_TRUE(mode.Step());
  EXPECT_EQ(mode.Text(0), "wal");
  SqliteStatement fk(db.Connection(), "PRAGMA foreign_keys");
  ASSERT_TRUE(fk.Step());
  EXPECT_EQ(fk.Int64(0), 1);
}

TEST(ResultsDbSchema, ReopeningKeepsDataAndCreatorVersion) {
  TempPath path(".db");
  {
    ResultsDb db(path.str(), "0.1.0");
    RunRecord r;
    r.scenario = "s";
    db.WriteRun(r, "sw", "k1");
  }
  ResultsDb again(path.str(), "9.9.9");
  EXPECT_EQ(again.CompletedKeys("sw"), std::set<std::string>{"k1"});
  SqliteStatement v(again.Connection(), "SELECT value FROM meta WHERE key = 'swarmnet_version'");
  ASSERT_TRUE(v.Step());
  EXPECT_EQ(v.Text(0), "0.1.0");
}

TEST(ResultsDbSchema, NewerSchemaVersionIsAClearError) {
  TempPath path(".db");
  {
    ResultsDb db(path.str(), kVersion);
    db.Connection().Exec("PRAGMA user_version = " + std::to_string(kSchemaVersion + 1));
  }
  try {
    ResultsDb db(path.str(), kVersion);
    FAIL() << "opened a newer schema";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path.str()), std::string::npos) << msg;
    EXPECT_NE(msg.find("newer"), std::string::npos) << msg;
    EXPECT_NE(msg.find(std::to_string(kSchemaVersion + 1)), std::string::npos) << msg;
  }
}

TEST(ResultsDbSchema, ForeignDatabaseIsRefused) {
  TempPath path(".db");
  {
    SqliteConnection raw(path.str());
    raw.Exec("CREATE TABLE something (x)");
  }
  try {
    ResultsDb db(path.str(), kVersion);
    FAIL() << "opened a database that is not a results database";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("not a swarmnet results database"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find(path.str()), std::string::npos);
  }
}

TEST(ResultsDbSchema, UnopenableFileNamesThePath) {
  try {
    ResultsDb db("/nonexistent-dir/x/results.db", kVersion);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x/results.db"), std::string::npos);
  }
}

RunRecord SampleRecord() {
  RunRecord r;
  r.scenario = "paper-flows";
  r.algorithm = "dsr";
  r.seed = 11;
  r.run = 2;
  r.sim_time_s = 300;
  r.wall_time_s = 4.5;
  r.events = 987654;
  r.started_at = "2024-05-01T12:00:00Z";
  r.swarmnet_version = "0.1.0";
  r.params = {{"vehicles", "8"}, {"algorithm", "dsr"}, {"speed", "1.5"}};
  r.flows = {{1, 0, 7, 1000, 950, 950 * 512, 0.021},
             {2, 3, 4, 500, 0, 0, std::numeric_limits<double>::quiet_NaN()}};
  for (int s = 0; s < 30; ++s)
    r.flow_snapshots.push_back(
        {1, s, 10.0 * s, 10.0 * (s + 1), 4096u * static_cast<unsigned>(s), 4096.0 * 8 * s / 10});
  for (int node = 0; node < 8; ++node)
    for (int s = 0; s < 30; ++s)
      r.trajectories.push_back({node, s, 10.0 * s, node + 0.5 * s, -0.25 * s, s < 20 || node != 3});
  r.vehicle_events = {{3, 200.0, "destroyed"}, {5, 12.5, "goal_reached"}};
  r.node_stats = {{0, "mac", "retries", 17}, {0, "routing", "route_errors", 2}};
  r.world = {{"obstacle", 1, 50, 50, 10, ""}, {"polygon", 2, 0, 0, 0, "[[0,0],[10,0],[10,10]]"}};
  return r;
}

TEST(ResultsDbWrite, RunReadsBackEqual) {
  TempPath path(".db");
  ResultsDb db(path.str(), kVersion);
  const RunRecord r = SampleRecord();
  const int64_t id = db.WriteRun(r, "study", "key-a");
  const RunRecord back = db.ReadRun(id);
  EXPECT_TRUE(SameRecord(r, back)) << ToJson(back);
  EXPECT_EQ(Count(db, "SELECT count(*) FROM trajectories WHERE run_id = " + std::to_string(id)),
            8 * 30);
  // NaN is stored as NULL, not as a number.
  EXPECT_EQ(Count(db, "SELECT count(*) FROM flows WHERE mean_delay_s IS NULL"), 1);
  EXPECT_THROW(db.ReadRun(id + 100), std::runtime_error);
}

// Every child table a record can violate, last one last: the earlier rows
// of the run (runs, params, flows, ...) have already been inserted when the
// violation happens, and the transaction must take them all back.
TEST(ResultsDbWrite, FailureMidWayLeavesNoRowsOfThatRun) {
  TempPath path(".db");
  ResultsDb db(path.str(), kVersion);
  const int64_t kept = db.WriteRun(SampleRecord(), "study", "good");

  std::vector<std::pair<std::string, RunRecord>> bad;
  RunRecord dup_param = SampleRecord();
  dup_param.params.push_back({"vehicles", "9"});
  bad.emplace_back("duplicate param", dup_param);
  RunRecord backwards_snapshot = SampleRecord();
  backwards_snapshot.flow_snapshots.back().t_end_s = -1;  // after all flows and 29 snapshots
  bad.emplace_back("snapshot ends before it starts", backwards_snapshot);
  RunRecord dup_point = SampleRecord();
  dup_point.trajectories.push_back(dup_point.trajectories.front());
  bad.emplace_back("trajectory point twice", dup_point);
  RunRecord dup_stat = SampleRecord();
  dup_stat.node_stats.push_back(dup_stat.node_stats.front());
  bad.emplace_back("node stat twice", dup_stat);
  RunRecord dup_fault = SampleRecord();
  dup_fault.faults.push_back({0, "drop", -1, 0, 1, 0, -1, 0.5, 1, 0, false, 10, 5, 0, 0, 0, 0});
  dup_fault.faults.push_back(dup_fault.faults.front());  // rows before it must go too
  bad.emplace_back("fault rule twice", dup_fault);
  RunRecord huge = SampleRecord();
  huge.world.back().id = 3;
  huge.events = std::numeric_limits<uint64_t>::max();  // does not fit INTEGER
  bad.emplace_back("events out of range", huge);

  const char* tables[] = {"runs",           "params",     "flows", "flow_snapshots", "trajectories",
                          "vehicle_events", "node_stats", "world", "faults"};
  std::map<std::string, int64_t> before;
  for (const char* t : tables) before[t] = Count(db, std::string("SELECT count(*) FROM ") + t);
  for (const auto& [what, record] : bad) {
    try {
      db.WriteRun(record, "study", "bad");
      ADD_FAILURE() << what << ": write succeeded";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(path.str()), std::string::npos) << e.what();
    }
    for (const char* t : tables)
      EXPECT_EQ(Count(db, std::string("SELECT count(*) FROM ") + t), before[t])
          << what << ": " << t;
  }
  EXPECT_FALSE(db.FindRun("study", "bad").has_value());
  EXPECT_TRUE(SameRecord(db.ReadRun(kept), SampleRecord()));
  // The connection is still usable after the rollbacks.
  EXPECT_GT(db.WriteRun(SampleRecord(), "study", "good2"), kept);
}

TEST(ResultsDbWrite, CompletedAndFailedKeysPerSweep) {
  TempPath path(".db");
  ResultsDb db(path.str(), kVersion);
  RunRecord ok = SampleRecord();
  RunRecord failed = SampleRecord();
  failed.status = "failed";
  failed.error = "boom";
  db.WriteRun(ok, "a", "k1");
  db.WriteRun(ok, "a", "k2");
  db.WriteRun(failed, "a", "k3");
  db.WriteRun(ok, "b", "k1");
  db.WriteRun(ok, "b", "");  // no identity: not resumable, never a key
  db.WriteRun(ok, "b", "");
  EXPECT_EQ(db.CompletedKeys("a"), (std::set<std::string>{"k1", "k2"}));
  EXPECT_EQ(db.FailedKeys("a"), (std::set<std::string>{"k3"}));
  EXPECT_EQ(db.CompletedKeys("b"), (std::set<std::string>{"k1"}));
  EXPECT_TRUE(db.CompletedKeys("c").empty());
  EXPECT_TRUE(db.HasCompletedRun("a", "k2"));
  EXPECT_FALSE(db.HasCompletedRun("a", "k3"));
  EXPECT_FALSE(db.HasCompletedRun("b", "k2"));
  EXPECT_EQ(db.RunIds("b").size(), 3u);
}

TEST(ResultsDbWrite, FailedRunIsReplacedCompletedRunIsNot) {
  TempPath path(".db");
  ResultsDb db(path.str(), kVersion);
  RunRecord failed = SampleRecord();
  failed.status = "failed";
  failed.error = "boom";
  const int64_t first = db.WriteRun(failed, "a", "k");
  const int64_t second = db.WriteRun(SampleRecord(), "a", "k");
  EXPECT_GT(second, first);  // never reused
  EXPECT_EQ(Count(db, "SELECT count(*) FROM runs WHERE run_key = 'k'"), 1);
  // ON DELETE CASCADE took the failed run's child rows with it.
  EXPECT_EQ(Count(db, "SELECT count(*) FROM trajectories WHERE run_id = " + std::to_string(first)),
            0);
  EXPECT_THROW(db.WriteRun(SampleRecord(), "a", "k"), std::runtime_error);
  EXPECT_EQ(Count(db, "SELECT count(*) FROM runs"), 1);
}

TEST(ResultsDbWrite, StatusMustBeOkOrFailed) {
  TempPath path(".db");
  ResultsDb db(path.str(), kVersion);
  RunRecord r = SampleRecord();
  r.status = "maybe";
  EXPECT_THROW(db.WriteRun(r, "a", "k"), std::runtime_error);
  EXPECT_EQ(Count(db, "SELECT count(*) FROM runs"), 0);
}

RunRecord WithFaults() {
  RunRecord r;
  r.scenario = "faulty";
  r.faults.push_back({0, "node-down", 2, -1, -1, 5, 12, 1, 1, 0, false, 0, 0, 0, 0, 1, 1});
  r.faults.push_back({1, "drop", -1, 0, 3, 0, -1, 0.25, 1, 0, false, 1200, 301, 0, 0, 0, 0});
  r.faults.push_back({2, "corrupt", 4, -1, -1, 1.5, 9, 0.5, 3, 1e-4, true, 80, 0, 40, 120, 0, 0});
  return r;
}

TEST(ResultsDbFaults, RowsRoundTripWithNullForAnyAndForever) {
  TempPath path(".db");
  ResultsDb db(path.str(), kVersion);
  const RunRecord r = WithFaults();
  const int64_t id = db.WriteRun(r, "", "");
  EXPECT_TRUE(SameRecord(db.ReadRun(id), r));
  EXPECT_EQ(Count(db, "SELECT count(*) FROM faults WHERE run_id = " + std::to_string(id)), 3);
  // -1 (any) and "until the end" are NULL in SQL.
  EXPECT_EQ(Count(db,
                  "SELECT count(*) FROM faults WHERE rule = 1 AND node IS NULL AND tx = 0 "
                  "AND rx = 3 AND end_s IS NULL AND dropped = 301"),
            1);
  EXPECT_EQ(Count(db,
                  "SELECT count(*) FROM faults WHERE kind = 'corrupt' AND above_fcs = 1 AND "
                  "bits_flipped = 120"),
            1);
  // And through the JSON that workers send.
  EXPECT_TRUE(SameRecord(RunRecordFromJson(ToJson(r)), r));
}

TEST(ResultsDbFaults, RecordWithoutFaultsHasNoFaultsInItsJson) {
  RunRecord r;
  r.scenario = "plain";
  EXPECT_EQ(ToJson(r).find("faults"), std::string::npos);
  EXPECT_TRUE(SameRecord(RunRecordFromJson(ToJson(r)), r));
}

TEST(ResultsDbFaults, AVersion1FileIsMigratedOnOpen) {
  TempPath path(".db");
  int64_t old_run = 0;
  {
    ResultsDb db(path.str(), kVersion);
    RunRecord r;
    r.scenario = "from version 1";
    old_run = db.WriteRun(r, "sw", "k1");
    // Make it what version 1 wrote: no faults table (nor version 3's), version 1.
    db.Connection().Exec("DROP TABLE faults");
    for (const char* t :
         {"link_snapshots", "connectivity", "articulation_points", "route_snapshots",
          "knowledge_snapshots", "threat_snapshots", "relay_events", "relay_nodes"}) {
      db.Connection().Exec(std::string("DROP TABLE ") + t);
    }
    db.Connection().Exec("UPDATE meta SET value = '1' WHERE key = 'schema_version'");
    db.Connection().Exec("PRAGMA user_version = 1");
  }
  ResultsDb db(path.str(), kVersion);
  EXPECT_EQ(db.SchemaVersion(), kSchemaVersion);
  SqliteStatement meta(db.Connection(), "SELECT value FROM meta WHERE key = 'schema_version'");
  ASSERT_TRUE(meta.Step());
  EXPECT_EQ(meta.Text(0), std::to_string(kSchemaVersion));
  EXPECT_EQ(db.ReadRun(old_run).scenario, "from version 1");
  EXPECT_EQ(db.CompletedKeys("sw"), std::set<std::string>{"k1"});
  const RunRecord r = WithFaults();
  EXPECT_TRUE(SameRecord(db.ReadRun(db.WriteRun(r, "", "")), r));
}

RunRecord WithRelays() {
  RunRecord r;
  r.scenario = "relays";
  r.relay_events = {{3.0, "request", 1, 10.5, 2.25},
                    {3.5, "ack", 1, 10.75, 2.5},
                    {4.0, "dispatch", 5, 12, 9},
                    {20.0, "recall", 5, 2, 2},
                    {21.0, "lost", 2, 1, 1}};
  r.relay_nodes = {{5, 20, 31.5, 0.125, 400}, {6, 20, 0, 0, 0}};
  return r;
}

TEST(ResultsDbRelays, RelayRowsRoundTripThroughTheDatabaseAndJson) {
  TempPath path(".db");
  ResultsDb db(path.str(), kVersion);
  const RunRecord r = WithRelays();
  const int64_t id = db.WriteRun(r, "", "");
  EXPECT_TRUE(SameRecord(db.ReadRun(id), r));
  EXPECT_TRUE(SameRecord(RunRecordFromJson(ToJson(r)), r));
  SqliteStatement q(db.Connection(),
                    "SELECT count(*) FROM relay_events WHERE kind = 'request' AND node = 1");
  ASSERT_TRUE(q.Step());
  EXPECT_EQ(q.Int64(0), 1);
  RunRecord plain;
  plain.scenario = "plain";
  EXPECT_EQ(ToJson(plain).find("relay"), std::string::npos);
}

TEST(ResultsDbRelays, AnUnknownEventKindIsRefused) {
  TempPath path(".db");
  ResultsDb db(path.str(), kVersion);
  RunRecord r = WithRelays();
  r.relay_events[0].kind = "teleport";
  EXPECT_ANY_THROW(db.WriteRun(r, "", ""));
}

RunRecord WithConnectivity() {
  RunRecord r;
  r.scenario = "graph";
  const double nan = std::numeric_limits<double>::quiet_NaN();
  r.connectivity.push_back({0, 0.0, 4, 3, 1, 4, 0.5857864376, 0.41, 3, 2});
  r.connectivity.push_back({1, 1.0, 4, 1, 3, 2, 0, 0, 1, 0});
  r.connectivity.push_back({2, 2.0, 2000, 5000, 1, 2000, nan, nan, 0, 0});
  r.link_snapshots.push_back({0, 0, 1, 0.99, 0.98, 20.5, 20.1, 70.2, 0, true, true});
  r.link_snapshots.push_back({0, 1, 3, 0.2, 0.0, 3.1, -1.5, 80.0, 12.5, false, false});
  r.articulation_points.push_back({0, 1});
  r.articulation_points.push_back({0, 2});
  r.route_snapshots.push_back({0, 0, 2, "0 1 4"});
  r.route_snapshots.push_back({0, 1, -1, ""});
  return r;
}

TEST(ResultsDbConnectivity, RowsRoundTripWithNullForNoRouteAndNoLambda2) {
  TempPath path(".db");
  ResultsDb db(path.str(), kVersion);
  const RunRecord r = WithConnectivity();
  const int64_t id = db.WriteRun(r, "", "");
  EXPECT_TRUE(SameRecord(db.ReadRun(id), r));
  EXPECT_EQ(Count(db, "SELECT count(*) FROM connectivity WHERE lambda2 IS NULL"), 1);
  EXPECT_EQ(Count(db, "SELECT count(*) FROM route_snapshots WHERE hops IS NULL AND path = ''"), 1);
  EXPECT_EQ(Count(db, "SELECT count(*) FROM link_snapshots WHERE bridge = 1 AND a = 0 AND b = 1"),
            1);
  EXPECT_TRUE(SameRecord(RunRecordFromJson(ToJson(r)), r));
  // A different route is a different record.
  RunRecord other = r;
  other.route_snapshots[0].path = "0 2 4";
  EXPECT_FALSE(SameRecord(other, r));
}

TEST(ResultsDbConnectivity, ALinkRowNeedsAOrderedPair) {
  TempPath path(".db");
  ResultsDb db(path.str(), kVersion);
  RunRecord r = WithConnectivity();
  r.link_snapshots[0].a = 5;  // 5 > b = 1
  EXPECT_THROW(db.WriteRun(r, "", ""), std::runtime_error);
}

TEST(ResultsDbConnectivity, AVersion2FileIsMigratedOnOpen) {
  TempPath path(".db");
  int64_t old_run = 0;
  {
    ResultsDb db(path.str(), kVersion);
    old_run = db.WriteRun(WithFaults(), "sw", "k2");
    // Make it what version 2 wrote: no version-3 tables, version 2.
    for (const char* t :
         {"link_snapshots", "connectivity", "articulation_points", "route_snapshots",
          "knowledge_snapshots", "threat_snapshots", "relay_events", "relay_nodes"}) {
      db.Connection().Exec(std::string("DROP TABLE ") + t);
    }
    db.Connection().Exec("UPDATE meta SET value = '2' WHERE key = 'schema_version'");
    db.Connection().Exec("PRAGMA user_version = 2");
  }
  ResultsDb db(path.str(), kVersion);
  EXPECT_EQ(db.SchemaVersion(), 3);
  EXPECT_EQ(Count(db, "SELECT count(*) FROM meta WHERE key = 'schema_version' AND value = '3'"), 1);
  EXPECT_TRUE(SameRecord(db.ReadRun(old_run), WithFaults()));
  EXPECT_EQ(db.CompletedKeys("sw"), std::set<std::string>{"k2"});
  const RunRecord r = WithConnectivity();
  EXPECT_TRUE(SameRecord(db.ReadRun(db.WriteRun(r, "", "")), r));
}

// Version 3 (viewer part): knowledge_snapshots and threat_snapshots rows
// round-trip (NaN ages as NULL) through the database and the worker JSON.
TEST(ResultsDbSchema, StoresKnowledgeAndThreatSnapshots) {
  TempPath path(".db");
  ResultsDb db(path.str(), kVersion);
  RunRecord r;
  r.scenario = "with knowledge";
  const double nan = std::numeric_limits<double>::quiet_NaN();
  r.knowledge_snapshots = {{0, 0, 3, 1.5, 0.75}, {1, 0, 2, nan, nan}};
  r.threat_snapshots = {{0, 0, 0.0, 35.0, 30.0}, {0, 1, 1.0, 34.9, 31.2}};
  const int64_t id = db.WriteRun(r, "", "");
  EXPECT_TRUE(SameRecord(db.ReadRun(id), r));
  EXPECT_EQ(Count(db, "SELECT count(*) FROM knowledge_snapshots WHERE max_age_s IS NULL"), 1);
  EXPECT_TRUE(SameRecord(RunRecordFromJson(ToJson(r)), r));
  RunRecord other = r;
  other.threat_snapshots[1].y = 31.3;
  EXPECT_FALSE(SameRecord(other, r));
  // A duplicate (node, snapshot) rolls the run back.
  RunRecord dup = r;
  dup.knowledge_snapshots.push_back(dup.knowledge_snapshots.front());
  EXPECT_THROW(db.WriteRun(dup, "", ""), std::runtime_error);
}

}  // namespace
}  // namespace swarmnet::results
