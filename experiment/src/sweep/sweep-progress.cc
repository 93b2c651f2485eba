#include "swarmnet/experiment/sweep/sweep-progress.h"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace swarmnet::sweep {

ProgressTracker::ProgressTracker(size_t total, size_t skipped, int workers)
    : total_(total), skipped_(skipped), workers_(std::max(workers, 1)) {}

SweepProgress ProgressTracker::Snapshot() const {
  SweepProgress p;
  p.total = total_;
  p.done = done_;
  p.failed = failed_;
  p.skipped = skipped_;
  p.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  p.mean_wall_s = done_ > 0 ? wall_sum_s_ / static_cast<double>(done_) : 0;
  const size_t remaining = total_ - done_;
  // Parallel workers share the remaining runs; fewer runs than workers
  // leave some idle.
  const auto parallel = static_cast<double>(std::min(remaining, static_cast<size_t>(workers_)));
  p.eta_s = remaining > 0 ? p.mean_wall_s * static_cast<double>(remaining) / parallel : 0;
  return p;
}

SweepProgress ProgressTracker::Start() const { return Snapshot(); }

SweepProgress ProgressTracker::Finished(const results::RunSpec& spec,
                                        const results::RunRecord& record) {
  ++done_;
  if (record.status != "ok") ++failed_;
  if (std::isfinite(record.wall_time_s) && record.wall_time_s > 0)
    wall_sum_s_ += record.wall_time_s;
  SweepProgress p = Snapshot();
  p.last_spec = &spec;
  p.last_record = &record;
  return p;
}

std::string FormatDuration(double seconds) {
  const auto s = static_cast<long long>(std::llround(std::max(seconds, 0.0)));
  char buf[48];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%lldh%02lldm", s / 3600, (s % 3600) / 60);
  else if (s >= 60)
    std::snprintf(buf, sizeof buf, "%lldm%02llds", s / 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%llds", s);
  return buf;
}

namespace {

std::string Tail(const SweepProgress& p) {
  std::string out = "(" + std::to_string(p.failed) + " failed";
  if (p.done < p.total && p.done > 0) out += ", ETA " + FormatDuration(p.eta_s);
  if (p.done == p.total) out += ", " + FormatDuration(p.elapsed_s) + " elapsed";
  return out + ")";
}

}  // namespace

std::string FormatProgressLine(const SweepProgress& p) {
  std::string line = "[" + std::to_string(p.done) + "/" + std::to_string(p.total) + "] ";
  if (p.last_record == nullptr) {
    line += "starting; " + std::to_string(p.skipped) + " already in the database";
    return line;
  }
  line += p.last_record->status + "  " + p.last_spec->Key();
  if (p.last_record->status != "ok") line += ": " + p.last_record->error;
  return line + "  " + Tail(p);
}

std::string FormatProgressBar(const SweepProgress& p, size_t width) {
  std::string text = "  " + std::to_string(p.done) + "/" + std::to_string(p.total);
  if (p.failed > 0) text += "  " + std::to_string(p.failed) + " failed";
  if (p.done < p.total && p.done > 0) text += "  ETA " + FormatDuration(p.eta_s);
  const size_t bar = width > text.size() + 12 ? std::min<size_t>(width - text.size() - 2, 40) : 10;
  const size_t filled = p.total == 0 ? bar : bar * p.done / p.total;
  std::string out = "[" + std::string(filled, '#') + std::string(bar - filled, '-') + "]" + text;
  if (out.size() > width && width > 0) out.resize(width);
  return out;
}

ProgressPrinter::ProgressPrinter(std::FILE* out) : ProgressPrinter(out, isatty(fileno(out)) != 0) {}

ProgressPrinter::ProgressPrinter(std::FILE* out, bool terminal) : out_(out), terminal_(terminal) {}

ProgressPrinter::~ProgressPrinter() {
  if (bar_drawn_) std::fputc('\n', out_);
}

void ProgressPrinter::operator()(const SweepProgress& p) {
  if (!terminal_) {
    std::fprintf(out_, "sweep %s\n", FormatProgressLine(p).c_str());
    std::fflush(out_);
    return;
  }
  size_t width = 80;
  winsize ws{};
  if (ioctl(fileno(out_), TIOCGWINSZ, &ws) == 0 && ws.ws_col > 0) width = ws.ws_col;
  // A failure is worth a line of its own above the bar: it would be gone at
  // the next redraw.
  if (p.last_record != nullptr && p.last_record->status != "ok")
    std::fprintf(out_, "\r\033[Kfailed  %s: %s\n", p.last_spec->Key().c_str(),
                 p.last_record->error.c_str());
  std::fprintf(out_, "\r\033[K%s", FormatProgressBar(p, width - 1).c_str());
  std::fflush(out_);
  bar_drawn_ = true;
}

}  // namespace swarmnet::sweep
