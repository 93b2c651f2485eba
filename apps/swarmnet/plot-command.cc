// `swarmnet plot`: the paper's pictures from a results database, drawn by
// gnuplot (SVG and PNG): for one run the trajectories over the world and
// each flow's throughput per snapshot; for a sweep a metric against a
// parameter, mean with a 95% Student-t confidence interval. This file writes
// the data files and the gnuplot script next to the images (so a figure can
// be restyled by editing the script) and runs gnuplot on it, without a
// shell: the script's path is gnuplot's one argument, whatever it contains.
#include "plot-command.h"

#include <spawn.h>
#include <sys/wait.h>

#include <CLI/CLI.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "open-results.h"
#include "swarmnet/experiment/results/results-db.h"
#include "swarmnet/experiment/version.h"

extern char** environ;

namespace swarmnet::cli {
namespace {

namespace fs = std::filesystem;
using results::RunRecord;

constexpr double kPi = 3.14159265358979323846;

void WriteCircle(std::ostream& out, double x, double y, double r) {
  for (int k = 0; k <= 72; ++k) {
    const double a = 2 * kPi * k / 72;
    out << x + r * std::cos(a) << ' ' << y + r * std::sin(a) << '\n';
  }
  out << "\n\n";
}

// "POLYGON((x y, x y, ...))" -> points; empty if not that shape.
std::vector<std::pair<double, double>> ParseWktPolygon(const std::string& wkt) {
  std::vector<std::pair<double, double>> out;
  const size_t open = wkt.find("((");
  const size_t close = wkt.find("))");
  if (open == std::string::npos || close == std::string::npos) return out;
  std::stringstream ss(wkt.substr(open + 2, close - open - 2));
  for (std::string pair; std::getline(ss, pair, ',');) {
    std::stringstream ps(pair);
    double x = 0, y = 0;
    if (ps >> x >> y) out.emplace_back(x, y);
  }
  return out;
}

// `text` as a gnuplot single-quoted string: inside one, a quote is doubled
// and nothing else is special (a backslash or a double quote is itself). A
// line break would end the command, so control characters become spaces.
std::string GnuplotQuoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
    out += c;
    if (c == '\'') out += '\'';
  }
  return out + "'";
}

// "fig2 (alg1), seed 1 run 3 -- run_id 7": the run number is the replication
// (runs.run); run_id is the database's row, named as such. The titles are
// set `noenhanced`: an underscore is text, not a subscript.
std::string RunTitle(const results::RunRecord& r, int64_t run_id) {
  return r.scenario + " (" + r.algorithm + "), seed " + std::to_string(r.seed) + " run " +
         std::to_string(r.run) + " -- run_id " + std::to_string(run_id);
}

// Runs gnuplot (found on PATH) on `script` as its only argument, with no
// shell in between; throws if gnuplot cannot be started or does not exit 0.
void RunGnuplot(const fs::path& script) {
  const std::string path = script.string();
  const std::string hint = "; is gnuplot installed (Debian: gnuplot-nox)?";
  std::string program = "gnuplot";
  std::vector<char*> argv = {program.data(), const_cast<char*>(path.c_str()), nullptr};
  pid_t pid = 0;
  const int err = posix_spawnp(&pid, program.c_str(), nullptr, nullptr, argv.data(), environ);
  if (err != 0) {
    throw std::runtime_error("gnuplot failed on " + path +
                             " (cannot start it: " + std::strerror(err) + ")" + hint);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      throw std::runtime_error("gnuplot on " + path + ": waitpid: " + std::strerror(errno));
    }
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return;
  const std::string how = WIFEXITED(status)
                              ? "exit status " + std::to_string(WEXITSTATUS(status))
                              : "killed by signal " + std::to_string(WTERMSIG(status));
  throw std::runtime_error("gnuplot failed on " + path + " (" + how + ")" + hint);
}

// Both formats from one script body: `body` plots to whatever terminal is set.
std::string BothTerminals(const fs::path& stem, const std::string& size_svg,
                          const std::string& size_png, const std::string& body) {
  return "set terminal svg size " + size_svg + " dynamic enhanced font 'Sans,12'\nset output " +
         GnuplotQuoted(stem.string() + ".svg") + "\n" + body + "set terminal pngcairo size " +
         size_png + " enhanced font 'Sans,11'\nset output " +
         GnuplotQuoted(stem.string() + ".png") + "\nreplot\nset output\n";
}

