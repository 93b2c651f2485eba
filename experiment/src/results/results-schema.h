// The results database schema, version by version. docs/RESULTS.md describes
// every table and column; change both together and bump kSchemaVersion.
#pragma once

namespace swarmnet::results {

// Stored in PRAGMA user_version and in meta.schema_version. A database with
// a larger number was written by a newer swarmnet and is refused.
// Version 2 added the `faults` table; a version-1 file is migrated on open
// (MigrationSql(1): the table is created, nothing else changes). Version 3
// added the connectivity tables (`link_snapshots`, `connectivity`,
// `articulation_points`, `route_snapshots`), the viewer's
// `knowledge_snapshots` and `threat_snapshots`, and the aerial relays'
// `relay_events` and `relay_nodes` (MigrationSql(2)).
inline constexpr int kSchemaVersion = 3;

// The DDL that creates version kSchemaVersion in an empty database.
const char* SchemaSql();
// The DDL that takes a database from version `from` to from + 1.
const char* MigrationSql(int from);

}  // namespace swarmnet::results
