#include "results/results-schema.h"

#include <string>

namespace swarmnet::results {

// AUTOINCREMENT: a run_id is never reused, even after a failed run is
// replaced, so a run_id quoted in a report keeps meaning one run. Child rows reference runs(run_id)
// ON DELETE CASCADE, so replacing a failed run (--retry-failed) is one DELETE of its runs row. The
// UNIQUE constraints are the natural keys of each table: they catch a run that reports the same
// flow or snapshot twice, and that error rolls the whole run back. Units are
// in the column names (_s seconds, _bps bit/s, x/y metres).
namespace {

// Version 2: the fault rules a run injected and what each did.
constexpr const char* kFaultsSql = R"sql(
CREATE TABLE faults (
  run_id       INTEGER NOT NULL REFERENCES runs (run_id) ON DELETE CASCADE,
  rule         INTEGER NOT NULL,
  kind         TEXT NOT NULL,
  node         INTEGER,
  tx           INTEGER,
  rx           INTEGER,
  start_s      REAL NOT NULL,
  end_s        REAL,
  probability  REAL,
  bits         INTEGER,
  ber          REAL,
  above_fcs    INTEGER NOT NULL CHECK (above_fcs IN (0, 1)),
  matched      INTEGER NOT NULL,
  dropped      INTEGER NOT NULL,
  corrupted    INTEGER NOT NULL,
  bits_flipped INTEGER NOT NULL,
  downs        INTEGER NOT NULL,
  ups          INTEGER NOT NULL,
  UNIQUE (run_id, rule)
);
)sql";

// Version 3: the link graph on every snapshot (docs/models/connectivity.md).
constexpr const char* kConnectivitySql = R"sql(
CREATE TABLE link_snapshots (
  run_id         INTEGER NOT NULL REFERENCES runs (run_id) ON DELETE CASCADE,
  snapshot       INTEGER NOT NULL,
  a              INTEGER NOT NULL,
  b              INTEGER NOT NULL CHECK (a < b),
  success_ab     REAL,
  success_ba     REAL,
  snr_ab_db      REAL,
  snr_ba_db      REAL,
  path_loss_db   REAL,
  obstruction_db REAL,
  linked         INTEGER NOT NULL CHECK (linked IN (0, 1)),
  bridge         INTEGER NOT NULL CHECK (bridge IN (0, 1)),
  UNIQUE (run_id, snapshot, a, b)
);
CREATE TABLE connectivity (
  run_id              INTEGER NOT NULL REFERENCES runs (run_id) ON DELETE CASCADE,
  snapshot            INTEGER NOT NULL,
  t_s                 REAL NOT NULL,
  nodes               INTEGER NOT NULL,
  links               INTEGER NOT NULL,
  components          INTEGER NOT NULL,
  largest_component   INTEGER NOT NULL,
  lambda2             REAL,
  lambda2_weighted    REAL,
  bridges             INTEGER NOT NULL,
  articulation_points INTEGER NOT NULL,
  UNIQUE (run_id, snapshot)
);
CREATE TABLE articulation_points (
  run_id   INTEGER NOT NULL REFERENCES runs (run_id) ON DELETE CASCADE,
  snapshot INTEGER NOT NULL,
  node     INTEGER NOT NULL,
  UNIQUE (run_id, snapshot, node)
);
CREATE TABLE route_snapshots (
  run_id   INTEGER NOT NULL REFERENCES runs (run_id) ON DELETE CASCADE,
  flow_id  INTEGER NOT NULL,
  snapshot INTEGER NOT NULL,
  hops     INTEGER,
  path     TEXT NOT NULL DEFAULT '',
  UNIQUE (run_id, flow_id, snapshot)
);
)sql";

// Version 3 (the "viewer" part): what each vehicle knew under Algorithm 2 at
// each snapshot, and where each threat was, so a replay does not have to
// re-derive orbits whose speed changes at random.
constexpr const char* kViewerSql = R"sql(
CREATE TABLE knowledge_snapshots (
  run_id     INTEGER NOT NULL REFERENCES runs (run_id) ON DELETE CASCADE,
  node       INTEGER NOT NULL,
  snapshot   INTEGER NOT NULL,
  known      INTEGER NOT NULL,
  max_age_s  REAL,
  mean_age_s REAL,
  UNIQUE (run_id, node, snapshot)
);
CREATE INDEX knowledge_snapshots_run_id ON knowledge_snapshots (run_id);
CREATE TABLE threat_snapshots (
  run_id   INTEGER NOT NULL REFERENCES runs (run_id) ON DELETE CASCADE,
  threat   INTEGER NOT NULL,
  snapshot INTEGER NOT NULL,
  t_s      REAL NOT NULL,
  x        REAL,
  y        REAL,
  UNIQUE (run_id, threat, snapshot)
);
CREATE INDEX threat_snapshots_run_id ON threat_snapshots (run_id);
)sql";

