// Scenario files: TOML <-> SwarmScenario (control/swarm-scenario.h). Every
// field of SwarmScenario has one dotted key (docs/CLI.md lists them all);
// a file starts from the default SwarmScenario or from a built-in
// (`base = "fig2"`), sets what it names, then `--set key=value` overrides
// apply, and finally SwarmScenario::Validate() checks the whole. Every
// problem is a ScenarioError naming file, line, key and what is allowed.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "swarmnet/experiment/swarm-scenario.h"

namespace swarmnet::scenario {

// what() is the whole message: "FILE:LINE: KEY: problem; allowed: ...". For
// a --set override FILE is "--set" and there is no line.
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct BuiltinScenario {
  const char* name;  // "fig2"
  int figure;        // PaperScenario(figure); 0: SwarmWorldScenario(40)
  const char* description;
};

// The built-ins, in listing order (fig2..fig5).
std::vector<BuiltinScenario> BuiltinScenarios();
std::optional<SwarmScenario> FindBuiltin(std::string_view name);

// `name_or_path`: a built-in name or a TOML file. Applies `sets` ("key=value",
// value in TOML syntax, bare words taken as strings) and validates. Throws
// ScenarioError.
SwarmScenario LoadScenario(const std::string& name_or_path,
                           const std::vector<std::string>& sets = {});
// The same for TOML text; `source` names it in messages.
SwarmScenario ParseScenario(std::string_view toml_text, std::string_view source,
                            const std::vector<std::string>& sets = {});
// Applies one "key=value" override (no validation). Throws ScenarioError.
void ApplySet(SwarmScenario& scenario, std::string_view assignment);
// Scenario::Validate(), its message as a ScenarioError naming `source`.
void ValidateScenario(const SwarmScenario& scenario, std::string_view source);

// Every effective parameter as (dotted key, value text), in documentation
// order; list items are key.N.field (N from 0). Numbers in shortest
// round-trip form, times in seconds.
std::vector<std::pair<std::string, std::string>> EffectiveParams(const SwarmScenario& scenario);

// The scenario as a complete TOML file that parses back to the same
// EffectiveParams.
std::string ToToml(const SwarmScenario& scenario);

// "alg1", "alg2-ideal" or "alg2-inband" (the runs.algorithm column).
std::string AlgorithmName(const SwarmScenario& scenario);

// One documented key, for docs and `swarmnet scenarios --keys`.
struct KeyInfo {
  std::string key;      // dotted; list items as key.N.field
  std::string allowed;  // "number >= 0", "80211b | 80211a | 80211g", ...
  std::string help;
};
std::vector<KeyInfo> DocumentedKeys();

}  // namespace swarmnet::scenario
