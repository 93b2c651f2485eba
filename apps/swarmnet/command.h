// One `swarmnet <name>` subcommand. main.cc holds a table of factories, so a
// new subcommand is one <name>-command.cc implementing this interface plus one
// table entry.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <stdexcept>

namespace swarmnet::cli {

// Input that parsed but cannot be used (options that contradict each other, a
// zero-length link): printed as "swarmnet <name>: error: <what>", exit 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Command {
 public:
  virtual ~Command() = default;
  // Declares the options on the subcommand's `app`, bound to members of this
  // object, which outlives the parse.
  virtual void Configure(CLI::App& app) = 0;
  // Runs once the command line has parsed; returns the exit code. Throws
  // UsageError for bad input that CLI11 could not see.
  virtual int Run() = 0;
};

struct CommandEntry {
  const char* name;
  const char* summary;
  std::unique_ptr<Command> (*make)();
};

}  // namespace swarmnet::cli
