#include "swarmnet/experiment/results/results-merge.h"

#include <sqlite3.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>

#include "results/results-schema.h"
#include "swarmnet/experiment/detail/sqlite-connection.h"
#include "swarmnet/experiment/results/results-db.h"

namespace swarmnet::results {
namespace {

// Columns of `runs` that say how and when a run was executed, not what it
// produced: two executions of the same run (same key) differ in them and
// are still the same run.
const std::set<std::string>& ExecutionColumns() {
  static const std::set<std::string> columns = {"run_id", "wall_time_s", "started_at",
                                                "swarmnet_version"};
  return columns;
}

std::string Quoted(const std::string& identifier) {
  std::string out = "\"";
  for (const char c : identifier) {
    out += c;
    if (c == '"') out += '"';
  }
  return out + '"';
}

std::string ColumnList(const std::vector<std::string>& columns) {
  std::string out;
  for (const std::string& c : columns) out += (out.empty() ? "" : ", ") + Quoted(c);
  return out;
}

struct Column {
  std::string name, type;
  bool not_null = false;
  int pk = 0;
  bool operator==(const Column&) const = default;
};

// Every table (but SQLite's own) with its columns in order.
using Layout = std::map<std::string, std::vector<Column>>;

Layout ReadLayout(SqliteConnection& db) {
  Layout layout;
  std::vector<std::string> names;
  {
    SqliteStatement q(db,
                      "SELECT name FROM sqlite_schema WHERE type = 'table' AND name NOT LIKE "
                      "'sqlite\\_%' ESCAPE '\\' ORDER BY name");
    while (q.Step()) names.push_back(q.Text(0));
  }
  for (const std::string& name : names) {
    SqliteStatement info(db, "PRAGMA table_info(" + Quoted(name) + ")");
    std::vector<Column>& columns = layout[name];
    while (info.Step())
      columns.push_back(
          {info.Text(1), info.Text(2), info.Int64(3) != 0, static_cast<int>(info.Int64(5))});
  }
  return layout;
}

// The first difference between a database's tables and the schema's, or "".
std::string LayoutDifference(const Layout& have, const Layout& want) {
  for (const auto& [table, columns] : want) {
    const auto it = have.find(table);
    if (it == have.end()) return "table '" + table + "' is missing";
    if (it->second != columns) {
      for (size_t i = 0; i < columns.size(); ++i) {
        if (i >= it->second.size())
          return "table '" + table + "' lacks column '" + columns[i].name + "'";
        if (!(it->second[i] == columns[i]))
          return "table '" + table + "' column " + std::to_string(i + 1) + " is '" +
                 it->second[i].name + " " + it->second[i].type + "', the schema has '" +
                 columns[i].name + " " + columns[i].type + "'" +
                 (it->second[i].name == columns[i].name ? " (constraints differ)" : "");
      }
      return "table '" + table + "' has an extra column '" + it->second[columns.size()].name + "'";
    }
  }
  for (const auto& [table, columns] : have)
    if (want.count(table) == 0) return "table '" + table + "' is not in the schema";
  return "";
}

int UserVersion(SqliteConnection& db) {
  SqliteStatement q(db, "PRAGMA user_version");
  if (!q.Step()) db.Fail("cannot read user_version");
  return static_cast<int>(q.Int64(0));
}

// The tables to merge, derived from the schema.
struct Plan {
  Layout layout;
  std::vector<std::string> run_columns;      // runs without run_id
  std::vector<std::string> content_columns;  // runs without the execution columns
  // child table -> its columns without run_id
  std::vector<std::pair<std::string, std::vector<std::string>>> children;
};

Plan MakePlan() {
  SqliteConnection reference(":memory:");
  reference.Exec(SchemaSql());
  Plan plan;
  plan.layout = ReadLayout(reference);
  for (const auto& [table, columns] : plan.layout) {
    bool has_run_id = false;
    std::vector<std::string> others;
    for (const Column& c : columns) {
      if (c.name == "run_id")
        has_run_id = true;
      else
        others.push_back(c.name);
    }
    if (table == "runs") {
      for (const Column& c : columns) {
        if (c.name != "run_id") plan.run_columns.push_back(c.name);
        if (ExecutionColumns().count(c.name) == 0) plan.content_columns.push_back(c.name);
      }
    } else if (has_run_id) {
      plan.children.emplace_back(table, std::move(others));
    } else if (table != "meta") {
      // A table that belongs to no run: merge would not know whose it is.
      throw std::logic_error("swarmnet merge: schema table '" + table +
                             "' has no run_id column; teach results-merge.cc how to merge it");
    }
  }
  return plan;
}

// One input, opened read-only and checked; older schemas are copied into
// memory and migrated there, so the file itself is never written.
struct Input {
  std::string path;
  std::unique_ptr<SqliteConnection> db;
  int version = 0;
};

Input OpenInput(const std::string& path, const Plan& plan) {
  Input in{path, nullptr, 0};
  try {
    if (std::filesystem::is_directory(path)) throw MergeError(path + ": is a directory");
    if (!std::filesystem::exists(path)) throw MergeError(path + ": no such file");
    in.db = std::make_unique<SqliteConnection>(path, SqliteConnection::Mode::kReadOnly);
    sqlite3_busy_timeout(in.db->Handle(), 10000);
    // One read transaction: the input is read as one snapshot even if a
    // sweep is still writing it.
    in.db->Exec("BEGIN");
    in.version = UserVersion(*in.db);
    if (in.version == 0)
      throw MergeError(path + ": not a swarmnet results database (no schema version)");
    if (in.version > kSchemaVersion)
      throw MergeError(path + ": results schema version " + std::to_string(in.version) +
                       " was written by a newer swarmnet; this build merges versions 1.." +
                       std::to_string(kSchemaVersion));
    if (in.version < 1)
      throw MergeError(path + ": unknown results schema version " + std::to_string(in.version));
    {
      SqliteStatement meta(*in.db, "SELECT value FROM meta WHERE key = 'schema_version'");
      if (!meta.Step() || meta.Text(0) != std::to_string(in.version))
        throw MergeError(path + ": meta.schema_version disagrees with user_version " +
                         std::to_string(in.version) + "; the file was altered");
    }
    if (in.version < kSchemaVersion) {
      auto memory = std::make_unique<SqliteConnection>(":memory:");
      sqlite3_backup* backup =
          sqlite3_backup_init(memory->Handle(), "main", in.db->Handle(), "main");
      if (backup == nullptr) memory->Fail("cannot copy " + path + " into memory");
      const int rc = sqlite3_backup_step(backup, -1);
      sqlite3_backup_finish(backup);
      if (rc != SQLITE_DONE) memory->Fail("cannot copy " + path + " into memory");
      for (int v = in.version; v < kSchemaVersion; ++v) memory->Exec(MigrationSql(v));
      memory->Exec("BEGIN");
      in.db = std::move(memory);
    }
    const std::string difference = LayoutDifference(ReadLayout(*in.db), plan.layout);
    if (!difference.empty())
      throw MergeError(path + ": not the results schema of version " + std::to_string(in.version) +
                       ": " + difference);
  } catch (const MergeError&) {
    throw;
  } catch (const std::runtime_error& e) {
    // SQLite's own complaint ("file is not a database", ...) names the file.
    throw MergeError(e.what());
  }
  return in;
}

// A canonical text of a run's rows in `table` (sorted, so row order does
// not matter), with numbers exact (a REAL as its bit pattern).
std::string TableContent(SqliteConnection& db, const std::string& table,
                         const std::vector<std::string>& columns, int64_t run_id) {
  std::string order;
  for (size_t i = 1; i <= columns.size(); ++i) order += (i > 1 ? ", " : "") + std::to_string(i);
  SqliteStatement q(db, "SELECT " + ColumnList(columns) + " FROM " + Quoted(table) +
                            " WHERE run_id = ?1 ORDER BY " + order);
  q.Bind(1, run_id);
  std::string out;
  while (q.Step()) {
    for (int c = 0; c < q.ColumnCount(); ++c) {
      switch (q.Type(c)) {
        case SQLITE_NULL:
          out += "N;";
          break;
        case SQLITE_INTEGER:
          out += "I" + std::to_string(q.Int64(c)) + ";";
          break;
        case SQLITE_FLOAT: {
          const double v = q.Real(c);
          uint64_t bits = 0;
          std::memcpy(&bits, &v, sizeof bits);
          out += "R" + std::to_string(bits) + ";";
          break;
        }
        default: {  // TEXT or BLOB: length-prefixed bytes
          const std::string text = q.Text(c);
          out += (q.Type(c) == SQLITE_TEXT ? "T" : "B") + std::to_string(text.size()) + ":" + text +
                 ";";
        }
      }
    }
    out += '\n';
  }
  return out;
}

// The first table in which two runs differ (content columns of runs, then
// every child table), or "" when they are the same run.
std::string RunDifference(const Plan& plan, SqliteConnection& a, int64_t a_id, SqliteConnection& b,
                          int64_t b_id) {
  if (TableContent(a, "runs", plan.content_columns, a_id) !=
      TableContent(b, "runs", plan.content_columns, b_id))
    return "runs";
  for (const auto& [table, columns] : plan.children)
    if (TableContent(a, table, columns, a_id) != TableContent(b, table, columns, b_id))
      return table;
  return "";
}

class Merger {
 public:
  Merger(const Plan& plan, ResultsDb& out, std::string out_name)
      : plan_(plan), out_(out.Connection()), out_name_(std::move(out_name)) {}

