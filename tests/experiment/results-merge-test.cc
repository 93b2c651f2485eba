#include "swarmnet/experiment/results/results-merge.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "results/results-schema.h"
#include "swarmnet/experiment/detail/sqlite-connection.h"
#include "swarmnet/experiment/results/results-db.h"
#include "temp-path.h"

namespace swarmnet::results {
namespace {

using testing::TempPath;

constexpr const char* kMergeVersion = "0.1.0-test";

// A record with rows in every table a RunRecord fills; `salt` changes the
// results (flows), `wall` only how long it took.
RunRecord Record(const std::string& scenario, uint64_t run, int salt = 0, double wall = 1.5) {
  RunRecord r;
  r.scenario = scenario;
  r.algorithm = "alg1";
  r.seed = 1;
  r.run = run;
  r.sim_time_s = 20;
  r.wall_time_s = wall;
  r.events = 1000 + run;
  r.started_at = "2026-12-18T04:00:0" + std::to_string(static_cast<int>(wall) % 10) + "Z";
  r.swarmnet_version = "0.1.0";
  r.params = {{"run.run", std::to_string(run)}, {"run.duration", "20"}};
  r.flows = {{1, 0, 3, 100 + run, 90 + static_cast<uint64_t>(salt), 9000, 0.01}};
  for (int s = 0; s < 5; ++s) r.flow_snapshots.push_back({1, s, 1.0 * s, 1.0 * s + 1, 100, 800});
  for (int node = 0; node < 3; ++node)
    for (int s = 0; s < 5; ++s)
      r.trajectories.push_back({node, s, 1.0 * s, node + 0.5, 0.25, true});
  r.vehicle_events = {{1, 3.5, "arrived"}};
  r.node_stats = {{0, "mac", "retries", 3}, {1, "dsr", "salvaged", 1}};
  r.world = {{"obstacle", 0, 6, 6, 3, ""}};
  r.faults = {{0, "drop", -1, 0, 3, 0, -1, 0.5, 1, 0, false, 10, 5, 0, 0, 0, 0}};
  return r;
}

RunRecord Failed(const std::string& scenario, uint64_t run) {
  RunRecord r;
  r.scenario = scenario;
  r.seed = 1;
  r.run = run;
  r.status = "failed";
  r.error = "worker died: signal 9 (Killed)";
  return r;
}

int64_t CountMerged(SqliteConnection& db, const std::string& sql) {
  SqliteStatement q(db, sql);
  EXPECT_TRUE(q.Step()) << sql;
  return q.Int64(0);
}

// Every table of the schema with a run_id column, found as merge finds
// them, so tables added later are checked too.
std::vector<std::string> ChildTables() {
  SqliteConnection reference(":memory:");
  reference.Exec(SchemaSql());
  std::vector<std::string> tables;
  SqliteStatement q(reference,
                    "SELECT m.name FROM sqlite_schema m WHERE m.type = 'table' AND m.name <> "
                    "'runs' AND EXISTS (SELECT 1 FROM pragma_table_info(m.name) WHERE name = "
                    "'run_id') ORDER BY m.name");
  while (q.Step()) tables.push_back(q.Text(0));
  return tables;
}

// (sweep, key) -> "status rows-per-child-table ..." of every run.
std::map<std::string, std::string> Shape(const std::string& path) {
  ResultsDb db(path, kMergeVersion);
  std::map<std::string, std::string> shape;
  SqliteStatement runs(db.Connection(),
                       "SELECT run_id, sweep, coalesce(run_key, '<ad-hoc ' || scenario || '>'), "
                       "status FROM runs");
  while (runs.Step()) {
    std::string line = runs.Text(3);
    for (const std::string& t : ChildTables())
      line += " " + t + "=" +
              std::to_string(CountMerged(db.Connection(),
                                         "SELECT count(*) FROM \"" + t +
                                             "\" WHERE run_id = " + std::to_string(runs.Int64(0))));
    shape[runs.Text(1) + "|" + runs.Text(2)] += line;
  }
  return shape;
}

std::string FileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ResultsMerge, CopiesEveryRunWithItsRowsOnceAndAgainAddsNothing) {
  TempPath a(".a.db"), b(".b.db"), out(".out.db");
  {
    ResultsDb db(a.str(), kMergeVersion);
    db.WriteRun(Record("fig2", 1), "s", "k1");
    db.WriteRun(Record("fig2", 2), "s", "k2");
    db.WriteRun(Record("adhoc", 7), "", "");
  }
  {
    ResultsDb db(b.str(), kMergeVersion);
    // k2 again, from another execution: other wall time and start, same results.
    db.WriteRun(Record("fig2", 2, 0, 9.25), "s", "k2");
    db.WriteRun(Record("fig2", 3), "s", "k3");
    db.WriteRun(Record("fig2", 1), "other-sweep", "k1");  // another sweep: another run
    db.WriteRun(Record("adhoc", 7), "", "");              // the same ad-hoc run
    db.WriteRun(Record("adhoc", 7, 5), "", "");           // a different one
  }
  const MergeSummary s = MergeDatabases(out.str(), {a.str(), b.str()}, kMergeVersion);
  EXPECT_TRUE(s.created);
  EXPECT_EQ(s.inputs, 2u);
  EXPECT_EQ(s.runs_read, 8u);
  EXPECT_EQ(s.added, 6u);
  EXPECT_EQ(s.identical, 2u);
  EXPECT_EQ(s.replaced + s.not_taken, 0u);
  EXPECT_FALSE(std::filesystem::exists(out.str() + ".partial"));

  ResultsDb db(out.str(), kMergeVersion);
  EXPECT_EQ(CountMerged(db.Connection(), "SELECT count(*) FROM runs"), 6);
  // Every run reads back as it was written, every table included; k2 is
  // the first input's (wall time 1.5).
  EXPECT_TRUE(SameRecord(db.ReadRun(*db.FindRun("s", "k1")), Record("fig2", 1)));
  EXPECT_TRUE(SameRecord(db.ReadRun(*db.FindRun("s", "k2")), Record("fig2", 2)));
  EXPECT_TRUE(SameRecord(db.ReadRun(*db.FindRun("s", "k3")), Record("fig2", 3)));
  EXPECT_TRUE(SameRecord(db.ReadRun(*db.FindRun("other-sweep", "k1")), Record("fig2", 1)));
  EXPECT_EQ(CountMerged(db.Connection(), "SELECT count(*) FROM runs WHERE run_key IS NULL"), 2);
  EXPECT_EQ(CountMerged(db.Connection(), "SELECT count(*) FROM pragma_foreign_key_check"), 0);
  // Every child table of the schema got rows (the records fill each one the
  // schema had when this test was written).
  for (const std::string& t : ChildTables()) {
    const int64_t rows = CountMerged(db.Connection(), "SELECT count(*) FROM \"" + t + "\"");
    const int64_t want =
        CountMerged(db.Connection(), "SELECT count(*) FROM runs") *
        CountMerged(db.Connection(), "SELECT count(*) FROM \"" + t +
                                         "\" WHERE run_id = (SELECT min(run_id) FROM "
                                         "runs)");
    EXPECT_EQ(rows, want) << t;
  }

  const auto before = Shape(out.str());
  const MergeSummary again = MergeDatabases(out.str(), {a.str(), b.str()}, kMergeVersion);
  EXPECT_FALSE(again.created);
  EXPECT_EQ(again.added, 0u);
  EXPECT_EQ(again.identical, 8u);
  EXPECT_EQ(Shape(out.str()), before);
}

TEST(ResultsMerge, OkReplacesFailedAndFailedNeverReplaces) {
  TempPath a(".a.db"), b(".b.db"), out(".out.db");
  {
    ResultsDb db(out.str(), kMergeVersion);
    db.WriteRun(Failed("fig2", 1), "s", "k1");
    db.WriteRun(Record("fig2", 2), "s", "k2");
  }
  {
    ResultsDb db(a.str(), kMergeVersion);
    db.WriteRun(Record("fig2", 1), "s", "k1");
    db.WriteRun(Failed("fig2", 2), "s", "k2");
    db.WriteRun(Failed("fig2", 3), "s", "k3");
  }
  const MergeSummary s = MergeDatabases(out.str(), {a.str()}, kMergeVersion);
  EXPECT_EQ(s.replaced, 1u);
  EXPECT_EQ(s.not_taken, 1u);
  EXPECT_EQ(s.added, 1u);  // a failed run under a new key is copied (resume skips it)
  ResultsDb db(out.str(), kMergeVersion);
  EXPECT_EQ(db.CompletedKeys("s"), (std::set<std::string>{"k1", "k2"}));
  EXPECT_EQ(db.FailedKeys("s"), (std::set<std::string>{"k3"}));
  EXPECT_TRUE(SameRecord(db.ReadRun(*db.FindRun("s", "k1")), Record("fig2", 1)));
  // The replaced failed run's rows went with it (ON DELETE CASCADE).
  EXPECT_EQ(CountMerged(db.Connection(), "SELECT count(*) FROM pragma_foreign_key_check"), 0);
  EXPECT_EQ(CountMerged(db.Connection(), "SELECT count(*) FROM runs"), 3);
}

// The second input conflicts after the first was merged: the whole merge is
// undone, OUT is byte for byte what it was.
TEST(ResultsMerge, DifferentCompletedRunsAreAnErrorAndOutStaysAsItWas) {
  TempPath a(".a.db"), b(".b.db"), out(".out.db");
  {
    ResultsDb db(out.str(), kMergeVersion);
    db.WriteRun(Record("fig2", 1), "s", "k1");
  }
  {
    ResultsDb db(a.str(), kMergeVersion);
    db.WriteRun(Record("fig2", 5), "s", "k5");
  }
  {
    ResultsDb db(b.str(), kMergeVersion);
    db.WriteRun(Record("fig2", 1, 3), "s", "k1");  // same key, other flow results
  }
  const std::string bytes = FileBytes(out.str());
  try {
    MergeDatabases(out.str(), {a.str(), b.str()}, kMergeVersion);
    FAIL() << "no MergeError";
  } catch (const MergeError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(b.str()), std::string::npos) << what;
    EXPECT_NE(what.find("run_key 'k1'"), std::string::npos) << what;
    EXPECT_NE(what.find("table 'flows'"), std::string::npos) << what;
  }
  EXPECT_EQ(FileBytes(out.str()), bytes);
  ResultsDb db(out.str(), kMergeVersion);
  EXPECT_FALSE(db.FindRun("s", "k5").has_value());

