// swarmnet: the command-line front end to the simulator.
//
//   swarmnet link --from 0,0 --to 20,0 --obstacle 10,0.5,3   # link budget
//   swarmnet run fig2 --set run.duration=20                  # one scenario run
//   swarmnet sweep examples/scenarios/alg-compare.toml -j 2  # a resumable sweep
//   swarmnet merge all.db node1.db node2.db                  # one database from several
//   swarmnet plot results.db --out plots                     # pictures of the latest run
//   swarmnet replay results.db --out run.html                # watch the latest run
//   swarmnet <subcommand> --help
//
// Exit codes: 0 success (and --help), 2 bad command line (unknown subcommand
// or option, malformed or out-of-range value; the message names it), 1 an
// unexpected failure inside the simulator.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "command.h"
#include "link-command.h"
#include "merge-command.h"
#include "plot-command.h"
#include "replay-command.h"
#include "run-command.h"
#include "scenarios-command.h"
#include "sweep-command.h"

namespace {

using swarmnet::cli::CommandEntry;

// One entry per subcommand, in the order --help lists them.
constexpr CommandEntry kCommands[] = {
    {"link",
     "Print the link budget between two points: every loss term, obstacle, SNR and "
     "packet success rate",
     &swarmnet::cli::MakeLinkCommand},
    {"run",
     "Run one scenario (built-in or TOML file), print a summary and record it in the results "
     "database",
     &swarmnet::cli::MakeRunCommand},
    {"sweep", "Run a parameter sweep (resumable; local workers or MPI) into the results database",
     &swarmnet::cli::MakeSweepCommand},
    {"merge", "Merge results databases (one per cluster node, say) into one; same runs kept once",
     &swarmnet::cli::MakeMergeCommand},
    {"scenarios", "List the built-in scenarios, print one as TOML, or list every scenario key",
     &swarmnet::cli::MakeScenariosCommand},
    {"plot", "Plot a run (trajectories, throughput) or a sweep (metric vs parameter, 95% CI)",
     &swarmnet::cli::MakePlotCommand},
    {"replay",
     "Write a self-contained HTML page that animates a recorded run (or an index of a sweep's "
     "runs)",
     &swarmnet::cli::MakeReplayCommand},
};

std::string SubcommandNames() {
  std::string names;
  for (const CommandEntry& entry : kCommands)
    names += (names.empty() ? "" : ", ") + std::string(entry.name);
  return names;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"swarmnet: packet-level network simulator for potential-field vehicle swarms",
               "swarmnet"};
  // At most one; "none" is reported below. (With require_subcommand(1) CLI11
  // would say "A subcommand is required" for a misspelt one instead of naming it.)
  app.require_subcommand(0, 1);

  struct Selected {
    const CommandEntry* entry;
    CLI::App* app;
    std::unique_ptr<swarmnet::cli::Command> command;
  };
  std::vector<Selected> commands;
  for (const CommandEntry& entry : kCommands) {
    auto command = entry.make();
    CLI::App* sub = app.add_subcommand(entry.name, entry.summary);
    command->Configure(*sub);
    commands.push_back({&entry, sub, std::move(command)});
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ExtrasError& e) {
    if (!app.get_subcommands().empty()) return app.exit(e) == 0 ? 0 : 2;
    // Not inside a subcommand: a misspelt subcommand or an option swarmnet
    // itself does not have.
    std::fprintf(stderr,
                 "swarmnet: unknown subcommand or option: %s\nSubcommands: %s. Run with --help "
                 "for more information.\n",
                 e.what(), SubcommandNames().c_str());
    return 2;
  } catch (const CLI::ParseError& e) {
    // CLI11 uses its own codes (105 for a validation error, ...); the contract
    // of every swarmnet program is 2 for any bad command line.
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }

  for (Selected& s : commands) {
    if (!s.app->parsed()) continue;
    try {
      return s.command->Run();
    } catch (const swarmnet::cli::UsageError& e) {
      std::fprintf(stderr, "swarmnet %s: error: %s\nRun with --help for more information.\n",
                   s.entry->name, e.what());
      return 2;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "swarmnet %s: internal error: %s\n", s.entry->name, e.what());
      return 1;
    }
  }
  std::fprintf(stderr,
               "swarmnet: a subcommand is required: %s\nRun with --help for more information.\n",
               SubcommandNames().c_str());
  return 2;
}
