// contour-following: how smooth the vehicles' paths are under one step
// method (issue #15, docs/models/contour-following.md). Runs a scenario (a
// built-in such as fig2, or a TOML file) for run numbers 1..N and prints, per
// run, the path metrics of control/path-metrics.h summed over the vehicles,
// from the trajectories at every snapshot:
//
//   contour-following --scenario=fig2 --method=proximal --runs=20
//   contour-following --scenario=fig3 --method=gradient --runs=1 --paths=out.dat
//
// Columns: run, method, reversals per metre (all vehicles' reversals over
// their total path length), mean path length per vehicle [m], mean absolute
// curvature [rad/m], mission time (the simulated time at which the run ended:
// every alive vehicle in the target, or the time limit) [s], the smallest
// distance of any vehicle to any obstacle boundary at a snapshot [m], and the
// number of vehicles that reached the target. --paths writes the last run's
// obstacles ("# circle x y r" / "# polygon x y x y ...") and positions (x y
// per line, one gnuplot data block per vehicle) for a picture.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "swarmnet/control/path-metrics.h"
#include "swarmnet/core/command-line.h"
#include "swarmnet/core/geometry/obstacle.h"
#include "swarmnet/experiment/scenario/scenario-file.h"
#include "swarmnet/experiment/swarm-simulation.h"

using namespace swarmnet;

int main(int argc, char** argv) {
  std::string scenario = "fig2", method = "gradient", paths;
  uint64_t runs = 1, first_run = 1;
  CommandLine cmd("path smoothness (heading reversals per metre) of a scenario's vehicles");
  cmd.Add("scenario", "built-in scenario name or TOML file", scenario);
  cmd.AddChoice("method", "controller.step.method", method, EnumChoices<StepMethod>());
  cmd.Add("runs", "number of run numbers", runs);
  cmd.Add("first-run", "first run number", first_run);
  cmd.Add("paths", "write the last run's trajectories into this file (gnuplot data)", paths);
  cmd.Parse(argc, argv);
  auto fail = [](const std::string& msg) {
    std::fprintf(stderr, "contour-following: error: %s\n", msg.c_str());
    return 2;
  };
  if (runs < 1) return fail("--runs must be >= 1");
  SwarmScenario base;
  try {
    base = scenario::LoadScenario(scenario, {"controller.step.method=" + method});
  } catch (const std::exception& e) {
    return fail(e.what());
  }
  std::vector<Obstacle> obstacles;
  for (const ObstacleSpec& o : base.obstacles) {
    obstacles.push_back(o.vertices.empty() ? Obstacle::Circle(o.center, o.radius)
                                           : Obstacle::Polygon(o.vertices));
  }
  std::printf("%4s %9s %12s %10s %10s %9s %13s %8s\n", "run", "method", "reversals/m", "length_m",
              "curv_rad/m", "mission_s", "min_clear_m", "arrived");
  for (uint64_t run = first_run; run < first_run + runs; ++run) {
    SwarmScenario sc = base;
    sc.run = run;
    const SwarmResult r = RunSwarmScenario(sc);
    std::map<uint32_t, std::vector<Vec2>> path;  // node -> positions while alive
    double min_clear = std::numeric_limits<double>::infinity();
    for (const auto& p : r.trajectories) {
      if (!p.alive || p.node >= sc.vehicles.size()) continue;
      path[p.node].push_back({p.x, p.y});
      for (const Obstacle& o : obstacles)
        min_clear = std::min(min_clear, o.SignedDistance({p.x, p.y}));
    }
    double length = 0, turn = 0;
    size_t reversals = 0;
    for (const auto& [node, pts] : path) {
      const PathMetrics m = ComputePathMetrics(pts);
      length += m.length;
      turn += m.total_turn;
      reversals += m.reversals;
    }
    const double vehicles = static_cast<double>(path.size());
    std::printf("%4llu %9s %12.4f %10.3f %10.4f %9.1f %13.4f %8u\n",
                static_cast<unsigned long long>(run), method.c_str(),
                length > 0 ? static_cast<double>(reversals) / length : 0.0,
                vehicles > 0 ? length / vehicles : 0.0, length > 0 ? turn / length : 0.0,
                r.sim_time_s, min_clear, r.vehicles_arrived);
    if (!paths.empty() && run + 1 == first_run + runs) {
      std::ofstream out(paths);
      if (!out) return fail("cannot write --paths " + paths);
      for (const ObstacleSpec& o : sc.obstacles) {
        if (o.vertices.empty()) {
          out << "# circle " << o.center.x << ' ' << o.center.y << ' ' << o.radius << '\n';
        } else {
          out << "# polygon";
          for (Vec2 v : o.vertices) out << ' ' << v.x << ' ' << v.y;
          out << '\n';
        }
      }
      for (const auto& [node, pts] : path) {
        out << "# vehicle " << node << '\n';
        for (Vec2 q : pts) out << q.x << ' ' << q.y << '\n';
        out << "\n\n";
      }
    }
  }
  return 0;
}
