// `swarmnet sweep`: a sweep file (base scenario, parameters = dotted
// scenario keys, replications) into the results database, on forked local
// workers or, with --mpi, on MPI ranks (rank 0 writes the database).
// Resumable: docs/RESULTS.md. Every spec is validated before anything runs,
// so a bad parameter is exit 2 with nothing written.
#include "sweep-command.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "swarmnet/experiment/results/results-db.h"
#include "swarmnet/experiment/scenario/scenario-file.h"
#include "swarmnet/experiment/scenario/scenario-run.h"
#include "swarmnet/experiment/sweep/mpi-sweep.h"
#include "swarmnet/experiment/sweep/sweep-progress.h"
#include "swarmnet/experiment/sweep/sweep-runner.h"
#include "swarmnet/experiment/sweep/sweep-spec.h"
#include "swarmnet/experiment/version.h"

namespace swarmnet::cli {
namespace {

void PrintSummary(const sweep::SweepSummary& s, const std::string& name, const std::string& db,
                  bool stats) {
  std::printf("sweep %s: %zu runs, %zu already done, %zu ran now, %zu failed; results in %s\n",
              name.c_str(), s.total, s.skipped, s.ran, s.failed, db.c_str());
  if (!stats) return;
  // On stderr, with the progress: stdout stays the one summary line.
  const double n = s.ran > 0 ? static_cast<double>(s.ran) : 1.0;
  std::fflush(stdout);
  std::fprintf(stderr,
               "sweep stats: %zu runs in %.3f s wall; workers %.3f s CPU (%.2f ms per run); "
               "this process %.3f s CPU (%.2f ms per run), of which writing the database %.3f s "
               "(%.2f ms per run)\n",
               s.ran, s.wall_s, s.workers_cpu_s, 1e3 * s.workers_cpu_s / n, s.self_cpu_s,
               1e3 * s.self_cpu_s / n, s.write_cpu_s, 1e3 * s.write_cpu_s / n);
}

constexpr const char* kNoMpi =
    "--mpi: this swarmnet was built without MPI (install libopenmpi-dev and openmpi-bin, then "
    "reconfigure)";

class SweepCommand final : public Command {
 public:
  void Configure(CLI::App& app) override {
    app.footer(
        "A sweep file names a base scenario, parameters (dotted scenario keys) with lists or\n"
        "ranges of values, and replications (run numbers); docs/CLI.md and docs/RESULTS.md.\n"
        "Re-running the same command resumes: finished runs are skipped.\n"
        "Examples:\n"
        "  swarmnet sweep examples/scenarios/alg-compare.toml -j 2\n"
        "  mpiexec -np 3 swarmnet sweep examples/scenarios/fig2-20-runs.toml --mpi\n"
        "  swarmnet sweep examples/scenarios/fig2-20-runs.toml --check   # validate, run nothing");
    app.add_option("sweep", file_, "sweep file (TOML)")->required();
    app.add_option("--db", db_, "results database (created if missing)")->capture_default_str();
    app.add_option("-j,--jobs", jobs_, "local worker processes")
        ->capture_default_str()
        ->check(CLI::Range(1, 256));
    app.add_flag("--mpi", mpi_, "distribute the runs over MPI ranks (rank 0 writes the database)");
    app.add_flag("--retry-failed", retry_failed_, "run failed runs again");
    app.add_flag("--stats", stats_,
                 "after the summary, print to stderr where the time went: wall, the workers' CPU, "
                 "this process's CPU and the time spent writing the database");
    app.add_flag("--check", check_,
                 "validate the sweep file and every run it expands to, print the count, run "
                 "nothing");
  }

  int Run() override {
    sweep::SweepSpec spec;
    try {
      spec = sweep::LoadSweepFile(file_);
    } catch (const sweep::SweepError& e) {
      throw UsageError(e.what());
    }
    // A base that is not a built-in is a file named relative to the sweep
    // file (never to the working directory), canonical, so the same sweep
    // started from anywhere finds the same runs.
    if (!scenario::FindBuiltin(spec.base)) {
      std::filesystem::path base(spec.base);
      if (base.is_relative()) base = std::filesystem::path(file_).parent_path() / base;
      std::error_code ec;
      const std::filesystem::path canonical = std::filesystem::weakly_canonical(base, ec);
      spec.base = (ec ? base.lexically_normal() : canonical).string();
    }
    std::vector<results::RunSpec> specs = sweep::Expand(spec);
    for (auto& s : specs) {
      try {
        s.content = scenario::ContentDigest(scenario::ScenarioForSpec(s));
      } catch (const scenario::ScenarioError& e) {
        throw UsageError(file_ + ": run " + s.Key() + ": " + e.what());
      }
    }
    if (check_) {
      // Nothing is created (no database); --mpi is checked against the build.
      if (mpi_ && !sweep::MpiSupported()) throw UsageError(kNoMpi);
      std::printf("ok: %s is valid: sweep %s, %zu runs\n", file_.c_str(), spec.name.c_str(),
                  specs.size());
      return 0;
    }
    sweep::SweepOptions options{.sweep = spec.name,
                                .jobs = jobs_,
                                .retry_failed = retry_failed_,
                                .swarmnet_version = SwarmnetVersion(),
                                .progress = {}};
    if (mpi_) return RunMpi(specs, options, spec.name);
    sweep::ProgressPrinter printer(stderr);
    options.progress = [&](const sweep::SweepProgress& p) { printer(p); };
    std::optional<results::ResultsDb> db;
    try {
      db.emplace(db_, SwarmnetVersion());
    } catch (const results::ResultsDbOpenError& e) {
      throw UsageError("--db: " + std::string(e.what()));
    }
    sweep::SweepRunner runner(*db, options);
    const sweep::SweepSummary summary = runner.Run(specs, &scenario::RunSpecScenario);
    PrintSummary(summary, spec.name, db_, stats_);
    return 0;
  }

 private:
  int RunMpi(const std::vector<results::RunSpec>& specs, sweep::SweepOptions options,
             const std::string& name) {
    if (!sweep::MpiSupported()) throw UsageError(kNoMpi);
    sweep::MpiSweepOutcome out;
    try {
      out = sweep::RunSweepOverMpi(specs, &scenario::RunSpecScenario,
                                   {.db_path = db_, .sweep = std::move(options)}, true);
    } catch (const results::ResultsDbOpenError& e) {
      throw UsageError("--db: " + std::string(e.what()));
    }
    if (out.rank == 0) PrintSummary(out.summary, name, db_, stats_);
    return 0;
  }

  std::string file_;
  std::string db_ = "results.db";
  int jobs_ = 1;
  bool mpi_ = false;
  bool retry_failed_ = false;
  bool check_ = false;
  bool stats_ = false;
};

}  // namespace

std::unique_ptr<Command> MakeSweepCommand() { return std::make_unique<SweepCommand>(); }

}  // namespace swarmnet::cli