  // A new OUT is not left behind either.
  TempPath fresh(".fresh.db");
  EXPECT_THROW(MergeDatabases(fresh.str(), {a.str(), b.str(), out.str()}, kMergeVersion),
               MergeError);
  EXPECT_FALSE(std::filesystem::exists(fresh.str()));
  EXPECT_FALSE(std::filesystem::exists(fresh.str() + ".partial"));
}

TEST(ResultsMerge, OlderSchemaIsMigratedWithoutWritingTheInput) {
  TempPath old(".v1.db"), out(".out.db");
  {
    ResultsDb db(old.str(), kMergeVersion);
    RunRecord r = Record("fig2", 1);
    r.faults.clear();
    db.WriteRun(r, "s", "k1");
    // What a version-1 file is: the same minus the faults table and the
    // version-3 tables (each table MigrationSql(1) and (2) create).
    ASSERT_EQ(std::string(MigrationSql(1)).find("CREATE TABLE faults"), 1u);
    for (int from : {1, 2}) {
      const std::string ddl = MigrationSql(from);
      for (size_t at = ddl.find("CREATE TABLE "); at != std::string::npos;
           at = ddl.find("CREATE TABLE ", at + 1)) {
        const size_t name = at + std::string("CREATE TABLE ").size();
        db.Connection().Exec("DROP TABLE " + ddl.substr(name, ddl.find(' ', name) - name));
      }
    }
    db.Connection().Exec(
        "UPDATE meta SET value = '1' WHERE key = 'schema_version'; "
        "PRAGMA user_version = 1; PRAGMA journal_mode = DELETE");
  }
  const std::string bytes = FileBytes(old.str());
  const MergeSummary s = MergeDatabases(out.str(), {old.str()}, kMergeVersion);
  EXPECT_EQ(s.added, 1u);
  EXPECT_EQ(FileBytes(old.str()), bytes);
  {
    SqliteConnection raw(old.str(), SqliteConnection::Mode::kReadOnly);
    SqliteStatement v(raw, "PRAGMA user_version");
    ASSERT_TRUE(v.Step());
    EXPECT_EQ(v.Int64(0), 1);
  }
  ResultsDb db(out.str(), kMergeVersion);
  EXPECT_EQ(db.SchemaVersion(), kSchemaVersion);
  RunRecord want = Record("fig2", 1);
  want.faults.clear();
  EXPECT_TRUE(SameRecord(db.ReadRun(*db.FindRun("s", "k1")), want));
}

