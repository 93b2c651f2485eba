// Opening a results database that a read-only command (plot, replay) was
// given: one wording of its errors for both.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <system_error>

#include "command.h"
#include "swarmnet/experiment/results/results-db.h"
#include "swarmnet/experiment/version.h"

namespace swarmnet::cli {

// Opens `path` into `db`; UsageError (exit 2) when it is empty or not a
// results database of a schema this build reads. An empty file is refused
// before opening, which would create the schema in it.
inline void OpenResultsToRead(const std::string& path, std::optional<results::ResultsDb>& db) {
  if (std::error_code ec; std::filesystem::file_size(path, ec) == 0 && !ec) {
    throw UsageError(path + ": empty file, not a results database");
  }
  try {
    db.emplace(path, SwarmnetVersion());
  } catch (const results::ResultsDbOpenError& e) {
    throw UsageError(e.what());
  }
}

}  // namespace swarmnet::cli
