// Runs specs in a pool of long-lived forked worker processes, at most `jobs`
// of them, forked once each when the sweep starts (after the specs are
// built), never per run. The coordinator (the calling process) hands each
// worker a spec index over a socket; the worker runs it (GuardedRun, so a
// fresh Simulation per run), sends the encoded record back and waits for the
// next index; the coordinator reads every socket while the workers run
// (poll), so a large record never blocks a worker on a full buffer, and
// gives a worker its next index as soon as its record is whole, before
// decoding and writing that record. A worker that dies without a whole
// record (a signal, abort(), exit(1)) costs the run it was given, which
// becomes a failed record, and is replaced by a new fork. Separate
// processes because a crash in the simulator (a failed assertion, a
// segfault, an OOM kill) must cost one run, not the sweep, and because the
// coordinator stays the only process that writes the database (SQLite
// connections must not cross fork; workers never touch it and leave with
// _exit, so no parent destructor runs twice).
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "swarmnet/experiment/results/run-record.h"
#include "swarmnet/experiment/sweep/guarded-run.h"

namespace swarmnet::sweep {

// Called in the parent for each finished spec, in completion order, with the
// spec's index into `specs`. If it throws, the remaining children are
// killed (SIGKILL) and reaped and the exception propagates.
using ResultFn = std::function<void(size_t index, results::RunRecord record)>;

// How a record travels from a worker to the coordinator. decode throws
// (std::exception) on bytes it cannot read; the run is then recorded as
// failed ("worker sent a bad record: ...").
struct RecordCodec {
  std::function<std::string(const results::RunRecord&)> encode;
  std::function<results::RunRecord(std::string_view)> decode;
};
// EncodeRunRecord / DecodeRunRecord (the default: a tenth of JSON's decoding
// time in the coordinator, docs/PERFORMANCE.md) and ToJson /
// RunRecordFromJson.
RecordCodec BinaryRecordCodec();
RecordCodec JsonRecordCodec();

void RunInWorkerProcesses(const std::vector<results::RunSpec>& specs,
                          const std::vector<size_t>& indices, int jobs, const RunFn& run_fn,
                          const std::string& swarmnet_version, const ResultFn& on_result,
                          const RecordCodec& codec = BinaryRecordCodec());

// Why a worker produced no record, from its waitpid status: "worker died:
// signal 6 (Aborted)" or "worker exited with status 3 without a record".
std::string DescribeWorkerDeath(int wait_status);

}  // namespace swarmnet::sweep
