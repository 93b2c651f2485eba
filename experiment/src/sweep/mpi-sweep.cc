#include "swarmnet/experiment/sweep/mpi-sweep.h"

#include <optional>
#include <stdexcept>

#include "swarmnet/experiment/sweep/sweep-progress.h"
#ifdef SWARMNET_HAVE_MPI
#include "sweep/sweep-mpi.h"
#endif

namespace swarmnet::sweep {

#ifdef SWARMNET_HAVE_MPI
bool MpiSupported() { return true; }

MpiSweepOutcome RunSweepOverMpi(const std::vector<results::RunSpec>& specs, const RunFn& run_fn,
                                MpiSweepOptions options, bool progress_on_rank0) {
  MPI_Init(nullptr, nullptr);
  MpiSweepOutcome out;
  MPI_Comm_rank(MPI_COMM_WORLD, &out.rank);
  std::optional<ProgressPrinter> printer;
  if (out.rank == 0 && progress_on_rank0) {
    printer.emplace(stderr);
    options.sweep.progress = [&](const SweepProgress& p) { (*printer)(p); };
  }
  out.summary = RunSweepMpi(MPI_COMM_WORLD, specs, run_fn, options);
  printer.reset();
  MPI_Finalize();
  return out;
}
#else
bool MpiSupported() { return false; }

MpiSweepOutcome RunSweepOverMpi(const std::vector<results::RunSpec>&, const RunFn&, MpiSweepOptions,
                                bool) {
  throw std::runtime_error(
      "this swarmnet was built without MPI (install libopenmpi-dev and openmpi-bin, then "
      "reconfigure)");
}
#endif

}  // namespace swarmnet::sweep
