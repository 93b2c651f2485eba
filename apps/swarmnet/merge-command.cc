// `swarmnet merge OUT IN...`: the runs of several results databases (one per
// cluster node, say) into one, with new run_ids; the rules are in
// swarmnet/experiment/results/results-merge.h and docs/CLI.md.
#include "merge-command.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>
#include <vector>

#include "swarmnet/experiment/results/results-merge.h"
#include "swarmnet/experiment/version.h"

namespace swarmnet::cli {
namespace {

class MergeCommand final : public Command {
 public:
  void Configure(CLI::App& app) override {
    app.footer(
        "Copies every run of the inputs into OUT (created if missing) with new run_ids. A run\n"
        "is identified by (sweep, run_key): the same run twice is kept once, an ok run replaces\n"
        "a failed one, two different completed runs are an error (exit 2, OUT unchanged).\n"
        "One transaction: an error or a kill leaves OUT as it was; merging again adds nothing.\n"
        "Examples:\n"
        "  swarmnet merge all.db node1.db node2.db node3.db\n"
        "  swarmnet merge all.db results-*.db");
    app.add_option("out", out_, "output results database (created if missing)")->required();
    app.add_option("inputs", inputs_, "input results databases (read only)")->required();
  }

  int Run() override {
    results::MergeSummary s;
    try {
      s = results::MergeDatabases(out_, inputs_, SwarmnetVersion());
    } catch (const results::MergeError& e) {
      throw UsageError(e.what());
    }
    std::printf(
        "merge: %zu runs in %zu input%s: %zu added, %zu already in %s (identical), %zu failed "
        "replaced by ok, %zu failed not taken; results in %s%s\n",
        s.runs_read, s.inputs, s.inputs == 1 ? "" : "s", s.added, s.identical, out_.c_str(),
        s.replaced, s.not_taken, out_.c_str(), s.created ? " (new)" : "");
    return 0;
  }

 private:
  std::string out_;
  std::vector<std::string> inputs_;
};

}  // namespace

std::unique_ptr<Command> MakeMergeCommand() { return std::make_unique<MergeCommand>(); }

}  // namespace swarmnet::cli
