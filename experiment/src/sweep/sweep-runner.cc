#include "swarmnet/experiment/sweep/sweep-runner.h"

#include <set>
#include <utility>

namespace swarmnet::sweep {

SweepRunner::SweepRunner(results::ResultsDb& db, SweepOptions options)
    : db_(db), options_(std::move(options)) {}

std::vector<size_t> SweepRunner::Pending(const std::vector<results::RunSpec>& specs) {
  std::set<std::string> done = db_.CompletedKeys(options_.sweep);
  if (!options_.retry_failed) done.merge(db_.FailedKeys(options_.sweep));
  std::set<std::string> seen;
  std::vector<size_t> pending;
  for (size_t i = 0; i < specs.size(); ++i) {
    std::string key = specs[i].Key();
    if (done.count(key) == 0 && seen.insert(std::move(key)).second) pending.push_back(i);
  }
  return pending;
}

SweepSummary SweepRunner::RunWith(const std::vector<results::RunSpec>& specs,
                                  const Executor& executor, int workers) {
  std::set<std::string> distinct;
  for (const results::RunSpec& s : specs) distinct.insert(s.Key());
  const std::vector<size_t> pending = Pending(specs);

  SweepSummary summary;
  summary.total = distinct.size();
  summary.skipped = summary.total - pending.size();
  ProgressTracker tracker(pending.size(), summary.skipped, workers);
  if (options_.progress) options_.progress(tracker.Start());

  executor(specs, pending, [&](size_t index, results::RunRecord record) {
    const results::RunSpec& spec = specs[index];
    if (record.swarmnet_version.empty()) record.swarmnet_version = options_.swarmnet_version;
    db_.WriteRun(record, options_.sweep, spec.Key());
    ++summary.ran;
    if (record.status != "ok") ++summary.failed;
    if (options_.progress) options_.progress(tracker.Finished(spec, record));
  });
  return summary;
}

SweepSummary SweepRunner::Run(const std::vector<results::RunSpec>& specs, const RunFn& run_fn) {
  const int jobs = options_.jobs;
  const std::string version = options_.swarmnet_version;
  return RunWith(
      specs,
      [&](const std::vector<results::RunSpec>& all, const std::vector<size_t>& pending,
          const ResultFn& on_result) {
        RunInWorkerProcesses(all, pending, jobs, run_fn, version, on_result);
      },
      jobs);
}

SweepSummary SweepRunner::RunInProcess(const std::vector<results::RunSpec>& specs,
                                       const RunFn& run_fn) {
  const std::string version = options_.swarmnet_version;
  return RunWith(
      specs,
      [&](const std::vector<results::RunSpec>& all, const std::vector<size_t>& pending,
          const ResultFn& on_result) {
        for (const size_t i : pending) on_result(i, GuardedRun(all[i], run_fn, version));
      },
      1);
}

}  // namespace swarmnet::sweep
