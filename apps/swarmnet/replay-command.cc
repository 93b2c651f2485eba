// `swarmnet replay`: one self-contained HTML page that animates a recorded
// run (docs/VIEWER.md). The page is the viewer of viewer/ (HTML, CSS and
// JavaScript embedded into this program at build time) with the run's data
// inlined as one JSON document. Bulky per-snapshot arrays travel as base64
// of little-endian typed arrays (positions in integer centimetres), so a
// 1 000-vehicle run stays a file a browser opens at once. Tables of schema
// version 3 that a run does not have (link_snapshots, connectivity,
// articulation_points, route_snapshots) are left out, and the page hides
// their layers.
#include "replay-command.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "open-results.h"
#include "swarmnet/experiment/results/results-db.h"
#include "swarmnet/experiment/version.h"

namespace swarmnet::cli {
namespace assets {
extern const char kViewerHtml[];
extern const char kViewerCss[];
extern const char kViewerJs[];
extern const char kSweepHtml[];
}  // namespace assets

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using results::RunRecord;
using results::SqliteStatement;

// An absent position (a NULL x/y, a snapshot a node has no row for).
constexpr int32_t kNoPosition = std::numeric_limits<int32_t>::min();

std::string Base64(const void* data, size_t size) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* p = static_cast<const unsigned char*>(data);
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < size; i += 3) {
    const uint32_t v = (uint32_t{p[i]} << 16) | (uint32_t{p[i + 1]} << 8) | p[i + 2];
    out += kAlphabet[v >> 18];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  if (i < size) {
    uint32_t v = uint32_t{p[i]} << 16;
    if (i + 1 < size) v |= uint32_t{p[i + 1]} << 8;
    out += kAlphabet[v >> 18];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < size ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

// The typed arrays are written little-endian, the byte order of every
// platform a browser runs on; a big-endian build would have to swap here.
static_assert(std::endian::native == std::endian::little,
              "replay's typed arrays are little-endian");

template <typename T>
std::string Encode(const std::vector<T>& v) {
  return Base64(v.data(), v.size() * sizeof(T));
}

int32_t Centimetres(double metres) {
  if (!std::isfinite(metres)) return kNoPosition;
  return static_cast<int32_t>(std::lround(metres * 100.0));
}

// A JSON number, or null for NaN / infinity (JSON has neither).
json Num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

bool HasTable(results::ResultsDb& db, const char* name) {
  SqliteStatement q(db.Connection(),
                    "SELECT 1 FROM sqlite_schema WHERE type = 'table' AND name = ?1");
  q.Bind(1, std::string_view(name));
  return q.Step();
}

// "[1.5, -2]" / "1.5,-2" -> the numbers in it.
std::vector<double> NumbersIn(const std::string& text) {
  std::vector<double> out;
  std::string clean = text;
  for (char& c : clean) {
    if (c == '[' || c == ']' || c == ',' || c == '(' || c == ')') c = ' ';
  }
  std::stringstream ss(clean);
  for (double x = 0; ss >> x;) out.push_back(x);
  return out;
}

// "POLYGON((x y, x y, ...))" -> [[x, y], ...]; empty if not that shape.
json WktPolygon(const std::string& wkt) {
  json out = json::array();
  const size_t open = wkt.find("((");
  const size_t close = wkt.find("))");
  if (open == std::string::npos || close == std::string::npos) return out;
  std::stringstream ss(wkt.substr(open + 2, close - open - 2));
  for (std::string pair; std::getline(ss, pair, ',');) {
    std::stringstream ps(pair);
    double x = 0, y = 0;
    if (ps >> x >> y) out.push_back({x, y});
  }
  return out;
}

std::string HtmlEscaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// Text inside <script>: "</" would end the element early (and "<!--" can
// change how the rest is parsed). The data is JSON, where '<' occurs only in
// strings, so every '<' becomes the escape \u003c there; the viewer's own
// script only needs "</" written as "<\/" (it has it in string literals only).
std::string JsonInScript(const std::string& json_text) {
  std::string out;
  out.reserve(json_text.size());
  for (char c : json_text) {
    if (c == '<')
      out += "\\u003c";
    else
      out += c;
  }
  return out;
}

std::string ScriptSafe(std::string text) {
  for (size_t at = 0; (at = text.find("</", at)) != std::string::npos; at += 3)
    text.replace(at, 2, "<\\/");
  return text;
}

// `page` with each marker replaced by its text. The markers are looked up in
// the template only, so a marker-like string inside a filled-in text (a
// scenario name, the data) is never replaced.
std::string Fill(const std::string& page, std::vector<std::pair<std::string, std::string>> fills) {
  std::vector<std::tuple<size_t, size_t, const std::string*>> at;
  for (const auto& [marker, text] : fills) {
    const size_t where = page.find(marker);
    if (where == std::string::npos || page.find(marker, where + 1) != std::string::npos)
      throw std::logic_error("viewer template must hold the marker " + marker + " exactly once");
    at.emplace_back(where, marker.size(), &text);
  }
  std::sort(at.begin(), at.end());
  std::string out;
  size_t from = 0;
  for (const auto& [where, size, text] : at) {
    out.append(page, from, where - from);
    out += *text;
    from = where + size;
  }
  out.append(page, from, std::string::npos);
  return out;
}

std::string ParamValue(const RunRecord& r, const std::string& name) {
  for (const auto& [key, value] : r.params) {
    if (key == name) return value;
  }
  return "";
}

// Rows with a snapshot, x and y (trajectories, threat_snapshots) as the
// Int32 [S][M][2] grid of centimetres the page reads; `slot` gives a row's
// index in 0..M-1 (its node or threat); rows outside the grid are skipped,
// slots without a row are kNoPosition.
template <typename Row, typename Slot>
std::vector<int32_t> PositionGrid(const std::vector<Row>& rows, size_t S, size_t M, Slot slot) {
  std::vector<int32_t> grid(S * M * 2, kNoPosition);
  for (const Row& p : rows) {
    const auto i = slot(p);
    if (p.snapshot < 0 || static_cast<size_t>(p.snapshot) >= S || i < 0 ||
        static_cast<size_t>(i) >= M)
      continue;
    const size_t at = (static_cast<size_t>(p.snapshot) * M + static_cast<size_t>(i)) * 2;
    grid[at] = Centimetres(p.x);
    grid[at + 1] = Centimetres(p.y);
  }
  return grid;
}

// One link_snapshots row, in (snapshot, a, b) order.
struct LinkRow {
  int64_t a = 0, b = 0;
  // success a->b, b->a, SNR a->b, b->a, path loss, obstruction (NaN = NULL)
  std::array<double, 6> values{};
  uint8_t flags = 0;  // bit 0 linked, bit 1 bridge
};

void PutVarint(std::vector<uint8_t>& out, uint64_t v) {
  for (; v >= 128; v >>= 7) out.push_back(static_cast<uint8_t>((v & 127) | 128));
  out.push_back(static_cast<uint8_t>(v));
}

// The links as one byte stream (docs/VIEWER.md, "The page's data"): per
// row, in (snapshot, a, b) order, the pair id a * id_base + b as a LEB128
// varint of its difference to the previous row's (at each snapshot's start
// the previous id counts as -1), a flags byte, then the six values
// quantised to 8 bits on their own range in the run (q = round((v - min) /
// step), step = (max - min) / 254, 255 = NULL), leaving out success b->a
// and SNR b->a when they equal a->b's (flags bits 2, 3) and an obstruction
// of quantum 0 (bit 4); a row whose flags and quantised values are those of
// the same pair one snapshot earlier is its id and the flags byte 32 only.
json EncodeLinks(const std::vector<LinkRow>& rows, const std::vector<int32_t>& per_snapshot) {
  int64_t id_base = 1;
  bool valid_ids = true;
  for (const LinkRow& r : rows) {
    id_base = std::max({id_base, r.a + 1, r.b + 1});
    valid_ids = valid_ids && r.a >= 0 && r.b >= 0;
  }
  // Exact in a JavaScript number (2^53) for any id below 2^26.
  if (!valid_ids || id_base >= (int64_t{1} << 26))
    throw std::runtime_error("link_snapshots: node ids outside 0 .. 2^26 - 1");
  std::array<double, 6> lo, step;
  for (size_t c = 0; c < 6; ++c) {
    double mn = std::numeric_limits<double>::infinity(), mx = -mn;
    for (const LinkRow& r : rows) {
      if (std::isfinite(r.values[c])) {
        mn = std::min(mn, r.values[c]);
        mx = std::max(mx, r.values[c]);
      }
    }
    lo[c] = std::isfinite(mn) ? mn : 0.0;
    step[c] = std::isfinite(mn) && mx > mn ? (mx - mn) / 254.0 : 1.0;
  }
  const auto quantum = [&](size_t c, double v) -> uint8_t {
    if (!std::isfinite(v)) return 255;
    return static_cast<uint8_t>(std::clamp(std::lround((v - lo[c]) / step[c]), 0L, 254L));
  };
  std::vector<uint8_t> stream;
  stream.reserve(rows.size() * 7);
  std::vector<int32_t> offsets(per_snapshot.size() + 1, 0);
  for (size_t k = 0; k < per_snapshot.size(); ++k) offsets[k + 1] = offsets[k] + per_snapshot[k];
  // Each row quantised, to compare with the same pair one snapshot earlier.
  struct Quantised {
    int64_t id;
    uint8_t flags;
    std::array<uint8_t, 6> q;
  };
  std::vector<Quantised> quantised(rows.size());
  for (size_t l = 0; l < rows.size(); ++l) {
    quantised[l].id = rows[l].a * id_base + rows[l].b;
    quantised[l].flags = rows[l].flags;
    for (size_t c = 0; c < 6; ++c) quantised[l].q[c] = quantum(c, rows[l].values[c]);
  }
  for (size_t k = 0; k < per_snapshot.size(); ++k) {
    int64_t prev = -1;
    // The previous snapshot's rows, walked along in id order.
    size_t j = k > 0 ? static_cast<size_t>(offsets[k - 1]) : 0;
    const size_t j_end = k > 0 ? static_cast<size_t>(offsets[k]) : 0;
    for (size_t l = static_cast<size_t>(offsets[k]); l < static_cast<size_t>(offsets[k + 1]); ++l) {
      const Quantised& r = quantised[l];
      PutVarint(stream, static_cast<uint64_t>(r.id - prev));
      prev = r.id;
      while (j < j_end && quantised[j].id < r.id) ++j;
      if (j < j_end && quantised[j].id == r.id && quantised[j].flags == r.flags &&
          quantised[j].q == r.q) {
        stream.push_back(static_cast<uint8_t>(32));  // as one snapshot earlier
        continue;
      }
      const auto& qv = r.q;
      const bool same_success = qv[1] == qv[0], same_snr = qv[3] == qv[2],
                 no_obstruction = qv[5] == 0;
      stream.push_back(static_cast<uint8_t>(r.flags | (same_success ? 4 : 0) | (same_snr ? 8 : 0) |
                                            (no_obstruction ? 16 : 0)));
      stream.push_back(qv[0]);
      if (!same_success) stream.push_back(qv[1]);
      stream.push_back(qv[2]);
      if (!same_snr) stream.push_back(qv[3]);
      stream.push_back(qv[4]);
      if (!no_obstruction) stream.push_back(qv[5]);
    }
  }
  json lo_json = json::array(), step_json = json::array();
  for (size_t c = 0; c < 6; ++c) {
    lo_json.push_back(lo[c]);
    step_json.push_back(step[c]);
  }
  return {{"count", rows.size()},      {"offsets", Encode(offsets)},   {"id_base", id_base},
          {"min", std::move(lo_json)}, {"step", std::move(step_json)}, {"stream", Encode(stream)}};
}

// Everything the page shows of run `run_id`, as one JSON document.
json RunData(results::ResultsDb& db, int64_t run_id, const RunRecord& r) {
  json d;
  d["format"] = 2;
  d["run"] = {{"run_id", run_id},
              {"scenario", r.scenario},
              {"algorithm", r.algorithm},
              {"seed", r.seed},
              {"run", r.run},
              {"sim_time_s", Num(r.sim_time_s)},
              {"events", r.events},
              {"swarmnet_version", r.swarmnet_version},
              {"db", db.Path()}};
  json params = json::array();
  for (const auto& [name, value] : r.params) params.push_back({name, value});
  d["params"] = std::move(params);

  // --- snapshots and vehicles (trajectories) ---
  int snapshots = 0, vehicles = 0;
  for (const auto& p : r.trajectories) {
    snapshots = std::max(snapshots, p.snapshot + 1);
    vehicles = std::max(vehicles, p.node + 1);
  }
  const auto S = static_cast<size_t>(snapshots), N = static_cast<size_t>(vehicles);
  std::vector<double> times(S, std::numeric_limits<double>::quiet_NaN());
  const std::vector<int32_t> pos =
      PositionGrid(r.trajectories, S, N, [](const auto& p) { return p.node; });
  std::vector<uint8_t> alive(S * N, 0);
  for (const auto& p : r.trajectories) {
    if (p.node < 0 || p.snapshot < 0) continue;
    const size_t k = static_cast<size_t>(p.snapshot), i = static_cast<size_t>(p.node);
    times[k] = p.t_s;
    alive[k * N + i] = p.alive ? 1 : 0;
  }
  json t = json::array();
  for (double v : times) t.push_back(Num(v));
  d["times"] = std::move(t);
  d["snapshot_s"] = Num(std::atof(ParamValue(r, "run.snapshot").c_str()));
  d["vehicles"] = vehicles;
  d["positions_cm"] = Encode(pos);
  d["alive"] = Encode(alive);

  json events = json::array();
  for (const auto& e : r.vehicle_events) events.push_back({e.node, Num(e.t_s), e.kind});
  d["events"] = std::move(events);

  // --- world ---
  json obstacles = json::array(), orbits = json::array(), targets = json::array(),
       starts = json::array();
  for (const auto& w : r.world) {
    if (w.kind == "obstacle") {
      obstacles.push_back({{"id", w.id},
                           {"x", Num(w.x)},
                           {"y", Num(w.y)},
                           {"r", Num(w.radius)},
                           {"polygon", WktPolygon(w.geometry)}});
    } else if (w.kind == "threat_orbit") {
      orbits.push_back({{"id", w.id}, {"x", Num(w.x)}, {"y", Num(w.y)}, {"r", Num(w.radius)}});
    } else if (w.kind == "target" || w.kind == "target_old") {
      targets.push_back({{"kind", w.kind}, {"x", Num(w.x)}, {"y", Num(w.y)}, {"r", Num(w.radius)}});
    } else if (w.kind == "start") {
      starts.push_back({w.id, Num(w.x), Num(w.y)});
    } else if (w.kind == "server") {
      d["server"] = {{"id", w.id}, {"x", Num(w.x)}, {"y", Num(w.y)}};
    }
  }
  d["obstacles"] = std::move(obstacles);
  d["orbits"] = std::move(orbits);
  d["targets"] = std::move(targets);
  d["starts"] = std::move(starts);
  // The first target change's time: the old target is shown until then.
  if (const std::string tc = ParamValue(r, "target.changes.0.time"); !tc.empty())
    d["target_change_s"] = Num(std::atof(tc.c_str()));
  const std::vector<double> lo = NumbersIn(ParamValue(r, "world.area.min"));
  const std::vector<double> hi = NumbersIn(ParamValue(r, "world.area.max"));
  if (lo.size() == 2 && hi.size() == 2) d["area"] = {lo[0], lo[1], hi[0], hi[1]};

  // --- threats per snapshot (schema 3; absent in older runs) ---
  int threats = 0;
  for (const auto& p : r.threat_snapshots) threats = std::max(threats, p.threat + 1);
  if (threats > 0) {
    const auto M = static_cast<size_t>(threats);
    d["threats"] = threats;
    d["threat_positions_cm"] =
        Encode(PositionGrid(r.threat_snapshots, S, M, [](const auto& p) { return p.threat; }));
  }

  // --- knowledge under Algorithm 2 (schema 3) ---
  if (!r.knowledge_snapshots.empty()) {
    std::vector<int32_t> known(S * N, -1);
    std::vector<float> ages(S * N * 2, std::numeric_limits<float>::quiet_NaN());
    for (const auto& k : r.knowledge_snapshots) {
      if (k.snapshot < 0 || static_cast<size_t>(k.snapshot) >= S || k.node < 0 ||
          static_cast<size_t>(k.node) >= N)
        continue;
      const size_t at = static_cast<size_t>(k.snapshot) * N + static_cast<size_t>(k.node);
      known[at] = k.known;
      ages[at * 2] = static_cast<float>(k.max_age_s);
      ages[at * 2 + 1] = static_cast<float>(k.mean_age_s);
    }
    d["knowledge_known"] = Encode(known);
    d["knowledge_age_s"] = Encode(ages);
  }

  // --- flows ---
  json flows = json::array();
  for (const auto& f : r.flows) {
    json thr = json::array();
    for (size_t k = 0; k < S; ++k) thr.push_back(nullptr);
    for (const auto& s : r.flow_snapshots) {
      if (s.flow_id == f.flow_id && s.snapshot >= 0 && static_cast<size_t>(s.snapshot) < S)
        thr[static_cast<size_t>(s.snapshot)] = Num(s.throughput_bps);
    }
    flows.push_back({{"id", f.flow_id},
                     {"src", f.src_node},
                     {"dst", f.dst_node},
                     {"tx_packets", f.tx_packets},
                     {"rx_packets", f.rx_packets},
                     {"throughput_bps", std::move(thr)}});
  }
  d["flows"] = std::move(flows);

  // --- schema-3 tables of the connectivity analysis, when the run has them ---
  auto& c = db.Connection();
  if (HasTable(db, "link_snapshots")) {
    SqliteStatement q(c,
                      "SELECT snapshot, a, b, success_ab, success_ba, snr_ab_db, snr_ba_db, "
                      "path_loss_db, obstruction_db, linked, bridge FROM link_snapshots "
                      "WHERE run_id = ?1 ORDER BY snapshot, a, b");
    q.Bind(1, run_id);
    std::vector<int32_t> per_snapshot(S, 0);
    std::vector<LinkRow> rows;
    while (q.Step()) {
      const int64_t k = q.Int64(0);
      if (k < 0 || static_cast<size_t>(k) >= S) continue;
      ++per_snapshot[static_cast<size_t>(k)];
      LinkRow row{q.Int64(1), q.Int64(2), {}, 0};
      for (int col = 3; col <= 8; ++col) row.values[static_cast<size_t>(col - 3)] = q.Real(col);
      const bool linked = !q.IsNull(9) && q.Int64(9) != 0;
      const bool bridge = !q.IsNull(10) && q.Int64(10) != 0;
      row.flags = static_cast<uint8_t>((linked ? 1 : 0) | (bridge ? 2 : 0));
      rows.push_back(row);
    }
    if (!rows.empty()) d["links"] = EncodeLinks(rows, per_snapshot);
  }
  if (HasTable(db, "connectivity")) {
    SqliteStatement q(c,
                      "SELECT snapshot, nodes, links, components, largest_component, lambda2, "
                      "lambda2_weighted, bridges, articulation_points FROM connectivity "
                      "WHERE run_id = ?1 ORDER BY snapshot");
    q.Bind(1, run_id);
    const char* names[] = {"nodes",      "links",
                           "components", "largest_component",
                           "lambda2",    "lambda2_weighted",
                           "bridges",    "articulation_points"};
    json cols = json::object();
    for (const char* n : names) {
      cols[n] = json::array();
      for (size_t k = 0; k < S; ++k) cols[n].push_back(nullptr);
    }
    bool any = false;
    while (q.Step()) {
      const int64_t k = q.Int64(0);
      if (k < 0 || static_cast<size_t>(k) >= S) continue;
      any = true;
      for (int i = 0; i < 8; ++i) cols[names[i]][static_cast<size_t>(k)] = Num(q.Real(i + 1));
    }
    if (any) d["connectivity"] = std::move(cols);
  }
  if (HasTable(db, "articulation_points")) {
    SqliteStatement q(c,
                      "SELECT snapshot, node FROM articulation_points WHERE run_id = ?1 "
                      "ORDER BY snapshot, node");
    q.Bind(1, run_id);
    json ap = json::array();
    for (size_t k = 0; k < S; ++k) ap.push_back(json::array());
    bool any = false;
    while (q.Step()) {
      const int64_t k = q.Int64(0);
      if (k < 0 || static_cast<size_t>(k) >= S) continue;
      any = true;
      ap[static_cast<size_t>(k)].push_back(q.Int64(1));
    }
    if (any) d["articulation_points"] = std::move(ap);
  }
  if (HasTable(db, "route_snapshots")) {
    SqliteStatement q(c,
                      "SELECT flow_id, snapshot, path FROM route_snapshots WHERE run_id = ?1 "
                      "ORDER BY flow_id, snapshot");
    q.Bind(1, run_id);
    json routes = json::object();
    while (q.Step()) {
      const std::string flow = std::to_string(q.Int64(0));
      const int64_t k = q.Int64(1);
      if (k < 0 || static_cast<size_t>(k) >= S) continue;
      if (!routes.contains(flow)) {
        routes[flow] = json::array();
        for (size_t i = 0; i < S; ++i) routes[flow].push_back("");
      }
      routes[flow][static_cast<size_t>(k)] = q.IsNull(2) ? "" : q.Text(2);
    }
    if (!routes.empty()) d["routes"] = std::move(routes);
  }
  // --- aerial relays (schema 3; docs/models/aerial-relays.md) ---
  if (HasTable(db, "relay_nodes")) {
    SqliteStatement q(c,
                      "SELECT node, altitude_m, flight_distance_m, airtime_s, frames "
                      "FROM relay_nodes WHERE run_id = ?1 ORDER BY node");
    q.Bind(1, run_id);
    json nodes = json::array();
    // NULL reads as NaN, written as null.
    while (q.Step())
      nodes.push_back({q.Int64(0), Num(q.Real(1)), Num(q.Real(2)), Num(q.Real(3)),
                       q.IsNull(4) ? json(nullptr) : json(q.Int64(4))});
    if (!nodes.empty()) {
      // [t_s, kind, node, x, y] in time order (the table's own order breaks ties).
      SqliteStatement e(c,
                        "SELECT t_s, kind, node, x, y FROM relay_events WHERE run_id = ?1 "
                        "ORDER BY t_s, rowid");
      e.Bind(1, run_id);
      json marks = json::array();
      while (e.Step())
        marks.push_back({Num(e.Real(0)), e.Text(1), e.Int64(2), Num(e.Real(3)), Num(e.Real(4))});
      d["relays"] = {{"nodes", std::move(nodes)}, {"events", std::move(marks)}};
    }
  }
  return d;
}

std::string ReplayPage(results::ResultsDb& db, int64_t run_id, const RunRecord& r) {
  const json data = RunData(db, run_id, r);
  // error_handler_t::replace: a stray invalid byte in a stored text must not
  // lose the page.
  return Fill(assets::kViewerHtml,
              {{"@TITLE@", HtmlEscaped("swarmnet replay: " + r.scenario + " run_id " +
                                       std::to_string(run_id))},
               {"/*@STYLE@*/", assets::kViewerCss},
               {"@DATA@", JsonInScript(data.dump(-1, ' ', false, json::error_handler_t::replace))},
               {"/*@SCRIPT@*/", ScriptSafe(assets::kViewerJs)}});
}

void WriteFile(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw UsageError("--out " + path.string() + ": cannot write the file");
}

// The stored run `id`, ready to replay; a usage error names what is wrong.
RunRecord ReplayableRun(results::ResultsDb& db, int64_t id) {
  RunRecord r;
  try {
    r = db.ReadRun(id);
  } catch (const std::exception& e) {
    throw UsageError("--run " + std::to_string(id) + ": " + e.what());
  }
  if (r.status != "ok") {
    throw UsageError("--run " + std::to_string(id) + ": the run failed (" + r.error +
                     "); it recorded nothing to replay");
  }
  if (r.trajectories.empty()) {
    throw UsageError("--run " + std::to_string(id) +
                     ": the run has no trajectories rows; nothing to replay");
  }
  return r;
}

class ReplayCommand final : public Command {
 public:
  void Configure(CLI::App& app) override {
    app.footer(
        "Writes one self-contained HTML page (no network access; script and data inline)\n"
        "that animates a recorded run: world, threats, target, vehicles and trails,\n"
        "links, DSR routes, flows' throughput and connectivity (docs/VIEWER.md).\n"
        "With --sweep, FILE is an index page listing the sweep's runs and their\n"
        "parameters; each run's replay is written next to it as STEM-run<ID>.html.\n"
        "Examples:\n"
        "  swarmnet replay results.db --out fig2.html              # the latest run\n"
        "  swarmnet replay results.db --run 3 --out run3.html\n"
        "  swarmnet replay results.db --sweep alg-compare --out sweep/index.html");
    app.add_option("db", db_, "results database")->required()->check(CLI::ExistingFile);
    auto* run = app.add_option("--run", run_id_, "run_id to replay (default: the latest run)");
    app.add_option("--sweep", sweep_, "write an index of this sweep's runs (runs.sweep)")
        ->excludes(run);
    app.add_option("--out", out_, "the HTML file to write")->required();
  }

  int Run() override {
    std::optional<results::ResultsDb> opened;
    OpenResultsToRead(db_, opened);
    results::ResultsDb& db = *opened;
    const fs::path out = fs::absolute(out_);
    if (out.filename().empty() || fs::is_directory(out))
      throw UsageError("--out " + out_ + ": must name a file, not a directory");
    std::error_code ec;
    fs::create_directories(out.parent_path(), ec);
    if (ec) throw UsageError("--out " + out_ + ": " + ec.message());
    if (!sweep_.empty()) return WriteSweep(db, out);

    int64_t id = run_id_.value_or(0);
    if (!run_id_) {
      SqliteStatement q(db.Connection(), "SELECT max(run_id) FROM runs");
      if (!q.Step() || q.IsNull(0)) throw UsageError(db_ + ": the database holds no runs");
      id = q.Int64(0);
    }
    const RunRecord r = ReplayableRun(db, id);
    const std::string page = ReplayPage(db, id, r);
    WriteFile(out, page);
    std::printf("wrote %s (%.1f kB): run_id %lld, %s\n", out.c_str(),
                static_cast<double>(page.size()) / 1e3, static_cast<long long>(id),
                r.scenario.c_str());
    return 0;
  }

 private:
  int WriteSweep(results::ResultsDb& db, const fs::path& out) {
    const std::vector<int64_t> ids = db.RunIds(sweep_);
    if (ids.empty()) {
      std::string known;
      SqliteStatement q(db.Connection(),
                        "SELECT DISTINCT sweep FROM runs WHERE sweep != '' ORDER BY sweep");
      while (q.Step()) known += (known.empty() ? "" : ", ") + q.Text(0);
      throw UsageError("--sweep " + sweep_ + ": no runs of that sweep in " + db.Path() +
                       (known.empty() ? " (it holds no sweeps)" : " (sweeps: " + known + ")"));
    }
    // Columns: the parameters whose value differs between the runs.
    std::vector<RunRecord> runs;
    std::map<std::string, std::set<std::string>> values;
    for (int64_t id : ids) {
      runs.push_back(db.ReadRun(id));
      for (const auto& [name, value] : runs.back().params) values[name].insert(value);
    }
    std::vector<std::string> varying;
    for (const auto& [name, vals] : values) {
      bool everywhere = true;
      for (const RunRecord& r : runs) everywhere = everywhere && !ParamValue(r, name).empty();
      if (vals.size() > 1 || !everywhere) varying.push_back(name);
    }
    const std::string stem = out.stem().string();
    std::string rows = "<tr><th>run_id</th><th>seed</th><th>run</th><th>status</th>";
    for (const std::string& name : varying) rows += "<th>" + HtmlEscaped(name) + "</th>";
    rows += "<th>replay</th></tr>\n";
    size_t written = 0;
    for (size_t i = 0; i < ids.size(); ++i) {
      const RunRecord& r = runs[i];
      rows += "<tr><td>" + std::to_string(ids[i]) + "</td><td>" + std::to_string(r.seed) +
              "</td><td>" + std::to_string(r.run) + "</td><td>" + HtmlEscaped(r.status) + "</td>";
      for (const std::string& name : varying)
        rows += "<td>" + HtmlEscaped(ParamValue(r, name)) + "</td>";
      if (r.status == "ok" && !r.trajectories.empty()) {
        const std::string file = stem + "-run" + std::to_string(ids[i]) + ".html";
        WriteFile(out.parent_path() / file, ReplayPage(db, ids[i], r));
        rows += "<td><a href=\"" + HtmlEscaped(file) + "\">" + HtmlEscaped(file) + "</a></td>";
        ++written;
      } else {
        rows += "<td class=\"failed\">" +
                HtmlEscaped(r.status == "ok" ? "no trajectories" : "failed: " + r.error) + "</td>";
      }
      rows += "</tr>\n";
    }
    const std::string title = "swarmnet sweep " + sweep_;
    WriteFile(out, Fill(assets::kSweepHtml,
                        {{"@TITLE@", HtmlEscaped(title)},
                         {"@HEADING@", HtmlEscaped(title)},
                         {"@SUMMARY@", HtmlEscaped(std::to_string(ids.size()) + " runs in " +
                                                   db.Path() + "; " + std::to_string(written) +
                                                   " replays written next to this page")},
                         {"@ROWS@", rows},
                         {"/*@STYLE@*/", assets::kViewerCss}}));
    std::printf("wrote %s: %zu runs of sweep %s, %zu replays (%s-run<ID>.html)\n", out.c_str(),
                ids.size(), sweep_.c_str(), written, stem.c_str());
    return 0;
  }

  std::string db_, sweep_, out_;
  std::optional<int64_t> run_id_;
};

}  // namespace

std::unique_ptr<Command> MakeReplayCommand() { return std::make_unique<ReplayCommand>(); }

}  // namespace swarmnet::cli
