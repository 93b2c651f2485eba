// The results database schema, version by version. docs/RESULTS.md describes
// every table and column; change both together and bump kSchemaVersion.
#pragma once

namespace swarmnet::results {

// Stored in PRAGMA user_version and in meta.schema_version. A database with
// a larger number was written by a newer swarmnet and is refused.
inline constexpr int kSchemaVersion = 1;

// The DDL that creates version kSchemaVersion in an empty database.
const char* SchemaSql();

}  // namespace swarmnet::results