// With connectivity rows (connectivity.enabled): lambda2 (unweighted and
// weighted) and the component count per snapshot, under the throughput
// panel on the same snapshot axis. Undrawn lambda2 (NULL: above
// connectivity.max_eigen_nodes) leaves a gap.
void PlotConnectivity(const RunRecord& r, int64_t run_id, const fs::path& dir,
                      const std::vector<int>& flow_ids, const std::string& throughput_plot) {
  std::vector<results::ConnectivityRow> rows = r.connectivity;
  std::sort(rows.begin(), rows.end(), [](auto& a, auto& b) { return a.snapshot < b.snapshot; });
  {
    std::ofstream dat(dir / "connectivity.dat");
    dat << "# snapshot t_s lambda2 lambda2_weighted components largest_component links\n";
    auto num = [](double v) { return std::isnan(v) ? std::string("NaN") : std::to_string(v); };
    for (const auto& c : rows) {
      dat << c.snapshot << ' ' << c.t_s << ' ' << num(c.lambda2) << ' ' << num(c.lambda2_weighted)
          << ' ' << c.components << ' ' << c.largest_component << ' ' << c.links << '\n';
    }
  }
  std::string body =
      "set multiplot layout 2,1 title " +
      GnuplotQuoted(RunTitle(r, run_id) + ": throughput and connectivity per snapshot") +
      " noenhanced\n"
      "unset y2label\nunset y2tics\nset ytics mirror\n"
      "set xlabel 'snapshot'\nset grid\nset key outside right top\n"
      "set ylabel 'throughput (kbit/s)'\nset yrange [0:*]\n" +
      (flow_ids.empty() ? std::string("plot NaN notitle\n") : throughput_plot) +
      "set ylabel 'algebraic connectivity {/Symbol l}_2'\nset yrange [0:*]\n"
      "set y2label 'components'\nset y2range [0:*]\nset y2tics 1\nset ytics nomirror\n"
      "plot 'connectivity.dat' using 1:3 with linespoints lw 2 pt 7 ps 0.5 lc 1 title "
      "'{/Symbol l}_2', \\\n"
      " 'connectivity.dat' using 1:4 with linespoints lw 2 pt 5 ps 0.5 lc 2 title "
      "'{/Symbol l}_2 weighted', \\\n"
      " 'connectivity.dat' using 1:5 axes x1y2 with steps lw 2 lc 7 title 'components'\n"
      "unset multiplot\n";
  {
    std::ofstream gp(dir / "connectivity.gp");
    // Multiplot does not replot: each terminal gets the whole body.
    gp << "cd " << GnuplotQuoted(dir.string()) << "\n"
       << "set terminal svg size 800,720 dynamic enhanced font 'Sans,12'\nset output "
       << GnuplotQuoted((dir / "connectivity.svg").string()) << "\n"
       << body << "set output\n"
       << "set terminal pngcairo size 1000,900 enhanced font 'Sans,11'\nset output "
       << GnuplotQuoted((dir / "connectivity.png").string()) << "\n"
       << body << "set output\n";
  }
  RunGnuplot(dir / "connectivity.gp");
}

