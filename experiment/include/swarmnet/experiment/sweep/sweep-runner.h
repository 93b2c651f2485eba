// Runs a sweep into a results database: skips what the database already
// holds (resume), executes the rest (a pool of forked worker processes by
// default, detail/worker-processes.h) and writes each record as it arrives,
// one transaction per run, so killing the sweep at any moment leaves only
// whole runs and re-running it finishes the rest without duplicates. Resume
// semantics are in docs/RESULTS.md.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "swarmnet/experiment/detail/worker-processes.h"
#include "swarmnet/experiment/results/results-db.h"
#include "swarmnet/experiment/results/run-record.h"
#include "swarmnet/experiment/sweep/guarded-run.h"
#include "swarmnet/experiment/sweep/sweep-progress.h"

namespace swarmnet::sweep {

struct SweepOptions {
  std::string sweep{};  // the runs.sweep value (SweepSpec::name)
  int jobs = 1;         // worker processes
  // Failed runs are recorded and, like completed ones, skipped on resume;
  // with retry_failed they run again and replace their failed row.
  bool retry_failed = false;
  std::string swarmnet_version{};                        // for records that leave it empty
  std::function<void(const SweepProgress&)> progress{};  // optional
};

struct SweepSummary {
  size_t total = 0;    // specs given (distinct keys)
  size_t skipped = 0;  // already in the database
  size_t ran = 0;      // executed now
  size_t failed = 0;   // of those, failed
  // Where the time went (`swarmnet sweep --stats`, docs/PERFORMANCE.md):
  // wall time of the sweep, CPU time of this process (the coordinator:
  // handing runs to the workers, reading their records, decoding them,
  // writing the database) and of its reaped worker processes (the pool is
  // reaped before Run returns; 0 under MPI, where the workers are other
  // ranks), and the part of this process's CPU time spent in
  // ResultsDb::WriteRun.
  double wall_s = 0, self_cpu_s = 0, workers_cpu_s = 0, write_cpu_s = 0;
};

// How the pending specs get executed: calls on_result once per index, in
// any order. RunInWorkerProcesses is one; MPI mode supplies another.
using Executor = std::function<void(const std::vector<results::RunSpec>& specs,
                                    const std::vector<size_t>& pending, const ResultFn& on_result)>;

class SweepRunner {
 public:
  SweepRunner(results::ResultsDb& db, SweepOptions options);

  // Indices of the specs still to run, first occurrence of each key, in
  // the given order.
  std::vector<size_t> Pending(const std::vector<results::RunSpec>& specs);

  // A pool of options.jobs forked workers, forked once each.
  SweepSummary Run(const std::vector<results::RunSpec>& specs, const RunFn& run_fn);
  // In this process, one after another: no crash isolation (a segfault ends
  // the sweep), for debuggers and single-rank MPI.
  SweepSummary RunInProcess(const std::vector<results::RunSpec>& specs, const RunFn& run_fn);
  SweepSummary RunWith(const std::vector<results::RunSpec>& specs, const Executor& executor,
                       int workers);

  const SweepOptions& Options() const { return options_; }

 private:
  results::ResultsDb& db_;
  SweepOptions options_;
};

}  // namespace swarmnet::sweep
