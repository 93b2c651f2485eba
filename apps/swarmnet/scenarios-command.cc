// `swarmnet scenarios`: the built-in scenarios, one line each; --show prints
// one (or a file, after --set overrides) as a complete TOML scenario file;
// --keys lists every scenario key with what it allows.
#include "scenarios-command.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>
#include <vector>

#include "swarmnet/experiment/scenario/scenario-file.h"

namespace swarmnet::cli {
namespace {

class ScenariosCommand final : public Command {
 public:
  void Configure(CLI::App& app) override {
    app.footer(
        "Examples:\n"
        "  swarmnet scenarios                       # list the built-ins\n"
        "  swarmnet scenarios --show fig2 > my.toml # a complete, editable scenario file\n"
        "  swarmnet scenarios --show my.toml --set run.duration=10\n"
        "  swarmnet scenarios --keys                # every key, what it allows");
    app.add_option("--show", show_, "print this built-in or file as TOML")->type_name("NAME");
    app.add_option("--set", sets_, "override a key before --show")->type_name("KEY=VALUE");
    app.add_flag("--keys", keys_, "list every scenario key");
  }

  int Run() override {
    if (keys_) {
      for (const auto& k : scenario::DocumentedKeys()) {
        std::printf("%-42s %-40s %s\n", k.key.c_str(), k.allowed.c_str(), k.help.c_str());
      }
      return 0;
    }
    if (!show_.empty()) {
      try {
        std::fputs(scenario::ToToml(scenario::LoadScenario(show_, sets_)).c_str(), stdout);
      } catch (const scenario::ScenarioError& e) {
        throw UsageError(e.what());
      }
      return 0;
    }
    if (!sets_.empty()) throw UsageError("--set needs --show");
    for (const auto& b : scenario::BuiltinScenarios()) {
      std::printf("%-6s %s\n", b.name, b.description);
    }
    return 0;
  }

 private:
  std::string show_;
  std::vector<std::string> sets_;
  bool keys_ = false;
};

}  // namespace

std::unique_ptr<Command> MakeScenariosCommand() { return std::make_unique<ScenariosCommand>(); }

}  // namespace swarmnet::cli
