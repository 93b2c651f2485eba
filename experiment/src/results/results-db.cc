#include "swarmnet/experiment/results/results-db.h"

#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "results/results-schema.h"

namespace swarmnet::results {
namespace {

// SQLite integers are signed 64-bit; a larger count or seed would come back
// negative, so it is refused rather than stored wrong.
int64_t ToInt64(uint64_t v, const char* what, const std::string& path) {
  if (v > static_cast<uint64_t>(std::numeric_limits<int64_t>::max()))
    throw std::runtime_error(path + ": " + what + " = " + std::to_string(v) +
                             " does not fit SQLite's signed 64-bit INTEGER");
  return static_cast<int64_t>(v);
}

uint64_t ToUint64(int64_t v) { return v < 0 ? 0 : static_cast<uint64_t>(v); }

}  // namespace

// A function-try-block: the connection's own constructor (sqlite3_open_v2)
// may throw too, and every failure here is about the file named.
ResultsDb::ResultsDb(std::string path, std::string_view swarmnet_version) try
    : db_(std::move(path)) {
  // A writer waits up to 10 s for another connection's lock (a report
  // reading the file) instead of failing with SQLITE_BUSY at once.
  sqlite3_busy_timeout(db_.Handle(), 10000);
  db_.Exec("PRAGMA foreign_keys = ON");
  Initialise(swarmnet_version);
  // WAL: readers do not block the writer, and a commit is one append, so a
  // killed process leaves the last committed run intact. synchronous=NORMAL
  // is durable against a process crash (only an OS crash may lose the most
  // recent commits, never corrupt the file). https://sqlite.org/wal.html
  SqliteStatement wal(db_, "PRAGMA journal_mode = WAL");
  if (!wal.Step() || wal.Text(0) != "wal") db_.Fail("cannot switch to WAL journal mode");
  db_.Exec("PRAGMA synchronous = NORMAL");
} catch (const std::runtime_error& e) {
  throw ResultsDbOpenError(e.what());
}

int ResultsDb::SchemaVersion() {
  SqliteStatement version(db_, "PRAGMA user_version");
  if (!version.Step()) db_.Fail("cannot read user_version");
  return static_cast<int>(version.Int64(0));
}

void ResultsDb::Initialise(std::string_view swarmnet_version) {
  // IMMEDIATE: two processes creating the same new file serialise here, and
  // the second sees the first's schema.
  SqliteTransaction tx(db_);
  const int version = SchemaVersion();
  if (version == 0) {
    SqliteStatement tables(db_, "SELECT count(*) FROM sqlite_schema");
    tables.Step();
    if (tables.Int64(0) != 0)
      throw std::runtime_error(db_.Path() +
                               ": not a swarmnet results database (it has tables but no "
                               "schema version); use a new file");
    db_.Exec(SchemaSql());
    SqliteStatement meta(db_, "INSERT INTO meta (key, value) VALUES (?1, ?2)");
    meta.Bind(1, std::string_view("schema_version"))
        .Bind(2, std::string_view(std::to_string(kSchemaVersion)))
        .Run();
    meta.Bind(1, std::string_view("swarmnet_version")).Bind(2, swarmnet_version).Run();
    meta.Bind(1, std::string_view("created_at")).Bind(2, std::string_view(UtcNowIso8601())).Run();
    db_.Exec("PRAGMA user_version = " + std::to_string(kSchemaVersion));
  } else if (version > kSchemaVersion) {
    throw std::runtime_error(db_.Path() + ": results schema version " + std::to_string(version) +
                             " was written by a newer swarmnet; this build reads version " +
                             std::to_string(kSchemaVersion) + " (upgrade swarmnet)");
  } else if (version < 1) {
    throw std::runtime_error(db_.Path() + ": unknown results schema version " +
                             std::to_string(version));
  } else {
    {
      SqliteStatement meta(db_, "SELECT value FROM meta WHERE key = 'schema_version'");
      if (!meta.Step() || meta.Text(0) != std::to_string(version))
        throw std::runtime_error(db_.Path() + ": meta.schema_version disagrees with user_version " +
                                 std::to_string(version) + "; the file was altered");
    }
    // Older versions are migrated step by step, in this transaction.
    for (int v = version; v < kSchemaVersion; ++v) db_.Exec(MigrationSql(v));
    if (version < kSchemaVersion) {
      SqliteStatement meta(db_, "UPDATE meta SET value = ?1 WHERE key = 'schema_version'");
      meta.Bind(1, std::string_view(std::to_string(kSchemaVersion))).Run();
      db_.Exec("PRAGMA user_version = " + std::to_string(kSchemaVersion));
    }
  }
  tx.Commit();
}

SqliteStatement& ResultsDb::Statement(std::string_view sql) {
  auto it = statements_.find(sql);
  if (it == statements_.end())
    it = statements_.emplace(std::string(sql), std::make_unique<SqliteStatement>(db_, sql)).first;
  it->second->Reset();  // a use that threw may have left it stepped or bound
  return *it->second;
}

int64_t ResultsDb::WriteRun(const RunRecord& r, std::string_view sweep, std::string_view run_key) {
  const std::string& path = db_.Path();
  SqliteTransaction tx(db_);
  if (!run_key.empty()) {
    SqliteStatement& drop =
        Statement("DELETE FROM runs WHERE sweep = ?1 AND run_key = ?2 AND status = 'failed'");
    drop.Bind(1, sweep).Bind(2, run_key).Run();
  }
  SqliteStatement& run = Statement(
      "INSERT INTO runs (sweep, run_key, scenario, seed, run, algorithm, status, "
      "error, sim_time_s, wall_time_s, events, started_at, swarmnet_version) "
      "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13)");
  run.Bind(1, sweep);
  if (run_key.empty())
    run.BindNull(2);
  else
    run.Bind(2, run_key);
  run.Bind(3, std::string_view(r.scenario))
      .Bind(4, ToInt64(r.seed, "seed", path))
      .Bind(5, ToInt64(r.run, "run", path))
      .Bind(6, std::string_view(r.algorithm))
      .Bind(7, std::string_view(r.status))
      .Bind(8, std::string_view(r.error))
      .Bind(9, r.sim_time_s)
      .Bind(10, r.wall_time_s)
      .Bind(11, ToInt64(r.events, "events", path))
      .Bind(12, std::string_view(r.started_at))
      .Bind(13, std::string_view(r.swarmnet_version));
  if (run.Step()) db_.Fail("unexpected row");
  run.Reset();
  const int64_t id = sqlite3_last_insert_rowid(db_.Handle());

  SqliteStatement& param =
      Statement("INSERT INTO params (run_id, name, value) VALUES (?1, ?2, ?3)");
  for (const auto& [name, value] : r.params)
    param.Bind(1, id).Bind(2, std::string_view(name)).Bind(3, std::string_view(value)).Run();

  SqliteStatement& flow = Statement(
      "INSERT INTO flows (run_id, flow_id, src_node, dst_node, tx_packets, "
      "rx_packets, rx_bytes, mean_delay_s) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)");
  for (const auto& f : r.flows)
    flow.Bind(1, id)
        .Bind(2, int64_t{f.flow_id})
        .Bind(3, int64_t{f.src_node})
        .Bind(4, int64_t{f.dst_node})
        .Bind(5, ToInt64(f.tx_packets, "tx_packets", path))
        .Bind(6, ToInt64(f.rx_packets, "rx_packets", path))
        .Bind(7, ToInt64(f.rx_bytes, "rx_bytes", path))
        .Bind(8, f.mean_delay_s)
        .Run();

  SqliteStatement& snap = Statement(
      "INSERT INTO flow_snapshots (run_id, flow_id, snapshot, t_start_s, t_end_s, "
      "rx_bytes, throughput_bps) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)");
  for (const auto& s : r.flow_snapshots)
    snap.Bind(1, id)
        .Bind(2, int64_t{s.flow_id})
        .Bind(3, int64_t{s.snapshot})
        .Bind(4, s.t_start_s)
        .Bind(5, s.t_end_s)
        .Bind(6, ToInt64(s.rx_bytes, "rx_bytes", path))
        .Bind(7, s.throughput_bps)
        .Run();

  SqliteStatement& traj = Statement(
      "INSERT INTO trajectories (run_id, node, snapshot, t_s, x, y, alive) "
      "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)");
  for (const auto& p : r.trajectories)
    traj.Bind(1, id)
        .Bind(2, int64_t{p.node})
        .Bind(3, int64_t{p.snapshot})
        .Bind(4, p.t_s)
        .Bind(5, p.x)
        .Bind(6, p.y)
        .Bind(7, int64_t{p.alive ? 1 : 0})
        .Run();

  SqliteStatement& event =
      Statement("INSERT INTO vehicle_events (run_id, node, t_s, kind) VALUES (?1, ?2, ?3, ?4)");
  for (const auto& e : r.vehicle_events)
    event.Bind(1, id)
        .Bind(2, int64_t{e.node})
        .Bind(3, e.t_s)
        .Bind(4, std::string_view(e.kind))
        .Run();

  SqliteStatement& stat = Statement(
      "INSERT INTO node_stats (run_id, node, layer, name, value) VALUES (?1, ?2, ?3, ?4, ?5)");
  for (const auto& s : r.node_stats)
    stat.Bind(1, id)
        .Bind(2, int64_t{s.node})
        .Bind(3, std::string_view(s.layer))
        .Bind(4, std::string_view(s.name))
        .Bind(5, s.value)
        .Run();

  SqliteStatement& item = Statement(
      "INSERT INTO world (run_id, kind, id, x, y, radius, geometry) "
      "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)");
  for (const auto& w : r.world)
    item.Bind(1, id)
        .Bind(2, std::string_view(w.kind))
        .Bind(3, int64_t{w.id})
        .Bind(4, w.x)
        .Bind(5, w.y)
        .Bind(6, w.radius)
        .Bind(7, std::string_view(w.geometry))
        .Run();

  SqliteStatement& fault = Statement(
      "INSERT INTO faults (run_id, rule, kind, node, tx, rx, start_s, end_s, "
      "probability, bits, ber, above_fcs, matched, dropped, corrupted, "
      "bits_flipped, downs, ups) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, "
      "?10, ?11, ?12, ?13, ?14, ?15, ?16, ?17, ?18)");
  auto node_or_null = [&](int column, int v) {
    if (v < 0)
      fault.BindNull(column);
    else
      fault.Bind(column, int64_t{v});
  };
  for (const auto& f : r.faults) {
    fault.Bind(1, id).Bind(2, int64_t{f.rule}).Bind(3, std::string_view(f.kind));
    node_or_null(4, f.node);
    node_or_null(5, f.tx);
    node_or_null(6, f.rx);
    fault.Bind(7, f.start_s);
    if (f.end_s < 0)
      fault.BindNull(8);
    else
      fault.Bind(8, f.end_s);
    fault.Bind(9, f.probability)
        .Bind(10, int64_t{f.bits})
        .Bind(11, f.ber)
        .Bind(12, int64_t{f.above_fcs ? 1 : 0})
        .Bind(13, ToInt64(f.matched, "faults.matched", path))
        .Bind(14, ToInt64(f.dropped, "faults.dropped", path))
        .Bind(15, ToInt64(f.corrupted, "faults.corrupted", path))
        .Bind(16, ToInt64(f.bits_flipped, "faults.bits_flipped", path))
        .Bind(17, ToInt64(f.downs, "faults.downs", path))
        .Bind(18, ToInt64(f.ups, "faults.ups", path))
        .Run();
  }

  // Schema version 3: the link graph per snapshot; a run without
  // connectivity.enabled has no rows here.
  if (!r.connectivity.empty()) {
    SqliteStatement& conn = Statement(
        "INSERT INTO connectivity (run_id, snapshot, t_s, nodes, links, "
        "components, largest_component, lambda2, lambda2_weighted, bridges, "
        "articulation_points) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, "
        "?11)");
    for (const auto& c : r.connectivity)
      conn.Bind(1, id)
          .Bind(2, int64_t{c.snapshot})
          .Bind(3, c.t_s)
          .Bind(4, int64_t{c.nodes})
          .Bind(5, int64_t{c.links})
          .Bind(6, int64_t{c.components})
          .Bind(7, int64_t{c.largest_component})
          .Bind(8, c.lambda2)
          .Bind(9, c.lambda2_weighted)
          .Bind(10, int64_t{c.bridges})
          .Bind(11, int64_t{c.articulation_points})
          .Run();
  }
  if (!r.link_snapshots.empty()) {
    SqliteStatement& link = Statement(
        "INSERT INTO link_snapshots (run_id, snapshot, a, b, success_ab, "
        "success_ba, snr_ab_db, snr_ba_db, path_loss_db, obstruction_db, linked, "
        "bridge) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12)");
    for (const auto& l : r.link_snapshots)
      link.Bind(1, id)
          .Bind(2, int64_t{l.snapshot})
          .Bind(3, int64_t{l.a})
          .Bind(4, int64_t{l.b})
          .Bind(5, l.success_ab)
          .Bind(6, l.success_ba)
          .Bind(7, l.snr_ab_db)
          .Bind(8, l.snr_ba_db)
          .Bind(9, l.path_loss_db)
          .Bind(10, l.obstruction_db)
          .Bind(11, int64_t{l.linked ? 1 : 0})
          .Bind(12, int64_t{l.bridge ? 1 : 0})
          .Run();
  }
  if (!r.articulation_points.empty()) {
    SqliteStatement& point =
        Statement("INSERT INTO articulation_points (run_id, snapshot, node) VALUES (?1, ?2, ?3)");
    for (const auto& a : r.articulation_points)
      point.Bind(1, id).Bind(2, int64_t{a.snapshot}).Bind(3, int64_t{a.node}).Run();
  }
  if (!r.route_snapshots.empty()) {
    SqliteStatement& route = Statement(
        "INSERT INTO route_snapshots (run_id, flow_id, snapshot, hops, path) "
        "VALUES (?1, ?2, ?3, ?4, ?5)");
    for (const auto& rt : r.route_snapshots) {
      route.Bind(1, id).Bind(2, int64_t{rt.flow_id}).Bind(3, int64_t{rt.snapshot});
      if (rt.hops < 0)
        route.BindNull(4);
      else
        route.Bind(4, int64_t{rt.hops});
      route.Bind(5, std::string_view(rt.path)).Run();
    }
  }
  SqliteStatement& know = Statement(
      "INSERT INTO knowledge_snapshots (run_id, node, snapshot, known, max_age_s, "
      "mean_age_s) VALUES (?1, ?2, ?3, ?4, ?5, ?6)");
  for (const auto& k : r.knowledge_snapshots)
    know.Bind(1, id)
        .Bind(2, int64_t{k.node})
        .Bind(3, int64_t{k.snapshot})
        .Bind(4, int64_t{k.known})
        .Bind(5, k.max_age_s)
        .Bind(6, k.mean_age_s)
        .Run();

  SqliteStatement& threat = Statement(
      "INSERT INTO threat_snapshots (run_id, threat, snapshot, t_s, x, y) "
      "VALUES (?1, ?2, ?3, ?4, ?5, ?6)");
  for (const auto& t : r.threat_snapshots)
    threat.Bind(1, id)
        .Bind(2, int64_t{t.threat})
        .Bind(3, int64_t{t.snapshot})
        .Bind(4, t.t_s)
        .Bind(5, t.x)
        .Bind(6, t.y)
        .Run();

  SqliteStatement& relay_event = Statement(
      "INSERT INTO relay_events (run_id, t_s, kind, node, x, y) VALUES (?1, ?2, ?3, ?4, ?5, ?6)");
  for (const auto& e : r.relay_events)
    relay_event.Bind(1, id)
        .Bind(2, e.t_s)
        .Bind(3, std::string_view(e.kind))
        .Bind(4, int64_t{e.node})
        .Bind(5, e.x)
        .Bind(6, e.y)
        .Run();
  SqliteStatement& relay_node = Statement(
      "INSERT INTO relay_nodes (run_id, node, altitude_m, flight_distance_m, "
      "airtime_s, frames) VALUES (?1, ?2, ?3, ?4, ?5, ?6)");
  for (const auto& a : r.relay_nodes)
    relay_node.Bind(1, id)
        .Bind(2, int64_t{a.node})
        .Bind(3, a.altitude_m)
        .Bind(4, a.flight_distance_m)
        .Bind(5, a.airtime_s)
        .Bind(6, ToInt64(a.frames, "relay_nodes.frames", path))
        .Run();

  tx.Commit();
  return id;
}

bool ResultsDb::HasCompletedRun(std::string_view sweep, std::string_view run_key) {
  SqliteStatement q(db_, "SELECT 1 FROM runs WHERE sweep = ?1 AND run_key = ?2 AND status = 'ok'");
  q.Bind(1, sweep).Bind(2, run_key);
  return q.Step();
}

std::set<std::string> ResultsDb::KeysWithStatus(std::string_view sweep, std::string_view status) {
  SqliteStatement q(db_,
                    "SELECT run_key FROM runs WHERE sweep = ?1 AND status = ?2 AND run_key IS "
                    "NOT NULL");
  q.Bind(1, sweep).Bind(2, status);
  std::set<std::string> keys;
  while (q.Step()) keys.insert(q.Text(0));
  return keys;
}

std::set<std::string> ResultsDb::CompletedKeys(std::string_view sweep) {
  return KeysWithStatus(sweep, "ok");
}

std::set<std::string> ResultsDb::FailedKeys(std::string_view sweep) {
  return KeysWithStatus(sweep, "failed");
}

std::optional<int64_t> ResultsDb::FindRun(std::string_view sweep, std::string_view run_key) {
  SqliteStatement q(db_, "SELECT run_id FROM runs WHERE sweep = ?1 AND run_key = ?2");
  q.Bind(1, sweep).Bind(2, run_key);
  if (!q.Step()) return std::nullopt;
  return q.Int64(0);
}

std::vector<int64_t> ResultsDb::RunIds(std::string_view sweep) {
  SqliteStatement q(db_, "SELECT run_id FROM runs WHERE sweep = ?1 ORDER BY run_id");
  q.Bind(1, sweep);
  std::vector<int64_t> ids;
  while (q.Step()) ids.push_back(q.Int64(0));
  return ids;
}

RunRecord ResultsDb::ReadRun(int64_t run_id) {
  RunRecord r;
  SqliteStatement run(
      db_,
      "SELECT scenario, seed, run, algorithm, status, error, sim_time_s, "
      "wall_time_s, events, started_at, swarmnet_version FROM runs WHERE run_id = ?1");
  run.Bind(1, run_id);
  if (!run.Step())
    throw std::runtime_error(db_.Path() + ": no run with run_id " + std::to_string(run_id));
  r.scenario = run.Text(0);
  r.seed = ToUint64(run.Int64(1));
  r.run = ToUint64(run.Int64(2));
  r.algorithm = run.Text(3);
  r.status = run.Text(4);
  r.error = run.Text(5);
  r.sim_time_s = run.Real(6);
  r.wall_time_s = run.Real(7);
  r.events = ToUint64(run.Int64(8));
  r.started_at = run.Text(9);
  r.swarmnet_version = run.Text(10);

  // rowid order is insertion order: the order the run reported its rows.
  SqliteStatement param(db_, "SELECT name, value FROM params WHERE run_id = ?1 ORDER BY rowid");
  param.Bind(1, run_id);
  while (param.Step()) r.params.emplace_back(param.Text(0), param.Text(1));

  SqliteStatement flow(db_,
                       "SELECT flow_id, src_node, dst_node, tx_packets, rx_packets, rx_bytes, "
                       "mean_delay_s FROM flows WHERE run_id = ?1 ORDER BY rowid");
  flow.Bind(1, run_id);
  while (flow.Step())
    r.flows.push_back({static_cast<int>(flow.Int64(0)), static_cast<int>(flow.Int64(1)),
                       static_cast<int>(flow.Int64(2)), ToUint64(flow.Int64(3)),
                       ToUint64(flow.Int64(4)), ToUint64(flow.Int64(5)), flow.Real(6)});

  SqliteStatement snap(db_,
                       "SELECT flow_id, snapshot, t_start_s, t_end_s, rx_bytes, throughput_bps "
                       "FROM flow_snapshots WHERE run_id = ?1 ORDER BY rowid");
  snap.Bind(1, run_id);
  while (snap.Step())
    r.flow_snapshots.push_back({static_cast<int>(snap.Int64(0)), static_cast<int>(snap.Int64(1)),
                                snap.Real(2), snap.Real(3), ToUint64(snap.Int64(4)), snap.Real(5)});

  SqliteStatement traj(db_,
                       "SELECT node, snapshot, t_s, x, y, alive FROM trajectories WHERE run_id = "
                       "?1 ORDER BY rowid");
  traj.Bind(1, run_id);
  while (traj.Step())
    r.trajectories.push_back({static_cast<int>(traj.Int64(0)), static_cast<int>(traj.Int64(1)),
                              traj.Real(2), traj.Real(3), traj.Real(4), traj.Int64(5) != 0});

  SqliteStatement event(db_,
                        "SELECT node, t_s, kind FROM vehicle_events WHERE run_id = ?1 ORDER BY "
                        "rowid");
  event.Bind(1, run_id);
  while (event.Step())
    r.vehicle_events.push_back({static_cast<int>(event.Int64(0)), event.Real(1), event.Text(2)});

  SqliteStatement stat(db_,
                       "SELECT node, layer, name, value FROM node_stats WHERE run_id = ?1 ORDER BY "
                       "rowid");
  stat.Bind(1, run_id);
  while (stat.Step())
    r.node_stats.push_back(
        {static_cast<int>(stat.Int64(0)), stat.Text(1), stat.Text(2), stat.Real(3)});

  SqliteStatement item(db_,
                       "SELECT kind, id, x, y, radius, geometry FROM world WHERE run_id = ?1 "
                       "ORDER BY rowid");
  item.Bind(1, run_id);
  while (item.Step())
    r.world.push_back({item.Text(0), static_cast<int>(item.Int64(1)), item.Real(2), item.Real(3),
                       item.Real(4), item.Text(5)});

  SqliteStatement fault(db_,
                        "SELECT rule, kind, node, tx, rx, start_s, end_s, probability, bits, ber, "
                        "above_fcs, matched, dropped, corrupted, bits_flipped, downs, ups "
                        "FROM faults WHERE run_id = ?1 ORDER BY rule");
  fault.Bind(1, run_id);
  auto node_of = [&](int column) {
    return fault.IsNull(column) ? -1 : static_cast<int>(fault.Int64(column));
  };
  while (fault.Step())
    r.faults.push_back({static_cast<int>(fault.Int64(0)), fault.Text(1), node_of(2), node_of(3),
                        node_of(4), fault.Real(5), fault.IsNull(6) ? -1.0 : fault.Real(6),
                        fault.Real(7), static_cast<int>(fault.Int64(8)), fault.Real(9),
                        fault.Int64(10) != 0, ToUint64(fault.Int64(11)), ToUint64(fault.Int64(12)),
                        ToUint64(fault.Int64(13)), ToUint64(fault.Int64(14)),
                        ToUint64(fault.Int64(15)), ToUint64(fault.Int64(16))});

  SqliteStatement conn(db_,
                       "SELECT snapshot, t_s, nodes, links, components, largest_component, "
                       "lambda2, lambda2_weighted, bridges, articulation_points FROM connectivity "
                       "WHERE run_id = ?1 ORDER BY rowid");
  conn.Bind(1, run_id);
  auto int_of = [](SqliteStatement& q, int column) { return static_cast<int>(q.Int64(column)); };
  while (conn.Step())
    r.connectivity.push_back({int_of(conn, 0), conn.Real(1), int_of(conn, 2), int_of(conn, 3),
                              int_of(conn, 4), int_of(conn, 5), conn.Real(6), conn.Real(7),
                              int_of(conn, 8), int_of(conn, 9)});
  SqliteStatement link(db_,
                       "SELECT snapshot, a, b, success_ab, success_ba, snr_ab_db, snr_ba_db, "
                       "path_loss_db, obstruction_db, linked, bridge FROM link_snapshots WHERE "
                       "run_id = ?1 ORDER BY rowid");
  link.Bind(1, run_id);
  while (link.Step())
    r.link_snapshots.push_back({int_of(link, 0), int_of(link, 1), int_of(link, 2), link.Real(3),
                                link.Real(4), link.Real(5), link.Real(6), link.Real(7),
                                link.Real(8), link.Int64(9) != 0, link.Int64(10) != 0});
  SqliteStatement point(db_,
                        "SELECT snapshot, node FROM articulation_points WHERE run_id = ?1 ORDER "
                        "BY rowid");
  point.Bind(1, run_id);
  while (point.Step()) r.articulation_points.push_back({int_of(point, 0), int_of(point, 1)});
  SqliteStatement route(db_,
                        "SELECT flow_id, snapshot, hops, path FROM route_snapshots WHERE run_id = "
                        "?1 ORDER BY rowid");
  route.Bind(1, run_id);
  while (route.Step())
    r.route_snapshots.push_back({int_of(route, 0), int_of(route, 1),
                                 route.IsNull(2) ? -1 : int_of(route, 2), route.Text(3)});
  SqliteStatement know(db_,
                       "SELECT node, snapshot, known, max_age_s, mean_age_s FROM "
                       "knowledge_snapshots WHERE run_id = ?1 ORDER BY rowid");
  know.Bind(1, run_id);
  while (know.Step())
    r.knowledge_snapshots.push_back({static_cast<int>(know.Int64(0)),
                                     static_cast<int>(know.Int64(1)),
                                     static_cast<int>(know.Int64(2)), know.Real(3), know.Real(4)});

  SqliteStatement threat(db_,
                         "SELECT threat, snapshot, t_s, x, y FROM threat_snapshots WHERE run_id = "
                         "?1 ORDER BY rowid");
  threat.Bind(1, run_id);
  while (threat.Step())
    r.threat_snapshots.push_back({static_cast<int>(threat.Int64(0)),
                                  static_cast<int>(threat.Int64(1)), threat.Real(2), threat.Real(3),
                                  threat.Real(4)});
  SqliteStatement relay_event(db_,
                              "SELECT t_s, kind, node, x, y FROM relay_events WHERE run_id = ?1 "
                              "ORDER BY rowid");
  relay_event.Bind(1, run_id);
  while (relay_event.Step())
    r.relay_events.push_back({relay_event.Real(0), relay_event.Text(1),
                              static_cast<int>(relay_event.Int64(2)), relay_event.Real(3),
                              relay_event.Real(4)});
  SqliteStatement relay_node(db_,
                             "SELECT node, altitude_m, flight_distance_m, airtime_s, frames FROM "
                             "relay_nodes WHERE run_id = ?1 ORDER BY node");
  relay_node.Bind(1, run_id);
  while (relay_node.Step())
    r.relay_nodes.push_back({static_cast<int>(relay_node.Int64(0)), relay_node.Real(1),
                             relay_node.Real(2), relay_node.Real(3),
                             ToUint64(relay_node.Int64(4))});
  return r;
}

}  // namespace swarmnet::results
