// MPI mode of a sweep (internal: the public entry is mpi-sweep.h), for clusters: rank 0 owns the
// results database and hands out spec indices on request (dynamic scheduling: a rank that finishes
// early gets the next run, so uneven run times balance out); ranks
// >= 1 run specs and send back ToJson(record), and never open the database.
// With a single rank, rank 0 runs everything itself.
//
// Uses the MPI C API (mpi.h) directly: it is all a master/worker exchange of
// byte strings needs, and Boost.MPI would add a compiled Boost.MPI and
// Boost.Serialization dependency for it. Compiled only when the build defines
// SWARMNET_HAVE_MPI (MPI found). Every rank must call RunSweepMpi with the
// same specs (each parses the same sweep file).
#pragma once

#ifdef SWARMNET_HAVE_MPI

// The C API only: keep Open MPI's and MPICH's deprecated C++ bindings out.
#ifndef OMPI_SKIP_MPICXX
#define OMPI_SKIP_MPICXX 1
#endif
#ifndef MPICH_SKIP_MPICXX
#define MPICH_SKIP_MPICXX 1
#endif
#include <mpi.h>

#include <string>
#include <vector>

#include "swarmnet/experiment/sweep/guarded-run.h"
#include "swarmnet/experiment/sweep/mpi-sweep.h"

namespace swarmnet::sweep {

// Collective over `comm`. Returns the sweep's summary on rank 0 and, on the
// other ranks, how many runs that rank executed (ran, failed). A run that
// throws is a failed record; a run that crashes a worker rank ends the MPI
// job (there is no process isolation inside a rank). An error on rank 0
// (database) calls MPI_Abort, so no rank waits forever.
SweepSummary RunSweepMpi(MPI_Comm comm, const std::vector<results::RunSpec>& specs,
                         const RunFn& run_fn, const MpiSweepOptions& options);

}  // namespace swarmnet::sweep

#endif  // SWARMNET_HAVE_MPI
