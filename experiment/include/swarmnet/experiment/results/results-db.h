// The results database: one SQLite file per study, holding every run of every
// sweep written into it (schema in results-schema.cc, documented in
// docs/RESULTS.md). One process owns a ResultsDb; sweep workers send it
// records instead of opening the file themselves.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "swarmnet/experiment/detail/sqlite-connection.h"
#include "swarmnet/experiment/results/run-record.h"

namespace swarmnet::results {

// The file named as the database cannot be used: it cannot be opened or
// created, is not an SQLite file, is not a swarmnet results database, or has
// a schema version this build does not know. An input error (the command
// line exits 2 on it), unlike a failure while writing.
class ResultsDbOpenError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ResultsDb {
 public:
  // Opens or creates `path`. A new database gets the current schema and
  // meta(schema_version, swarmnet_version = `swarmnet_version`). Throws
  // ResultsDbOpenError (naming the file) if the file cannot be used.
  ResultsDb(std::string path, std::string_view swarmnet_version);
  // Not copied or moved: the kept statements refer to this connection.
  ResultsDb(const ResultsDb&) = delete;
  ResultsDb& operator=(const ResultsDb&) = delete;

  const std::string& Path() const { return db_.Path(); }
  int SchemaVersion();

  // Writes the run and all its rows in one transaction and returns its
  // run_id: on any error (constraint, I/O, kill -9) nothing of the run is
  // stored. A failed run already stored under (sweep, run_key) is replaced
  // (that is --retry-failed); a completed one is an error. An empty
  // run_key stores NULL: a run outside any resumable sweep.
  int64_t WriteRun(const RunRecord& record, std::string_view sweep, std::string_view run_key);

  // True if (sweep, run_key) is stored with status 'ok'.
  bool HasCompletedRun(std::string_view sweep, std::string_view run_key);
  // The run_keys of a sweep with status 'ok' / 'failed'.
  std::set<std::string> CompletedKeys(std::string_view sweep);
  std::set<std::string> FailedKeys(std::string_view sweep);

  std::optional<int64_t> FindRun(std::string_view sweep, std::string_view run_key);
  std::vector<int64_t> RunIds(std::string_view sweep);
  // The stored run with all its rows, child rows in insertion order. Throws
  // if there is no such run.
  RunRecord ReadRun(int64_t run_id);

  // For queries the class does not wrap (tests, reports).
  SqliteConnection& Connection() { return db_; }

 private:
  void Initialise(std::string_view swarmnet_version);
  std::set<std::string> KeysWithStatus(std::string_view sweep, std::string_view status);
  // The statement for `sql`, prepared on first use and kept for the
  // connection's life (WriteRun's inserts: preparing them per run was a
  // tenth of a sweep coordinator's CPU), reset and unbound.
  SqliteStatement& Statement(std::string_view sql);

  SqliteConnection db_;
  // After db_: finalized before the connection closes.
  std::map<std::string, std::unique_ptr<SqliteStatement>, std::less<>> statements_;
};

}  // namespace swarmnet::results
