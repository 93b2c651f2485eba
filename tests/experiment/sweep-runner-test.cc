#include "swarmnet/experiment/sweep/sweep-runner.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "swarmnet/experiment/results/results-db.h"
#include "swarmnet/experiment/scenario/scenario-run.h"
#include "swarmnet/experiment/sweep/sweep-progress.h"
#include "swarmnet/experiment/sweep/sweep-spec.h"
#include "temp-path.h"

namespace swarmnet::sweep {
namespace {

using results::ResultsDb;
using results::RunRecord;
using results::RunSpec;
using results::testing::TempPath;

std::vector<RunSpec> Specs() {
  return Expand(ParseSweep(R"(
base = "fake"
replications = 3
[parameters]
speed = [1, 2, 3]
mode = ["a", "b"]
)",
                           "fake.toml"));
}

// What a run computes, from its spec alone, so the test can check every
// stored value against an independent recomputation.
RunRecord FakeRun(const RunSpec& spec) {
  RunRecord r;
  r.scenario = spec.scenario;
  r.algorithm = "fresh";
  r.params = spec.params;
  r.events = spec.run * 100 + static_cast<uint64_t>(std::stoi(spec.params[0].second));
  r.flows.push_back({1, 0, 1, r.events, r.events / 2, r.events * 10, 0.5});
  return r;
}

int64_t CountRows(ResultsDb& db, const std::string& sql) {
  results::SqliteStatement q(db.Connection(), sql);
  EXPECT_TRUE(q.Step());
  return q.Int64(0);
}

TEST(SweepRunner, RecordsEverySpecOnceWithItsValues) {
  TempPath path(".db");
  ResultsDb db(path.str(), "test");
  const auto specs = Specs();
  SweepRunner runner(db, {.sweep = "s", .jobs = 2, .swarmnet_version = "v1"});
  const SweepSummary sum = runner.Run(specs, FakeRun);
  EXPECT_EQ(sum.total, 18u);
  EXPECT_EQ(sum.ran, 18u);
  EXPECT_EQ(sum.failed, 0u);
  EXPECT_EQ(sum.skipped, 0u);
  // --stats: the workers are reaped children; the writes are part of this
  // process's CPU time, which is part of the sweep's duration on 1 core or more.
  EXPECT_GT(sum.wall_s, 0.0);
  EXPECT_GT(sum.workers_cpu_s, 0.0);
  EXPECT_GT(sum.write_cpu_s, 0.0);
  EXPECT_LE(sum.write_cpu_s, sum.self_cpu_s + 1e-3);
  EXPECT_EQ(CountRows(db, "SELECT count(*) FROM runs"), 18);
  EXPECT_EQ(CountRows(db, "SELECT count(DISTINCT run_key) FROM runs"), 18);
  for (const RunSpec& spec : specs) {
    const auto id = db.FindRun("s", spec.Key());
    ASSERT_TRUE(id.has_value()) << spec.Key();
    const RunRecord got = db.ReadRun(*id);
    const RunRecord want = FakeRun(spec);
    EXPECT_EQ(got.status, "ok");
    EXPECT_EQ(got.events, want.events);
    EXPECT_EQ(got.seed, spec.seed);
    EXPECT_EQ(got.run, spec.run);
    EXPECT_EQ(got.params, spec.params);
    EXPECT_EQ(got.swarmnet_version, "v1");
    ASSERT_EQ(got.flows.size(), 1u);
    EXPECT_EQ(got.flows[0].rx_bytes, want.flows[0].rx_bytes);
    EXPECT_GT(got.wall_time_s, 0);  // measured by the runner
    EXPECT_FALSE(got.started_at.empty());
  }
  // Everything is done: a second pass runs nothing.
  const SweepSummary again = runner.Run(
      specs, [](const RunSpec&) -> RunRecord { throw std::logic_error("must not run"); });
  EXPECT_EQ(again.ran, 0u);
  EXPECT_EQ(again.skipped, 18u);
}

TEST(SweepRunner, ThrowingRunIsRecordedFailedWithItsMessage) {
  TempPath path(".db");
  ResultsDb db(path.str(), "test");
  const auto specs = Specs();
  SweepRunner runner(db, {.sweep = "s", .jobs = 2});
  const SweepSummary sum = runner.Run(specs, [](const RunSpec& spec) {
    if (spec.params[1].second == "b" && spec.run == 2)
      throw std::runtime_error("no route for " + spec.params[0].second);
    return FakeRun(spec);
  });
  EXPECT_EQ(sum.ran, 18u);
  EXPECT_EQ(sum.failed, 3u);
  results::SqliteStatement q(db.Connection(),
                             "SELECT error FROM runs WHERE status = 'failed' ORDER BY error");
  std::vector<std::string> errors;
  while (q.Step()) errors.push_back(q.Text(0));
  EXPECT_EQ(errors,
            (std::vector<std::string>{"no route for 1", "no route for 2", "no route for 3"}));
}

TEST(SweepRunner, CrashingWorkerIsRecordedFailedWithTheSignal) {
  TempPath path(".db");
  ResultsDb db(path.str(), "test");
  const auto specs = Specs();
  SweepRunner runner(db, {.sweep = "s", .jobs = 2});
  const SweepSummary sum = runner.Run(specs, [](const RunSpec& spec) {
    if (spec.params[0].second == "2" && spec.params[1].second == "a") std::abort();
    if (spec.params[0].second == "3" && spec.params[1].second == "b" && spec.run == 1) _exit(3);
    return FakeRun(spec);
  });
  EXPECT_EQ(sum.ran, 18u);
  EXPECT_EQ(sum.failed, 4u);
  EXPECT_EQ(CountRows(db, "SELECT count(*) FROM runs"), 18);
  const std::string abort_msg = "worker died: signal " + std::to_string(SIGABRT);
  EXPECT_EQ(CountRows(db, "SELECT count(*) FROM runs WHERE status = 'failed' AND error LIKE '" +
                              abort_msg + "%'"),
            3);
  EXPECT_EQ(
      CountRows(db,
                "SELECT count(*) FROM runs WHERE status = 'failed' AND error = 'worker exited "
                "with status 3 without a record'"),
      1);
  // A failed run keeps its identity, so the scenario and params are queryable.
  EXPECT_EQ(
      CountRows(db,
                "SELECT count(*) FROM runs JOIN params USING (run_id) WHERE status = 'failed' "
                "AND name = 'speed' AND value = '2'"),
      3);
}

TEST(SweepRunner, LargeRecordsDoNotDeadlockThePipes) {
  TempPath path(".db");
  ResultsDb db(path.str(), "test");
  std::vector<RunSpec> specs;
  for (uint64_t run = 1; run <= 4; ++run) specs.push_back({"big", 1, run, {}, ""});
  SweepRunner runner(db, {.sweep = "s", .jobs = 3});
  // ~4 MB of JSON per record, far over a 64 KiB pipe buffer.
  runner.Run(specs, [](const RunSpec& spec) {
    RunRecord r;
    for (int node = 0; node < 50; ++node)
      for (int s = 0; s < 1000; ++s)
        r.trajectories.push_back(
            {node, s, s * 0.1, node * 1.0 + static_cast<double>(spec.run), s * 0.5, true});
    return r;
  });
  EXPECT_EQ(CountRows(db, "SELECT count(*) FROM trajectories"), 4 * 50 * 1000);
  EXPECT_EQ(CountRows(db, "SELECT count(*) FROM runs WHERE status = 'ok'"), 4);
  EXPECT_EQ(
      CountRows(db, "SELECT count(*) FROM trajectories WHERE node = 7 AND snapshot = 9 AND x = 11"),
      1);  // run 4: x = 7 + 4
}

TEST(SweepRunner, ResumeRunsOnlyWhatIsMissing) {
  TempPath path(".db");
  ResultsDb db(path.str(), "test");
  const auto specs = Specs();
  // Pre-populate: every other spec completed, spec 1 failed.
  std::map<std::string, int64_t> pre;
  for (size_t i = 0; i < specs.size(); i += 2) {
    RunRecord r = FakeRun(specs[i]);
    r.algorithm = "pre";
    pre[specs[i].Key()] = db.WriteRun(r, "s", specs[i].Key());
  }
  RunRecord failed = results::FailedRecord(specs[1], "old failure");
  const int64_t failed_id = db.WriteRun(failed, "s", specs[1].Key());
  // Another sweep's runs with the same keys do not count as done.
  db.WriteRun(FakeRun(specs[3]), "other", specs[3].Key());

  SweepRunner runner(db, {.sweep = "s", .jobs = 2});
  EXPECT_EQ(runner.Pending(specs).size(), 18u - 9u - 1u);
  const SweepSummary sum = runner.Run(specs, FakeRun);
  EXPECT_EQ(sum.skipped, 10u);
  EXPECT_EQ(sum.ran, 8u);
  EXPECT_EQ(CountRows(db, "SELECT count(*) FROM runs WHERE sweep = 's'"), 18);
  EXPECT_EQ(CountRows(db, "SELECT count(*) FROM runs WHERE sweep = 's' AND algorithm = 'fresh'"),
            8);
  for (const auto& [key, id] : pre) EXPECT_EQ(db.FindRun("s", key), id);
  // The failed run was not retried ...
  EXPECT_EQ(db.FindRun("s", specs[1].Key()), failed_id);
  // ... until asked to.
  SweepRunner retry(db, {.sweep = "s", .jobs = 2, .retry_failed = true});
  const SweepSummary r2 = retry.Run(specs, FakeRun);
  EXPECT_EQ(r2.ran, 1u);
  EXPECT_EQ(CountRows(db, "SELECT count(*) FROM runs WHERE sweep = 's'"), 18);
  EXPECT_EQ(CountRows(db, "SELECT count(*) FROM runs WHERE sweep = 's' AND status = 'failed'"), 0);
}

TEST(SweepRunner, DuplicateSpecsRunOnce) {
  TempPath path(".db");
  ResultsDb db(path.str(), "test");
  auto specs = Specs();
  specs.push_back(specs[0]);
  SweepRunner runner(db, {.sweep = "s", .jobs = 1});
  const SweepSummary sum = runner.RunInProcess(specs, FakeRun);
  EXPECT_EQ(sum.total, 18u);
  EXPECT_EQ(sum.ran, 18u);
}

TEST(SweepRunner, InProcessCatchesExceptionsToo) {
  TempPath path(".db");
  ResultsDb db(path.str(), "test");
  SweepRunner runner(db, {.sweep = "s"});
  const SweepSummary sum = runner.RunInProcess(
      {{"x", 1, 1, {}, ""}}, [](const RunSpec&) -> RunRecord { throw std::runtime_error("nope"); });
  EXPECT_EQ(sum.failed, 1u);
  EXPECT_EQ(db.ReadRun(db.RunIds("s").at(0)).error, "nope");
}

// The parent is killed with SIGKILL mid-sweep: the database holds only whole
// runs (each run's flow row is there), no run twice, and running the sweep
// again completes it.
TEST(SweepRunner, KillNineOfTheParentThenResume) {
  TempPath path(".db");
  { ResultsDb create(path.str(), "test"); }
  const auto specs = Specs();
  auto slow = [](const RunSpec& spec) {
    std::this_thread::sleep_for(std::chrono::milliseconds(60));
    return FakeRun(spec);
  };
  std::fflush(nullptr);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    try {
      ResultsDb db(path.str(), "test");
      SweepRunner(db, {.sweep = "s", .jobs = 2}).Run(specs, slow);
    } catch (...) {
    }
    _exit(0);
  }
  int64_t seen = 0;
  {
    ResultsDb watcher(path.str(), "test");
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while ((seen = CountRows(watcher, "SELECT count(*) FROM runs")) < 4 &&
           std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the sweep finished before it could be killed";
  ASSERT_GE(seen, 4);

  ResultsDb db(path.str(), "test");
  results::SqliteStatement check(db.Connection(), "PRAGMA integrity_check");
  ASSERT_TRUE(check.Step());
  EXPECT_EQ(check.Text(0), "ok");
  const int64_t partial = CountRows(db, "SELECT count(*) FROM runs");
  EXPECT_LT(partial, 18);
  EXPECT_EQ(CountRows(db,
                      "SELECT count(*) FROM runs r WHERE (SELECT count(*) FROM flows f WHERE "
                      "f.run_id = r.run_id) != 1"),
            0);
  const SweepSummary sum = SweepRunner(db, {.sweep = "s", .jobs = 2}).Run(specs, FakeRun);
  EXPECT_EQ(sum.skipped, static_cast<size_t>(partial));
  EXPECT_EQ(sum.ran, 18u - static_cast<size_t>(partial));
  EXPECT_EQ(CountRows(db, "SELECT count(*) FROM runs"), 18);
  EXPECT_EQ(CountRows(db, "SELECT count(DISTINCT run_key) FROM runs"), 18);
}

TEST(SweepRunner, ProgressReportsEveryRunAndEta) {
  TempPath path(".db");
  ResultsDb db(path.str(), "test");
  std::vector<SweepProgress> reports;
  SweepRunner runner(db, {.sweep = "s", .jobs = 2, .progress = [&](const SweepProgress& p) {
                            reports.push_back(p);
                          }});
  runner.Run(Specs(), [](const RunSpec& spec) {
    RunRecord r = FakeRun(spec);
    r.wall_time_s = 2.0;  // reported by the run, used for the ETA
    return r;
  });
  ASSERT_EQ(reports.size(), 19u);  // the start, then one per run
  EXPECT_EQ(reports[0].done, 0u);
  EXPECT_EQ(reports[0].total, 18u);
  EXPECT_EQ(reports.back().done, 18u);
  // After 4 runs of 2 s each: 14 left on 2 workers = 14 s.
  EXPECT_DOUBLE_EQ(reports[4].mean_wall_s, 2.0);
  EXPECT_DOUBLE_EQ(reports[4].eta_s, 14.0);
  EXPECT_DOUBLE_EQ(reports.back().eta_s, 0.0);
}

TEST(SweepProgressFormat, DurationsLinesAndBar) {
  EXPECT_EQ(FormatDuration(12.4), "12s");
  EXPECT_EQ(FormatDuration(245), "4m05s");
  EXPECT_EQ(FormatDuration(3 * 3600 + 2 * 60 + 9), "3h02m");
  ProgressTracker tracker(4, 2, 1);
  const RunSpec spec{"s", 1, 1, {}, ""};
  RunRecord r = results::FailedRecord(spec, "boom");
  r.wall_time_s = 10;
  const SweepProgress p = tracker.Finished(spec, r);
  EXPECT_DOUBLE_EQ(p.eta_s, 30.0);
  const std::string line = FormatProgressLine(p);
  EXPECT_NE(line.find("[1/4] failed"), std::string::npos) << line;
  EXPECT_NE(line.find("boom"), std::string::npos) << line;
  EXPECT_NE(line.find("ETA 30s"), std::string::npos) << line;
  const std::string bar = FormatProgressBar(p, 60);
  EXPECT_LE(bar.size(), 60u);
  EXPECT_NE(bar.find("1/4"), std::string::npos) << bar;
  EXPECT_EQ(FormatProgressLine(ProgressTracker(4, 2, 1).Start()),
            "[0/4] starting; 2 already in the database");

  std::FILE* out = std::tmpfile();
  ASSERT_NE(out, nullptr);
  {
    ProgressPrinter printer(out);  // a file is not a terminal: lines
    printer(tracker.Start());
    printer(p);
  }
  std::rewind(out);
  char buf[512];
  int lines = 0;
  while (std::fgets(buf, sizeof buf, out) != nullptr) ++lines;
  std::fclose(out);
  EXPECT_EQ(lines, 2);
}

// The pool: each worker is one long-lived process that runs many specs, not
// a fork per run. The run function reports its process id.
RunRecord PidRun(const RunSpec& spec) {
  RunRecord r = FakeRun(spec);
  r.algorithm = std::to_string(getpid());
  return r;
}

std::set<std::string> Column(ResultsDb& db, const std::string& sql) {
  results::SqliteStatement q(db.Connection(), sql);
  std::set<std::string> out;
  while (q.Step()) out.insert(q.Text(0));
  return out;
}

TEST(WorkerPool, EachWorkerRunsManySpecs) {
  TempPath path(".db");
  ResultsDb db(path.str(), "test");
  const SweepSummary sum = SweepRunner(db, {.sweep = "s", .jobs = 2}).Run(Specs(), PidRun);
  EXPECT_EQ(sum.ran, 18u);
  const auto pids = Column(db, "SELECT algorithm FROM runs");
  EXPECT_LE(pids.size(), 2u);                           // 18 runs, 2 processes
  EXPECT_EQ(pids.count(std::to_string(getpid())), 0u);  // none in this process
  // More workers than runs: only as many as there are runs.
  TempPath path2(".db");
  ResultsDb db2(path2.str(), "test");
  const auto all = Specs();
  const std::vector<RunSpec> two(all.begin(), all.begin() + 2);
  SweepRunner(db2, {.sweep = "s", .jobs = 8}).Run(two, PidRun);
  EXPECT_EQ(CountRows(db2, "SELECT count(*) FROM runs WHERE status = 'ok'"), 2);
}

// A worker that crashes costs its run, recorded as before; a new fork takes
// its place and the sweep goes on. With -j 1 there is one worker, so the
// runs after the crash can only have run in its replacement.
TEST(WorkerPool, CrashedWorkerIsReplacedAndTheSweepGoesOn) {
  TempPath path(".db");
  ResultsDb db(path.str(), "test");
  const auto specs = Specs();
  const std::string abort_key = specs[4].Key(), kill_key = specs[11].Key();
  const SweepSummary sum =
      SweepRunner(db, {.sweep = "s", .jobs = 1}).Run(specs, [&](const RunSpec& spec) {
        if (spec.Key() == abort_key) std::abort();
        if (spec.Key() == kill_key) raise(SIGKILL);  // as the OOM killer or kill -9 would
        return PidRun(spec);
      });
  EXPECT_EQ(sum.ran, 18u);
  EXPECT_EQ(sum.failed, 2u);
  EXPECT_EQ(CountRows(db, "SELECT count(*) FROM runs WHERE status = 'ok'"), 16);
  const auto abort_id = db.FindRun("s", abort_key), kill_id = db.FindRun("s", kill_key);
  ASSERT_TRUE(abort_id && kill_id);
  EXPECT_EQ(db.ReadRun(*abort_id).error.rfind("worker died: signal " + std::to_string(SIGABRT), 0),
            0u);
  EXPECT_EQ(db.ReadRun(*kill_id).error.rfind("worker died: signal " + std::to_string(SIGKILL), 0),
            0u);
  // Three workers in turn: the first, its replacement after the abort, and
  // the next after the kill.
  EXPECT_EQ(Column(db, "SELECT algorithm FROM runs WHERE status = 'ok'").size(), 3u);
  // Every ok run has its values: nothing of a crashed run leaked into the next.
  for (const RunSpec& spec : specs) {
    if (spec.Key() == abort_key || spec.Key() == kill_key) continue;
    EXPECT_EQ(db.ReadRun(*db.FindRun("s", spec.Key())).events, FakeRun(spec).events);
  }
}

TEST(WorkerPool, ABadRecordIsAFailedRunNotACrash) {
  TempPath path(".db");
  ResultsDb db(path.str(), "test");
  std::vector<size_t> order;
  std::vector<RunRecord> got;
  const auto specs = Specs();
  RecordCodec codec = BinaryRecordCodec();
  codec.encode = [](const RunRecord& r) {
    return r.params[0].second == "2" ? std::string("garbage") : EncodeRunRecord(r);
  };
  RunInWorkerProcesses(
      specs, {0, 1, 2, 3, 4, 5, 6, 7, 8}, 2, FakeRun, "v",
      [&](size_t i, RunRecord r) {
        order.push_back(i);
        got.push_back(std::move(r));
      },
      codec);
  ASSERT_EQ(got.size(), 9u);
  size_t bad = 0;
  for (size_t k = 0; k < got.size(); ++k) {
    if (specs[order[k]].params[0].second != "2") {
      EXPECT_EQ(got[k].status, "ok");
      continue;
    }
    ++bad;
    EXPECT_EQ(got[k].status, "failed");
    EXPECT_EQ(got[k].error.rfind("worker sent a bad record: ", 0), 0u) << got[k].error;
  }
  EXPECT_EQ(bad, 3u);
}

// A worker runs one spec after another in one process: a run must not
// depend on what ran before it there (no cache or static carried over).
// Real scenarios, each feature that keeps state of its own, run in one
// order and in the reverse order in this process, give the same records.
TEST(WorkerPool, ARunDoesNotDependOnTheRunsBeforeItInTheProcess) {
  const std::vector<RunSpec> specs = {
      {"fig2", 1, 1, {{"run.duration", "3"}}, ""},
      {"fig4", 1, 2, {{"run.duration", "3"}, {"connectivity.enabled", "true"}}, ""},
      {"swarm", 1, 1, {{"swarm.vehicles", "8"}, {"run.duration", "2"}}, ""},
      {"fig2",
       1,
       3,
       {{"run.duration", "3"}, {"relays.mode", "always"}, {"controller.algorithm", "2"}},
       ""},
      {"fig5", 2, 1, {{"run.duration", "3"}}, ""},
  };
  auto run = [](const RunSpec& spec) {
    RunRecord r = scenario::RunSpecScenario(spec);
    r.wall_time_s = 0;  // measured, not computed
    r.started_at.clear();
    return r;
  };
  std::vector<RunRecord> forward, backward(specs.size());
  for (const RunSpec& spec : specs) forward.push_back(run(spec));
  for (size_t i = specs.size(); i-- > 0;) backward[i] = run(specs[i]);
  for (size_t i = 0; i < specs.size(); ++i) {
    EXPECT_EQ(forward[i].status, "ok") << specs[i].Key() << ": " << forward[i].error;
    EXPECT_GT(forward[i].events, 0u) << specs[i].Key();
    EXPECT_TRUE(SameRecord(forward[i], backward[i])) << specs[i].Key();
  }
  EXPECT_FALSE(forward[1].connectivity.empty());  // the features did run
  EXPECT_FALSE(forward[3].relay_nodes.empty());
}

TEST(WorkerDeath, Descriptions) {
  EXPECT_EQ(DescribeWorkerDeath(3 << 8), "worker exited with status 3 without a record");
  EXPECT_EQ(DescribeWorkerDeath(SIGSEGV).rfind("worker died: signal 11", 0), 0u);
}

}  // namespace
}  // namespace swarmnet::sweep