void PlotRun(const RunRecord& r, int64_t run_id, const fs::path& dir) {
  // --- data ---
  std::ofstream obstacles(dir / "obstacles.dat"), orbits(dir / "threat-orbits.dat"),
      target(dir / "target.dat"), target_old(dir / "target-old.dat"), starts(dir / "starts.dat");
  bool have_old = false;
  std::set<std::tuple<double, double, double>> seen_orbits;
  for (const auto& w : r.world) {
    if (w.kind == "obstacle") {
      const auto poly = ParseWktPolygon(w.geometry);
      if (poly.empty()) {
        WriteCircle(obstacles, w.x, w.y, w.radius);
      } else {
        for (const auto& [x, y] : poly) obstacles << x << ' ' << y << '\n';
        obstacles << "\n\n";
      }
    } else if (w.kind == "threat_orbit") {
      // Threats sharing an orbit (the paper's four around the target) draw it once.
      if (seen_orbits.insert({w.x, w.y, w.radius}).second) WriteCircle(orbits, w.x, w.y, w.radius);
    } else if (w.kind == "target") {
      WriteCircle(target, w.x, w.y, std::max(w.radius, 0.3));
    } else if (w.kind == "target_old") {
      have_old = true;
      WriteCircle(target_old, w.x, w.y, std::max(w.radius, 0.3));
    } else if (w.kind == "start") {
      starts << w.x << ' ' << w.y << ' ' << w.id << '\n';
    }
  }
  obstacles.close();
  orbits.close();
  target.close();
  target_old.close();
  starts.close();
  std::map<int, std::vector<RunRecord::TrajectoryPoint>> paths;
  for (const auto& p : r.trajectories) paths[p.node].push_back(p);
  std::set<int> destroyed;
  for (const auto& e : r.vehicle_events) {
    if (e.kind == "destroyed") destroyed.insert(e.node);
  }
  std::ofstream traj(dir / "trajectories.dat"), ends(dir / "ends.dat"), dead(dir / "destroyed.dat");
  for (auto& [node, pts] : paths) {
    std::sort(pts.begin(), pts.end(), [](auto& a, auto& b) { return a.snapshot < b.snapshot; });
    traj << "# vehicle " << node << "\n";
    const RunRecord::TrajectoryPoint* last_alive = nullptr;
    for (const auto& p : pts) {
      if (!p.alive) continue;
      traj << p.x << ' ' << p.y << ' ' << p.t_s << '\n';
      last_alive = &p;
    }
    traj << "\n\n";
    if (last_alive != nullptr) {
      (destroyed.count(node) ? dead : ends)
          << last_alive->x << ' ' << last_alive->y << ' ' << node << '\n';
    }
  }
  traj.close();
  ends.close();
  dead.close();
  // The blocks of trajectories.dat in node order; AV nodes (relay_nodes)
  // are titled as such. Node ids need not be contiguous (the server has none).
  std::vector<int> nodes;
  for (const auto& [node, pts] : paths) nodes.push_back(node);
  std::set<int> avs;
  for (const auto& a : r.relay_nodes) avs.insert(a.node);

  // --- trajectories figure ---
  std::string body = "set title " + GnuplotQuoted(RunTitle(r, run_id) + ": trajectories") +
                     " noenhanced\nset size ratio -1\nset xlabel 'x (m)'\nset ylabel 'y (m)'\n"
                     "set key outside right top\nset grid\n";
  std::string plot =
      "plot 'obstacles.dat' with filledcurves closed fc rgb '#b0b0b0' fs solid 0.8 "
      "border lc rgb '#505050' title 'obstacle', \\\n"
      " 'threat-orbits.dat' with lines dt 2 lw 1.5 lc rgb '#d62728' title "
      "'threat orbit', \\\n";
  if (have_old) {
    plot += " 'target-old.dat' with lines dt 3 lw 2 lc rgb '#2ca02c' title 'old target', \\\n";
  }
  plot += " 'target.dat' with lines lw 2.5 lc rgb '#2ca02c' title 'target'";
  for (size_t i = 0; i < nodes.size(); ++i) {
    const int v = nodes[i];
    plot += ", \\\n 'trajectories.dat' index " + std::to_string(i) + " with lines lw 2 lc " +
            std::to_string(v + 1) + (avs.count(v) ? " dt 4" : "") + " title '" +
            (avs.count(v) ? "AV " : "vehicle ") + std::to_string(v) + "'";
  }
  plot +=
      ", \\\n 'starts.dat' with points pt 7 ps 1.3 lc rgb 'black' title 'start'"
      ", \\\n 'ends.dat' with points pt 5 ps 1.3 lc rgb 'black' title 'end'";
  if (!destroyed.empty()) {
    plot +=
        ", \\\n 'destroyed.dat' with points pt 2 ps 2.5 lw 3 lc rgb '#d62728' title "
        "'destroyed'";
  }
  plot += "\n";
  {
    std::ofstream gp(dir / "trajectories.gp");
    gp << "cd " << GnuplotQuoted(dir.string()) << "\n"
       << BothTerminals(dir / "trajectories", "800,640", "1000,800", body + plot);
  }
  RunGnuplot(dir / "trajectories.gp");

  // --- throughput figure ---
  std::map<int, std::vector<RunRecord::FlowSnapshot>> flows;
  for (const auto& s : r.flow_snapshots) flows[s.flow_id].push_back(s);
  std::ofstream thr(dir / "throughput.dat");
  std::vector<int> ids;
  for (auto& [id, snaps] : flows) {
    std::sort(snaps.begin(), snaps.end(), [](auto& a, auto& b) { return a.snapshot < b.snapshot; });
    thr << "# flow " << id << ": snapshot t_end_s throughput_kbps\n";
    for (const auto& s : snaps)
      thr << s.snapshot << ' ' << s.t_end_s << ' ' << s.throughput_bps / 1e3 << '\n';
    thr << "\n\n";
    ids.push_back(id);
  }
  thr.close();
  std::string tbody = "set title " +
                      GnuplotQuoted(RunTitle(r, run_id) + ": throughput per snapshot") +
                      " noenhanced\n"
                      "set xlabel 'snapshot'\nset ylabel 'throughput (kbit/s)'\nset grid\n"
                      "set key outside right top\nset yrange [0:*]\n";
  std::string tplot = "plot ";
  for (size_t i = 0; i < ids.size(); ++i) {
    std::string src_dst;
    for (const auto& f : r.flows) {
      if (f.flow_id == ids[i])
        src_dst = " (" + std::to_string(f.src_node) + "->" + std::to_string(f.dst_node) + ")";
    }
    tplot += (i ? ", \\\n " : "") + std::string("'throughput.dat' index ") + std::to_string(i) +
             " using 1:3 with linespoints lw 2 pt 7 ps 0.6 lc " + std::to_string(i + 1) +
             " title 'flow " + std::to_string(ids[i]) + src_dst + "'";
  }
  if (ids.empty()) tplot = "set label 'no flows' at graph 0.5, 0.5 center\nplot NaN notitle";
  tplot += "\n";
  {
    std::ofstream gp(dir / "throughput.gp");
    gp << "cd " << GnuplotQuoted(dir.string()) << "\n"
       << BothTerminals(dir / "throughput", "800,480", "1000,600", tbody + tplot);
  }
  RunGnuplot(dir / "throughput.gp");
  if (!r.connectivity.empty()) PlotConnectivity(r, run_id, dir, ids, tplot);
}