  void Merge(Input& in, MergeSummary& summary) {
    SqliteStatement runs(*in.db,
                         "SELECT run_id, sweep, run_key, status, scenario, seed, run FROM runs "
                         "ORDER BY run_id");
    while (runs.Step()) {
      ++summary.runs_read;
      const int64_t id = runs.Int64(0);
      const std::string sweep = runs.Text(1);
      const bool keyed = !runs.IsNull(2);
      const std::string key = runs.Text(2);
      const bool ok = runs.Text(3) == "ok";
      if (!keyed) {
        MergeAdHoc(in, id, sweep, runs.Text(4), runs.Int64(5), runs.Int64(6), summary);
        continue;
      }
      SqliteStatement find(out_,
                           "SELECT run_id, status FROM runs WHERE sweep = ?1 AND run_key = ?2");
      find.Bind(1, std::string_view(sweep)).Bind(2, std::string_view(key));
      if (!find.Step()) {
        Copy(in, id);
        ++summary.added;
        continue;
      }
      const int64_t existing = find.Int64(0);
      const bool existing_ok = find.Text(1) == "ok";
      if (!ok) {
        ++summary.not_taken;  // a failed run never replaces what OUT has
      } else if (!existing_ok) {
        SqliteStatement drop(out_, "DELETE FROM runs WHERE run_id = ?1");
        drop.Bind(1, existing).Run();
        Copy(in, id);
        ++summary.replaced;
      } else {
        const std::string table = RunDifference(plan_, *in.db, id, out_, existing);
        if (!table.empty())
          throw MergeError(in.path + ": run_id " + std::to_string(id) + " (sweep '" + sweep +
                           "', run_key '" + key + "') is also in " + Origin(existing) +
                           " as a completed run with different results (table '" + table +
                           "'); merge the two files separately, or remove one of the runs");
        ++summary.identical;
      }
    }
  }

