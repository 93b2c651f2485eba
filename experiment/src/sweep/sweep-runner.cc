#include "swarmnet/experiment/sweep/sweep-runner.h"

#include <sys/resource.h>

#include <chrono>
#include <ctime>
#include <set>
#include <utility>

namespace swarmnet::sweep {
namespace {

double CpuSeconds(int who) {
  rusage u{};
  getrusage(who, &u);
  auto seconds = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
  };
  return seconds(u.ru_utime) + seconds(u.ru_stime);
}

double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double Since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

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

  const auto t0 = std::chrono::steady_clock::now();
  const double self0 = CpuSeconds(RUSAGE_SELF), children0 = CpuSeconds(RUSAGE_CHILDREN);
  SweepSummary summary;
  summary.total = distinct.size();
  summary.skipped = summary.total - pending.size();
  ProgressTracker tracker(pending.size(), summary.skipped, workers);
  if (options_.progress) options_.progress(tracker.Start());

  executor(specs, pending, [&](size_t index, results::RunRecord record) {
    const results::RunSpec& spec = specs[index];
    if (record.swarmnet_version.empty()) record.swarmnet_version = options_.swarmnet_version;
    const double w0 = ThreadCpuSeconds();
    db_.WriteRun(record, options_.sweep, spec.Key());
    summary.write_cpu_s += ThreadCpuSeconds() - w0;
    ++summary.ran;
    if (record.status != "ok") ++summary.failed;
    if (options_.progress) options_.progress(tracker.Finished(spec, record));
  });
  summary.wall_s = Since(t0);
  summary.self_cpu_s = CpuSeconds(RUSAGE_SELF) - self0;
  summary.workers_cpu_s = CpuSeconds(RUSAGE_CHILDREN) - children0;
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