// One number per run, or nullopt if the run does not have it.
std::optional<double> Metric(const RunRecord& r, const std::string& metric) {
  auto flow_of = [&](const std::string& prefix) -> std::optional<int> {
    if (metric.rfind(prefix, 0) != 0) return std::nullopt;
    return std::stoi(metric.substr(prefix.size()));
  };
  if (auto id = flow_of("throughput.flow")) {
    double sum = 0;
    int n = 0;
    for (const auto& s : r.flow_snapshots) {
      if (s.flow_id == *id) {
        sum += s.throughput_bps;
        ++n;
      }
    }
    if (n == 0) return std::nullopt;
    return sum / n;
  }
  if (auto id = flow_of("delivery.flow")) {
    for (const auto& f : r.flows) {
      if (f.flow_id == *id && f.tx_packets > 0) {
        return static_cast<double>(f.rx_packets) / static_cast<double>(f.tx_packets);
      }
    }
    return std::nullopt;
  }
  if (metric == "arrived" || metric == "destroyed") {
    std::set<int> nodes;
    for (const auto& e : r.vehicle_events) {
      if (e.kind == (metric == "arrived" ? "reached_target" : "destroyed")) nodes.insert(e.node);
    }
    return static_cast<double>(nodes.size());
  }
  if (metric == "sim_time_s") return r.sim_time_s;
  if (metric == "wall_time_s") return r.wall_time_s;
  if (metric == "events") return static_cast<double>(r.events);
  throw UsageError("--metric " + metric +
                   ": unknown; allowed: throughput.flowN (mean bit/s over snapshots), "
                   "delivery.flowN (rx/tx packets), arrived, destroyed, sim_time_s, "
                   "wall_time_s, events");
}

