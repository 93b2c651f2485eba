#include "swarmnet/experiment/sweep/guarded-run.h"

#include <chrono>
#include <exception>
#include <string>

namespace swarmnet::sweep {

results::RunRecord GuardedRun(const results::RunSpec& spec, const RunFn& run_fn,
                              std::string_view swarmnet_version) {
  const std::string started_at = results::UtcNowIso8601();
  const auto start = std::chrono::steady_clock::now();
  results::RunRecord record;
  try {
    record = run_fn(spec);
  } catch (const std::exception& e) {
    record = results::FailedRecord(spec, e.what());
  } catch (...) {
    record = results::FailedRecord(spec, "unknown exception (not derived from std::exception)");
  }
  const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - start;
  record.seed = spec.seed;
  record.run = spec.run;
  if (record.scenario.empty()) record.scenario = spec.scenario;
  if (record.params.empty()) record.params = spec.params;
  if (!(record.wall_time_s > 0)) record.wall_time_s = wall.count();
  if (record.started_at.empty() || record.status == "failed") record.started_at = started_at;
  if (record.swarmnet_version.empty()) record.swarmnet_version = std::string(swarmnet_version);
  return record;
}

}  // namespace swarmnet::sweep
