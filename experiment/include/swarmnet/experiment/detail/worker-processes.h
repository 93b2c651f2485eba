// Runs specs in forked worker processes, at most `jobs` at a time. Each child
// runs one spec (GuardedRun), writes ToJson(record) to its pipe and exits; the
// parent reads every pipe while the children run (poll), so a large record
// never blocks a child on a full pipe, and reaps each child (waitpid). A child
// that dies without a whole record (a signal, abort(), exit(1)) becomes a
// failed record. Separate processes because a crash in the simulator (a
// failed assertion, a segfault, an OOM kill) must cost one run, not the
// sweep, and because the parent stays the only process that writes the
// database (SQLite connections must not cross fork; children never touch
// it and leave with _exit, so no parent destructor runs twice).
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "swarmnet/experiment/results/run-record.h"
#include "swarmnet/experiment/sweep/guarded-run.h"

namespace swarmnet::sweep {

// Called in the parent for each finished spec, in completion order, with the
// spec's index into `specs`. If it throws, the remaining children are
// killed (SIGKILL) and reaped and the exception propagates.
using ResultFn = std::function<void(size_t index, results::RunRecord record)>;

void RunInWorkerProcesses(const std::vector<results::RunSpec>& specs,
                          const std::vector<size_t>& indices, int jobs, const RunFn& run_fn,
                          const std::string& swarmnet_version, const ResultFn& on_result);

// Why a child produced no record, from its waitpid status: "worker died:
// signal 6 (Aborted)" or "worker exited with status 3 without a record".
std::string DescribeWorkerDeath(int wait_status);

}  // namespace swarmnet::sweep
