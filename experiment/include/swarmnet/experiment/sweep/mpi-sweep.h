// A sweep over MPI ranks, for clusters, without mpi.h in the interface: rank
// 0 owns the results database and hands out runs on request; the other ranks
// run them and send the records back (experiment/src/sweep/sweep-mpi.h has
// the protocol). Call it from every rank of an mpiexec-started program.
#pragma once

#include <string>
#include <vector>

#include "swarmnet/experiment/results/run-record.h"
#include "swarmnet/experiment/sweep/sweep-runner.h"

namespace swarmnet::sweep {

struct MpiSweepOptions {
  std::string db_path;  // opened by rank 0 only
  SweepOptions sweep;   // jobs is ignored: the ranks are the workers
};

// Whether this library was built with MPI (Open MPI or MPICH found by CMake).
bool MpiSupported();

struct MpiSweepOutcome {
  int rank = 0;          // this process's rank in MPI_COMM_WORLD
  SweepSummary summary;  // the sweep's summary on rank 0; this rank's runs elsewhere
};

// MPI_Init, the sweep over MPI_COMM_WORLD, MPI_Finalize. Rank 0 prints
// progress to stderr when `progress_on_rank0`. Throws std::runtime_error when
// the library was built without MPI.
MpiSweepOutcome RunSweepOverMpi(const std::vector<results::RunSpec>& specs, const RunFn& run_fn,
                                MpiSweepOptions options, bool progress_on_rank0);

}  // namespace swarmnet::sweep