 private:
  // An ad-hoc run (swarmnet run, run_key NULL) has no key: it is the same
  // run as one already in OUT only if everything it produced is the same.
  void MergeAdHoc(Input& in, int64_t id, const std::string& sweep, const std::string& scenario,
                  int64_t seed, int64_t run, MergeSummary& summary) {
    SqliteStatement candidates(out_,
                               "SELECT run_id FROM runs WHERE sweep = ?1 AND run_key IS NULL AND "
                               "scenario = ?2 AND seed = ?3 AND run = ?4");
    candidates.Bind(1, std::string_view(sweep))
        .Bind(2, std::string_view(scenario))
        .Bind(3, seed)
        .Bind(4, run);
    while (candidates.Step()) {
      if (RunDifference(plan_, *in.db, id, out_, candidates.Int64(0)).empty()) {
        ++summary.identical;
        return;
      }
    }
    Copy(in, id);
    ++summary.added;
  }

  void Copy(Input& in, int64_t id) {
    const std::string runs_columns = ColumnList(plan_.run_columns);
    SqliteStatement read(*in.db, "SELECT " + runs_columns + " FROM runs WHERE run_id = ?1");
    read.Bind(1, id);
    if (!read.Step()) in.db->Fail("run_id " + std::to_string(id) + " vanished");
    std::string placeholders;
    for (size_t i = 1; i <= plan_.run_columns.size(); ++i)
      placeholders += (i > 1 ? ", ?" : "?") + std::to_string(i);
    SqliteStatement write(out_,
                          "INSERT INTO runs (" + runs_columns + ") VALUES (" + placeholders + ")");
    for (int c = 0; c < read.ColumnCount(); ++c) write.BindColumn(c + 1, read, c);
    write.Run();
    const int64_t new_id = sqlite3_last_insert_rowid(out_.Handle());
    origin_[new_id] = in.path;

    for (const auto& [table, columns] : plan_.children) {
      const std::string list = ColumnList(columns);
      // rowid order: the order the run reported its rows in, kept in OUT.
      SqliteStatement rows(*in.db, "SELECT " + list + " FROM " + Quoted(table) +
                                       " WHERE run_id = ?1 ORDER BY rowid");
      rows.Bind(1, id);
      std::string marks = "?1";
      for (size_t i = 2; i <= columns.size() + 1; ++i) marks += ", ?" + std::to_string(i);
      SqliteStatement insert(out_, "INSERT INTO " + Quoted(table) + " (run_id" +
                                       (columns.empty() ? "" : ", " + list) + ") VALUES (" + marks +
                                       ")");
      while (rows.Step()) {
        insert.Bind(1, new_id);
        for (int c = 0; c < rows.ColumnCount(); ++c) insert.BindColumn(c + 2, rows, c);
        insert.Run();
      }
    }
  }

