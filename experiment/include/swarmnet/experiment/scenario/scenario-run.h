// One scenario run as the results database stores it: SwarmResult ->
// RunRecord, and the RunFn a sweep executes (scenario name or file, its
// overrides as --set assignments, seed and run from the spec).
#pragma once

#include <string>
#include <vector>

#include "swarmnet/experiment/results/run-record.h"
#include "swarmnet/experiment/swarm-scenario.h"
#include "swarmnet/experiment/swarm-simulation.h"

namespace swarmnet::scenario {

// `label` is the runs.scenario value (the built-in name or the file path).
results::RunRecord ToRunRecord(const SwarmScenario& scenario, const SwarmResult& result,
                               const std::string& label);

// The scenario a sweep spec stands for: LoadScenario(spec.scenario) with
// every param applied as "name=value" and then spec.seed / spec.run. Throws
// ScenarioError.
SwarmScenario ScenarioForSpec(const results::RunSpec& spec);

// 64-bit FNV-1a of ToToml(scenario), as 16 hex digits: the same resolved
// scenario gives the same digest on every machine and run.
std::string ContentDigest(const SwarmScenario& scenario);

// Runs ScenarioForSpec(spec) to completion.
results::RunRecord RunSpecScenario(const results::RunSpec& spec);

}  // namespace swarmnet::scenario