struct Summary {
  size_t n = 0;
  double mean = 0, sd = 0, half_width = 0;  // 95% CI: mean +- half_width
};

// Sample mean, sample standard deviation (n - 1) and the two-sided 95%
// Student-t interval t_{0.975, n-1} s / sqrt(n) (e.g. Montgomery & Runger,
// Applied Statistics and Probability for Engineers, Sec. 8.2). n = 1: no
// interval (half_width 0).
Summary Summarize(const std::vector<double>& v) {
  Summary s;
  s.n = v.size();
  if (s.n == 0) return s;
  for (double x : v) s.mean += x;
  s.mean /= static_cast<double>(s.n);
  if (s.n < 2) return s;
  double ss = 0;
  for (double x : v) ss += (x - s.mean) * (x - s.mean);
  s.sd = std::sqrt(ss / static_cast<double>(s.n - 1));
  const boost::math::students_t dist(static_cast<double>(s.n - 1));
  s.half_width = boost::math::quantile(dist, 0.975) * s.sd / std::sqrt(static_cast<double>(s.n));
  return s;
}

void PlotSweep(results::ResultsDb& db, const std::string& sweep, const std::string& param,
               const std::string& metric, const fs::path& dir) {
  const std::vector<int64_t> ids = db.RunIds(sweep);
  if (ids.empty()) throw UsageError("--sweep " + sweep + ": no runs of that sweep in " + db.Path());
  std::map<std::string, std::vector<double>> groups;
  bool numeric = true;
  size_t used = 0;
  for (int64_t id : ids) {
    const RunRecord r = db.ReadRun(id);
    if (r.status != "ok") continue;
    std::optional<std::string> value;
    for (const auto& [name, v] : r.params) {
      if (name == param) value = v;
    }
    if (!value)
      throw UsageError("--param " + param + ": run " + std::to_string(id) +
                       " has no such parameter");
    const auto m = Metric(r, metric);
    if (!m) continue;
    char* end = nullptr;
    std::strtod(value->c_str(), &end);
    if (value->empty() || *end != '\0') numeric = false;
    groups[*value].push_back(*m);
    ++used;
  }
  if (used == 0) throw UsageError("no completed run of sweep " + sweep + " has metric " + metric);
  std::vector<std::pair<std::string, Summary>> rows;
  for (const auto& [value, v] : groups) rows.emplace_back(value, Summarize(v));
  if (numeric) {
    std::sort(rows.begin(), rows.end(),
              [](auto& a, auto& b) { return std::stod(a.first) < std::stod(b.first); });
  }
  const std::string stem = metric + "-vs-" + param;
  {
    std::ofstream dat(dir / (stem + ".dat"));
    dat.precision(12);
    dat << "# " << param << " index mean ci95_half_width sd n\n";
    for (size_t i = 0; i < rows.size(); ++i) {
      const auto& [value, s] = rows[i];
      // One word per column: a category's blanks become '_' here; its label
      // comes from the script's xtics, exactly.
      std::string word = value;
      for (char& c : word) {
        if (std::isspace(static_cast<unsigned char>(c)) || c == '"' || c == '#') c = '_';
      }
      dat << word << ' ' << i << ' ' << s.mean << ' ' << s.half_width << ' ' << s.sd << ' ' << s.n
          << '\n';
      std::printf("%s = %-12s n = %-4zu mean = %-12g 95%% CI = [%g, %g]\n", param.c_str(),
                  value.c_str(), s.n, s.mean, s.mean - s.half_width, s.mean + s.half_width);
    }
  }
  std::string body =
      "set title " +
      GnuplotQuoted("sweep " + sweep + ": " + metric + " vs " + param + " (mean, 95% CI)") +
      " noenhanced\nset xlabel " + GnuplotQuoted(param) + " noenhanced\nset ylabel " +
      GnuplotQuoted(metric) +
      " noenhanced\nset grid\n"
      "set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05\n";
  const std::string dat = GnuplotQuoted(stem + ".dat");
  std::string plot =
      numeric ? "plot " + dat + " using 1:3:4 with yerrorbars pt 7 lw 1.5 lc 1 notitle, " + dat +
                    " using 1:3 with lines lw 1.5 lc 1 notitle\n"
              : "plot " + dat + " using 2:3:4 with yerrorbars pt 7 lw 1.5 lc 1 notitle\n";
  if (!numeric) {
    std::string tics = "set xtics (";
    for (size_t i = 0; i < rows.size(); ++i)
      tics += (i ? ", " : "") + GnuplotQuoted(rows[i].first) + " " + std::to_string(i);
    body += tics + ") noenhanced\n";
  }
  {
    std::ofstream gp(dir / (stem + ".gp"));
    gp << "cd " << GnuplotQuoted(dir.string()) << "\n"
       << BothTerminals(dir / stem, "800,480", "1000,600", body + plot);
  }
  RunGnuplot(dir / (stem + ".gp"));
}