  std::string Origin(int64_t out_id) const {
    const auto it = origin_.find(out_id);
    return it != origin_.end() ? it->second + " (merged into " + out_name_ + " just before)"
                               : out_name_;
  }

  const Plan& plan_;
  SqliteConnection& out_;
  std::string out_name_;
  std::map<int64_t, std::string> origin_;  // run_ids this merge added -> input
};

void RemoveDatabaseFiles(const std::string& path) {
  std::error_code ec;
  for (const char* ext : {"", "-wal", "-shm", "-journal"}) std::filesystem::remove(path + ext, ec);
}

}  // namespace

MergeSummary MergeDatabases(const std::string& out, const std::vector<std::string>& inputs,
                            std::string_view swarmnet_version) {
  if (inputs.empty()) throw MergeError("no input databases");
  const Plan plan = MakePlan();
  MergeSummary summary;
  summary.inputs = inputs.size();

  std::error_code ec;
  summary.created = !std::filesystem::exists(out, ec);
  for (const std::string& path : inputs) {
    if (!summary.created && std::filesystem::equivalent(out, path, ec))
      throw MergeError(path + ": is the output database too; name a new or another file as OUT");
  }
  // Every input is opened and checked before OUT is touched.
  std::vector<Input> opened;
  opened.reserve(inputs.size());
  for (const std::string& path : inputs) opened.push_back(OpenInput(path, plan));

  // A new OUT is written as OUT.partial and renamed when complete, so a
  // killed merge never leaves a half-made OUT (a stale .partial from an
  // earlier kill is overwritten).
  const std::string target = summary.created ? out + ".partial" : out;
  if (summary.created) RemoveDatabaseFiles(target);
  {
    std::optional<ResultsDb> db;
    try {
      db.emplace(target, swarmnet_version);
    } catch (const ResultsDbOpenError& e) {
      throw MergeError(e.what());
    }
    const std::string difference = LayoutDifference(ReadLayout(db->Connection()), plan.layout);
    if (!difference.empty())
      throw MergeError(out + ": not the results schema of version " +
                       std::to_string(kSchemaVersion) + ": " + difference);
    try {
      SqliteTransaction tx(db->Connection());
      Merger merger(plan, *db, out);
      for (Input& in : opened) merger.Merge(in, summary);
      tx.Commit();
    } catch (...) {
      // The transaction has rolled back; a new OUT is not left behind.
      if (summary.created) {
        db.reset();
        RemoveDatabaseFiles(target);
      }
      throw;
    }
  }
  if (summary.created) {
    // The connection is closed: its WAL has been checkpointed into the file.
    std::filesystem::rename(target, out, ec);
    if (ec)
      throw std::runtime_error("cannot rename " + target + " to " + out + ": " + ec.message());
  }
  return summary;
}

}  // namespace swarmnet::results
