// Merging results databases (`swarmnet merge OUT IN...`): the runs of every
// input are copied into OUT with new run_ids, each child row following its
// run. The tables are found from the schema (every table with a run_id
// column), not from a list, so tables a later schema adds are merged too.
// Rules (docs/CLI.md, "swarmnet merge"):
//  - inputs of an older schema version are migrated in memory (the file is
//    only read); a newer or unknown version, or a table layout that is not
//    the schema's, is refused;
//  - a run is identified by (sweep, run_key); an ad-hoc run (run_key NULL)
//    by its content. The same run twice with the same content is kept once;
//    an ok run replaces a failed one, a failed run never replaces anything;
//    two ok runs that differ are an error;
//  - all of it is one transaction on OUT (a new OUT is written under another
//    name and renamed at the end): an error or a kill leaves OUT as it was;
//  - merging the same inputs again adds nothing.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace swarmnet::results {

// An input that cannot be merged: a file that is not a usable results
// database (missing, not SQLite, unknown or newer schema, altered tables),
// OUT named as an input, or two different completed runs under one key.
// Nothing was written. The command line exits 2 on it.
class MergeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct MergeSummary {
  size_t inputs = 0;
  size_t runs_read = 0;  // runs in all inputs
  size_t added = 0;      // copied into OUT under a key OUT did not have
  size_t identical = 0;  // OUT already had the run with the same content
  size_t replaced = 0;   // an ok run that replaced a failed one in OUT
  size_t not_taken = 0;  // a failed run whose key OUT already had
  bool created = false;  // OUT did not exist before
};

// Merges `inputs` into `out` (created if absent) and returns what it did.
// Throws MergeError for bad input; any other exception is a failure while
// writing, after which OUT is unchanged too.
MergeSummary MergeDatabases(const std::string& out, const std::vector<std::string>& inputs,
                            std::string_view swarmnet_version);

}  // namespace swarmnet::results