class PlotCommand final : public Command {
 public:
  void Configure(CLI::App& app) override {
    app.footer(
        "Writes SVG and PNG (with their .dat data and .gp gnuplot scripts) into DIR.\n"
        "  one run:  trajectories.{svg,png} (obstacles, dashed threat orbits, old and new\n"
        "            target, start o / end square markers, destroyed vehicles X) and\n"
        "            throughput.{svg,png} (each flow per snapshot) and, if the run has\n"
        "            connectivity rows, connectivity.{svg,png} (throughput above lambda2\n"
        "            and the component count)\n"
        "  a sweep:  METRIC-vs-PARAM.{svg,png}: mean and 95% Student-t interval per value\n"
        "Metrics: throughput.flowN, delivery.flowN, arrived, destroyed, sim_time_s,\n"
        "wall_time_s, events.\n"
        "Examples:\n"
        "  swarmnet plot results.db --out plots            # the latest run\n"
        "  swarmnet plot results.db --run 3 --out plots\n"
        "  swarmnet plot results.db --sweep alg-compare --param controller.algorithm "
        "--metric throughput.flow1 --out plots");
    app.add_option("db", db_, "results database")->required()->check(CLI::ExistingFile);
    auto* run = app.add_option("--run", run_id_, "run_id to plot (default: the latest run)");
    auto* sweep = app.add_option("--sweep", sweep_, "sweep name (runs.sweep)")->excludes(run);
    app.add_option("--param", param_, "parameter on the x axis (a params.name)")->needs(sweep);
    app.add_option("--metric", metric_, "metric on the y axis")
        ->capture_default_str()
        ->needs(sweep);
    app.add_option("--out", out_, "output directory")->required();
  }

  int Run() override {
    if (!sweep_.empty() && param_.empty()) throw UsageError("--sweep needs --param");
    std::optional<results::ResultsDb> opened;
    OpenResultsToRead(db_, opened);
    results::ResultsDb& db = *opened;
    std::error_code ec;
    fs::create_directories(out_, ec);
    if (ec) throw UsageError("--out " + out_ + ": " + ec.message());
    const fs::path dir = fs::absolute(out_);
    if (!sweep_.empty()) {
      PlotSweep(db, sweep_, param_, metric_, dir);
      std::printf("wrote %s/%s-vs-%s.svg and .png\n", dir.c_str(), metric_.c_str(), param_.c_str());
      return 0;
    }
    int64_t id = run_id_.value_or(0);
    if (!run_id_) {
      results::SqliteStatement q(db.Connection(), "SELECT max(run_id) FROM runs");
      if (!q.Step() || q.IsNull(0)) throw UsageError(db_ + ": the database holds no runs");
      id = q.Int64(0);
    }
    RunRecord r;
    try {
      r = db.ReadRun(id);
    } catch (const std::exception& e) {
      throw UsageError("--run " + std::to_string(id) + ": " + e.what());
    }
    PlotRun(r, id, dir);
    std::printf("wrote %s/trajectories.svg, trajectories.png, throughput.svg, throughput.png%s\n",
                dir.c_str(), r.connectivity.empty() ? "" : ", connectivity.svg, connectivity.png");
    return 0;
  }

 private:
  std::string db_, sweep_, param_, metric_ = "throughput.flow1", out_;
  std::optional<int64_t> run_id_;
};

}  // namespace

std::unique_ptr<Command> MakePlotCommand() { return std::make_unique<PlotCommand>(); }

}  // namespace swarmnet::cli
