#ifdef SWARMNET_HAVE_MPI

#include "sweep/sweep-mpi.h"

#include <algorithm>
#include <climits>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <exception>
#include <stdexcept>
#include <string>

#include "swarmnet/experiment/results/results-db.h"

namespace swarmnet::sweep {
namespace {

// Worker -> 0: kReady (empty) once, then kResult (8-byte spec index +
// record JSON) after each run, which also asks for the next one.
// 0 -> worker: kWork (8-byte spec index) or kStop.
constexpr int kTagReady = 1;
constexpr int kTagResult = 2;
constexpr int kTagWork = 3;
constexpr int kTagStop = 4;

void Check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}

// Waits for a message without spinning. A blocking MPI_Probe busy-polls in
// Open MPI, so rank 0, which mostly waits, would hold a whole core that a
// worker needs (measured in docs/PERFORMANCE.md: with 2 ranks on 2 cores,
// rank 0 used as much CPU as the worker). Polls with MPI_Iprobe and sleeps
// between polls, 20 us doubling up to 1 ms: an answer that is ready at once
// costs almost nothing, a long wait one poll per millisecond, and a run
// (tens of milliseconds and more) is delayed by at most 1 ms.
void WaitFor(MPI_Comm comm, int source, int tag, MPI_Status* status) {
  long sleep_ns = 20'000;
  while (true) {
    int ready = 0;
    Check(MPI_Iprobe(source, tag, comm, &ready, status), "MPI_Iprobe");
    if (ready != 0) return;
    const timespec pause{0, sleep_ns};
    nanosleep(&pause, nullptr);
    sleep_ns = std::min(2 * sleep_ns, 1'000'000L);
  }
}

std::string Receive(MPI_Comm comm, int source, int tag, MPI_Status* status) {
  WaitFor(comm, source, tag, status);
  int count = 0;
  Check(MPI_Get_count(status, MPI_BYTE, &count), "MPI_Get_count");
  std::string buffer(static_cast<size_t>(count), '\0');
  Check(MPI_Recv(buffer.data(), count, MPI_BYTE, status->MPI_SOURCE, status->MPI_TAG, comm,
                 MPI_STATUS_IGNORE),
        "MPI_Recv");
  return buffer;
}

SweepSummary WorkerRank(MPI_Comm comm, const std::vector<results::RunSpec>& specs,
                        const RunFn& run_fn, const std::string& version) {
  SweepSummary mine;
  Check(MPI_Send(nullptr, 0, MPI_BYTE, 0, kTagReady, comm), "MPI_Send");
  while (true) {
    MPI_Status status;
    const std::string msg = Receive(comm, 0, MPI_ANY_TAG, &status);
    if (status.MPI_TAG == kTagStop) return mine;
    uint64_t index = 0;
    if (msg.size() != sizeof index) throw std::runtime_error("MPI sweep: malformed work message");
    std::memcpy(&index, msg.data(), sizeof index);
    if (index >= specs.size())
      throw std::runtime_error("MPI sweep: rank 0 sent a spec index this rank does not have");
    results::RunRecord record = GuardedRun(specs[index], run_fn, version);
    ++mine.ran;
    if (record.status != "ok") ++mine.failed;
    std::string payload(sizeof index, '\0');
    std::memcpy(payload.data(), &index, sizeof index);
    payload += results::ToJson(record);
    if (payload.size() > static_cast<size_t>(INT_MAX)) {
      payload.resize(sizeof index);
      payload += results::ToJson(results::FailedRecord(
          specs[index], "record too large for one MPI message (over 2 GiB of JSON)"));
    }
    Check(MPI_Send(payload.data(), static_cast<int>(payload.size()), MPI_BYTE, 0, kTagResult, comm),
          "MPI_Send");
  }
}

void Coordinate(MPI_Comm comm, int workers, const std::vector<results::RunSpec>& specs,
                const std::vector<size_t>& pending, const ResultFn& on_result) {
  size_t next = 0;
  int active = workers;
  while (active > 0) {
    MPI_Status status;
    const std::string msg = Receive(comm, MPI_ANY_SOURCE, MPI_ANY_TAG, &status);
    if (status.MPI_TAG == kTagResult) {
      uint64_t index = 0;
      if (msg.size() < sizeof index) throw std::runtime_error("MPI sweep: malformed result");
      std::memcpy(&index, msg.data(), sizeof index);
      if (index >= specs.size()) throw std::runtime_error("MPI sweep: result for unknown spec");
      results::RunRecord record;
      try {
        record = results::RunRecordFromJson(std::string_view(msg).substr(sizeof index));
      } catch (const std::exception& e) {
        record = results::FailedRecord(specs[index],
                                       std::string("worker rank sent a bad record: ") + e.what());
      }
      on_result(index, std::move(record));
    } else if (status.MPI_TAG != kTagReady) {
      throw std::runtime_error("MPI sweep: unexpected message tag " +
                               std::to_string(status.MPI_TAG));
    }
    if (next < pending.size()) {
      const uint64_t index = pending[next++];
      Check(MPI_Send(&index, sizeof index, MPI_BYTE, status.MPI_SOURCE, kTagWork, comm),
            "MPI_Send");
    } else {
      Check(MPI_Send(nullptr, 0, MPI_BYTE, status.MPI_SOURCE, kTagStop, comm), "MPI_Send");
      --active;
    }
  }
}

}  // namespace

SweepSummary RunSweepMpi(MPI_Comm comm, const std::vector<results::RunSpec>& specs,
                         const RunFn& run_fn, const MpiSweepOptions& options) {
  int rank = 0, size = 1;
  Check(MPI_Comm_rank(comm, &rank), "MPI_Comm_rank");
  Check(MPI_Comm_size(comm, &size), "MPI_Comm_size");
  if (rank != 0) return WorkerRank(comm, specs, run_fn, options.sweep.swarmnet_version);
  try {
    results::ResultsDb db(options.db_path, options.sweep.swarmnet_version);
    SweepRunner runner(db, options.sweep);
    if (size == 1) return runner.RunInProcess(specs, run_fn);
    return runner.RunWith(
        specs,
        [&](const std::vector<results::RunSpec>& all, const std::vector<size_t>& pending,
            const ResultFn& on_result) { Coordinate(comm, size - 1, all, pending, on_result); },
        size - 1);
  } catch (const std::exception& e) {
    // The workers are blocked waiting for rank 0; only an abort frees them.
    std::fprintf(stderr, "swarmnet sweep (MPI rank 0): %s\n", e.what());
    MPI_Abort(comm, 1);
    throw;
  }
}

}  // namespace swarmnet::sweep

#endif  // SWARMNET_HAVE_MPI
