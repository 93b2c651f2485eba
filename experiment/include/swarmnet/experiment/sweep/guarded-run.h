// One run as a sweep executes it: the user's run function with its
// exceptions turned into a failed record and the record's identity filled
// from the spec, so whatever happens the database gets a row that says so.
#pragma once

#include <functional>
#include <string_view>

#include "swarmnet/experiment/results/run-record.h"

namespace swarmnet::sweep {

using RunFn = std::function<results::RunRecord(const results::RunSpec&)>;

// Calls run_fn(spec). An exception becomes FailedRecord(spec, what()). The
// record then gets seed and run from the spec (they are its identity), the
// spec's scenario and params if it left them empty, the measured wall time
// and start time if it left them unset, and `swarmnet_version` if empty.
results::RunRecord GuardedRun(const results::RunSpec& spec, const RunFn& run_fn,
                              std::string_view swarmnet_version);

}  // namespace swarmnet::sweep
