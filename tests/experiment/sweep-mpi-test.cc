// MPI mode, run under mpirun (its own main: MPI_Init before the tests):
//   mpirun -np 3 sweep-mpi-test     # rank 0 coordinates, ranks 1-2 work
//   ./sweep-mpi-test                # singleton: one rank runs everything
// Every rank runs every test (they are collective); only rank 0 checks the
// database, which only rank 0 opens. Build it as its own target (it has its
// own main: no gtest_main) with SWARMNET_HAVE_MPI and MPI::MPI_C.
#ifdef SWARMNET_HAVE_MPI

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "swarmnet/experiment/results/results-db.h"
#include "swarmnet/experiment/sweep/sweep-spec.h"
#include "sweep/sweep-mpi.h"

namespace swarmnet::sweep {
namespace {

using results::RunRecord;
using results::RunSpec;

int Rank() {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  return rank;
}

// One path for all ranks: rank 0 picks it and broadcasts.
std::string SharedDbPath(const std::string& name) {
  std::string path;
  if (Rank() == 0) {
    path = (std::filesystem::path(::testing::TempDir()) /
            ("swarmnet-mpi-" + name + "-" + std::to_string(getpid()) + ".db"))
               .string();
    for (const char* ext : {"", "-wal", "-shm"}) std::filesystem::remove(path + ext);
  }
  int n = static_cast<int>(path.size());
  MPI_Bcast(&n, 1, MPI_INT, 0, MPI_COMM_WORLD);
  path.resize(static_cast<size_t>(n));
  MPI_Bcast(path.data(), n, MPI_CHAR, 0, MPI_COMM_WORLD);
  return path;
}

std::vector<RunSpec> Specs() {
  return Expand(
      ParseSweep("base = \"fake\"\nreplications = 5\n[parameters]\nx = [1, 2, 3]\n", "mpi.toml"));
}

RunRecord FakeRun(const RunSpec& spec) {
  if (spec.params[0].second == "3" && spec.run == 5) throw std::runtime_error("x3 run5 fails");
  RunRecord r;
  r.algorithm = "rank" + std::to_string(Rank());
  r.events = spec.run * 10 + static_cast<uint64_t>(std::stoi(spec.params[0].second));
  for (int s = 0; s < 2000; ++s) r.trajectories.push_back({0, s, s * 1.0, 0, 0, true});
  return r;
}

TEST(SweepMpi, EverySpecRecordedOnceByRankZero) {
  const std::string path = SharedDbPath("all");
  const auto specs = Specs();
  MpiSweepOptions options{.db_path = path, .sweep = {.sweep = "m", .swarmnet_version = "v"}};
  const SweepSummary sum = RunSweepMpi(MPI_COMM_WORLD, specs, FakeRun, options);
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  // A failed ASSERT returns from the lambda only, so every rank still
  // reaches the barrier.
  auto check = [&] {
    EXPECT_EQ(sum.total, 15u);
    EXPECT_EQ(sum.ran, 15u);
    EXPECT_EQ(sum.failed, 1u);
    results::ResultsDb db(path, "v");
    EXPECT_EQ(db.CompletedKeys("m").size(), 14u);
    EXPECT_EQ(db.FailedKeys("m").size(), 1u);
    std::set<std::string> ranks;
    for (const RunSpec& spec : specs) {
      const auto id = db.FindRun("m", spec.Key());
      ASSERT_TRUE(id.has_value());
      const RunRecord r = db.ReadRun(*id);
      if (r.status != "ok") {
        EXPECT_EQ(r.error, "x3 run5 fails");
        continue;
      }
      EXPECT_EQ(r.events, spec.run * 10 + static_cast<uint64_t>(std::stoi(spec.params[0].second)));
      EXPECT_EQ(r.trajectories.size(), 2000u);
      ranks.insert(r.algorithm);
    }
    // With workers, rank 0 only coordinates.
    if (size > 1)
      EXPECT_EQ(ranks.count("rank0"), 0u);
    else
      EXPECT_EQ(ranks, std::set<std::string>{"rank0"});
  };
  if (Rank() == 0) check();
  MPI_Barrier(MPI_COMM_WORLD);
}

TEST(SweepMpi, ResumeSkipsCompletedRuns) {
  const std::string path = SharedDbPath("resume");
  const auto specs = Specs();
  if (Rank() == 0) {
    results::ResultsDb db(path, "v");
    for (size_t i = 0; i < 6; ++i) db.WriteRun(FakeRun(specs[i]), "m", specs[i].Key());
  }
  MPI_Barrier(MPI_COMM_WORLD);
  MpiSweepOptions options{.db_path = path, .sweep = {.sweep = "m"}};
  const SweepSummary sum = RunSweepMpi(MPI_COMM_WORLD, specs, FakeRun, options);
  if (Rank() == 0) {
    EXPECT_EQ(sum.skipped, 6u);
    EXPECT_EQ(sum.ran, 9u);
    results::ResultsDb db(path, "v");
    EXPECT_EQ(db.RunIds("m").size(), 15u);
  }
}

}  // namespace
}  // namespace swarmnet::sweep

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  // One report, from rank 0.
  if (rank != 0) {
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  const int rc = RUN_ALL_TESTS();
  int worst = rc;
  MPI_Allreduce(&rc, &worst, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  MPI_Finalize();
  return worst;
}

#endif  // SWARMNET_HAVE_MPI: without it this file compiles to nothing