std::string MergeMessage(const std::string& out, const std::vector<std::string>& inputs) {
  try {
    MergeDatabases(out, inputs, kMergeVersion);
  } catch (const MergeError& e) {
    return e.what();
  }
  return "(no MergeError)";
}

TEST(ResultsMerge, RefusesWhatIsNotAResultsDatabaseOfAKnownSchema) {
  TempPath good(".good.db"), newer(".newer.db"), altered(".altered.db"), text(".txt"),
      out(".out.db");
  {
    ResultsDb db(good.str(), kMergeVersion);
    db.WriteRun(Record("fig2", 1), "s", "k1");
  }
  {
    ResultsDb db(newer.str(), kMergeVersion);
    db.Connection().Exec(
        "UPDATE meta SET value = '99' WHERE key = 'schema_version'; "
        "PRAGMA user_version = 99");
  }
  {
    ResultsDb db(altered.str(), kMergeVersion);
    db.Connection().Exec("ALTER TABLE flows ADD COLUMN colour TEXT");
  }
  std::ofstream(text.str()) << "not a database\n";

  EXPECT_NE(MergeMessage(out.str(), {good.str(), newer.str()}).find("written by a newer swarmnet"),
            std::string::npos);
  EXPECT_NE(MergeMessage(out.str(), {altered.str()}).find("extra column 'colour'"),
            std::string::npos);
  EXPECT_NE(MergeMessage(out.str(), {text.str()}).find(text.str()), std::string::npos);
  EXPECT_NE(MergeMessage(out.str(), {good.str() + ".missing"}).find("no such file"),
            std::string::npos);
  EXPECT_NE(MergeMessage(out.str(), {}).find("no input"), std::string::npos);
  // None of these wrote anything.
  EXPECT_FALSE(std::filesystem::exists(out.str()));
  // OUT may not be one of the inputs.
  EXPECT_NE(MergeMessage(good.str(), {good.str()}).find("is the output database too"),
            std::string::npos);
}

}  // namespace
}  // namespace swarmnet::results