// Version 3 (issue #15, aerial relays): what the command center and the
// vehicles did, and each AV node.
constexpr const char* kRelaysSql = R"sql(
CREATE TABLE relay_events (
  run_id INTEGER NOT NULL REFERENCES runs (run_id) ON DELETE CASCADE,
  t_s    REAL NOT NULL,
  kind   TEXT NOT NULL CHECK (kind IN ('dispatch', 'recall', 'request', 'ack', 'lost')),
  node   INTEGER NOT NULL,
  x      REAL,
  y      REAL
);
CREATE INDEX relay_events_run_id ON relay_events (run_id);
CREATE TABLE relay_nodes (
  run_id            INTEGER NOT NULL REFERENCES runs (run_id) ON DELETE CASCADE,
  node              INTEGER NOT NULL,
  altitude_m        REAL NOT NULL,
  flight_distance_m REAL NOT NULL,
  airtime_s         REAL NOT NULL,
  frames            INTEGER NOT NULL,
  UNIQUE (run_id, node)
);
)sql";

constexpr const char* kVersion1Sql = R"sql(
CREATE TABLE meta (
  key   TEXT PRIMARY KEY,
  value TEXT NOT NULL
);
CREATE TABLE runs (
  run_id           INTEGER PRIMARY KEY AUTOINCREMENT,
  sweep            TEXT NOT NULL DEFAULT '',
  run_key          TEXT,
  scenario         TEXT NOT NULL,
  seed             INTEGER NOT NULL,
  run              INTEGER NOT NULL,
  algorithm        TEXT NOT NULL DEFAULT '',
  status           TEXT NOT NULL CHECK (status IN ('ok', 'failed')),
  error            TEXT NOT NULL DEFAULT '',
  sim_time_s       REAL,
  wall_time_s      REAL,
  events           INTEGER,
  started_at       TEXT,
  swarmnet_version TEXT
);
CREATE UNIQUE INDEX runs_sweep_run_key ON runs (sweep, run_key);
CREATE INDEX runs_scenario ON runs (scenario);
CREATE TABLE params (
  run_id INTEGER NOT NULL REFERENCES runs (run_id) ON DELETE CASCADE,
  name   TEXT NOT NULL,
  value  TEXT NOT NULL,
  UNIQUE (run_id, name)
);
CREATE INDEX params_run_id ON params (run_id);
CREATE INDEX params_name_value ON params (name, value);
CREATE TABLE flows (
  run_id       INTEGER NOT NULL REFERENCES runs (run_id) ON DELETE CASCADE,
  flow_id      INTEGER NOT NULL,
  src_node     INTEGER NOT NULL,
  dst_node     INTEGER NOT NULL,
  tx_packets   INTEGER NOT NULL,
  rx_packets   INTEGER NOT NULL,
  rx_bytes     INTEGER NOT NULL,
  mean_delay_s REAL,
  UNIQUE (run_id, flow_id)
);
CREATE INDEX flows_run_id ON flows (run_id);
CREATE TABLE flow_snapshots (
  run_id         INTEGER NOT NULL REFERENCES runs (run_id) ON DELETE CASCADE,
  flow_id        INTEGER NOT NULL,
  snapshot       INTEGER NOT NULL,
  t_start_s      REAL NOT NULL,
  t_end_s        REAL NOT NULL CHECK (t_end_s >= t_start_s),
  rx_bytes       INTEGER NOT NULL,
  throughput_bps REAL,
  UNIQUE (run_id, flow_id, snapshot)
);
CREATE INDEX flow_snapshots_run_id ON flow_snapshots (run_id);
CREATE TABLE trajectories (
  run_id   INTEGER NOT NULL REFERENCES runs (run_id) ON DELETE CASCADE,
  node     INTEGER NOT NULL,
  snapshot INTEGER NOT NULL,
  t_s      REAL NOT NULL,
  x        REAL,
  y        REAL,
  alive    INTEGER NOT NULL CHECK (alive IN (0, 1)),
  UNIQUE (run_id, node, snapshot)
);
CREATE INDEX trajectories_run_id ON trajectories (run_id);
CREATE TABLE vehicle_events (
  run_id INTEGER NOT NULL REFERENCES runs (run_id) ON DELETE CASCADE,
  node   INTEGER NOT NULL,
  t_s    REAL NOT NULL,
  kind   TEXT NOT NULL
);
CREATE INDEX vehicle_events_run_id ON vehicle_events (run_id);
CREATE TABLE node_stats (
  run_id INTEGER NOT NULL REFERENCES runs (run_id) ON DELETE CASCADE,
  node   INTEGER NOT NULL,
  layer  TEXT NOT NULL,
  name   TEXT NOT NULL,
  value  REAL,
  UNIQUE (run_id, node, layer, name)
);
CREATE INDEX node_stats_run_id ON node_stats (run_id);
CREATE TABLE world (
  run_id   INTEGER NOT NULL REFERENCES runs (run_id) ON DELETE CASCADE,
  kind     TEXT NOT NULL,
  id       INTEGER NOT NULL,
  x        REAL,
  y        REAL,
  radius   REAL,
  geometry TEXT NOT NULL DEFAULT ''
);
CREATE INDEX world_run_id ON world (run_id);
)sql";

}  // namespace

const char* SchemaSql() {
  static const std::string sql =
      std::string(kVersion1Sql) + kFaultsSql + kConnectivitySql + kViewerSql + kRelaysSql;
  return sql.c_str();
}

const char* MigrationSql(int from) {
  if (from == 1) return kFaultsSql;
  if (from == 2) {
    static const std::string v3 = std::string(kConnectivitySql) + kViewerSql + kRelaysSql;
    return v3.c_str();
  }
  return nullptr;
}

}  // namespace swarmnet::results
