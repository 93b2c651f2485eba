// Progress of a sweep: counts, and an ETA from the mean wall time per run so
// far (remaining runs x mean / parallel workers). ProgressPrinter draws a bar
// on a terminal and plain lines otherwise (a log file, CI).
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdio>
#include <string>

#include "swarmnet/experiment/results/run-record.h"

namespace swarmnet::sweep {

struct SweepProgress {
  size_t total = 0;    // runs to execute in this invocation (skipped excluded)
  size_t done = 0;     // of those, finished (ok or failed)
  size_t failed = 0;   // of those, failed
  size_t skipped = 0;  // already in the database
  double elapsed_s = 0;
  double mean_wall_s = 0;  // mean wall time of one run
  double eta_s = 0;        // estimated time to finish; 0 when unknown or done
  // The run that just finished; null for the initial report.
  const results::RunSpec* last_spec = nullptr;
  const results::RunRecord* last_record = nullptr;
};

// Turns finished runs into SweepProgress reports.
class ProgressTracker {
 public:
  ProgressTracker(size_t total, size_t skipped, int workers);
  SweepProgress Start() const;
  SweepProgress Finished(const results::RunSpec& spec, const results::RunRecord& record);

 private:
  SweepProgress Snapshot() const;
  size_t total_, skipped_;
  int workers_;
  size_t done_ = 0, failed_ = 0;
  double wall_sum_s_ = 0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// "3h02m", "4m05s", "12s".
std::string FormatDuration(double seconds);
// "[12/36] failed  scenario|..|seed=1|run=3: worker died: ...  (1 failed, ETA 4m05s)"
std::string FormatProgressLine(const SweepProgress& p);
// "[#######-------------]  12/36  1 failed  ETA 4m05s" in `width` columns at most.
std::string FormatProgressBar(const SweepProgress& p, size_t width);

class ProgressPrinter {
 public:
  // Bar if `out` is a terminal (isatty), lines otherwise.
  explicit ProgressPrinter(std::FILE* out);
  ProgressPrinter(std::FILE* out, bool terminal);
  ~ProgressPrinter();  // ends the bar's line
  ProgressPrinter(const ProgressPrinter&) = delete;
  ProgressPrinter& operator=(const ProgressPrinter&) = delete;

  void operator()(const SweepProgress& p);

 private:
  std::FILE* out_;
  bool terminal_;
  bool bar_drawn_ = false;
};

}  // namespace swarmnet::sweep
