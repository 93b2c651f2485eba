// The link graph measured in a whole run (connectivity.enabled): one row per
// snapshot, links consistent with the link rows, routes that are paths of
// the run's nodes, and nothing else of the run changed by measuring.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>
#include <string>

#include "swarmnet/experiment/connectivity/connectivity-monitor.h"
#include "swarmnet/experiment/results/results-db.h"
#include "swarmnet/experiment/scenario/scenario-run.h"
#include "swarmnet/experiment/swarm-simulation.h"
#include "temp-path.h"

namespace swarmnet {
namespace {

SwarmScenario Fig2(bool connectivity, bool record_links = false) {
  SwarmScenario s = PaperScenario(2);
  s.duration = 12;
  s.connectivity.enabled = connectivity;
  s.connectivity.record_links = record_links;
  return s;
}

TEST(ConnectivityScenario, MeasuringChangesNoOtherResult) {
  const SwarmResult off = RunSwarmScenario(Fig2(false));
  const SwarmResult on = RunSwarmScenario(Fig2(true, true));
  EXPECT_TRUE(off.connectivity.empty());
  EXPECT_TRUE(off.route_snapshots.empty());
  ASSERT_FALSE(on.connectivity.empty());
  SwarmScenario s = Fig2(true, true);
  results::RunRecord a = scenario::ToRunRecord(Fig2(false), off, "x");
  results::RunRecord b = scenario::ToRunRecord(s, on, "x");
  // Everything but the new rows, the parameters and the wall time is identical.
  b.connectivity.clear();
  b.link_snapshots.clear();
  b.articulation_points.clear();
  b.route_snapshots.clear();
  b.params = a.params;
  b.wall_time_s = a.wall_time_s;
  EXPECT_TRUE(results::SameRecord(a, b));
}

TEST(ConnectivityScenario, OneRowPerSnapshotConsistentWithTheLinks) {
  const SwarmScenario s = Fig2(true, true);
  SwarmSimulation sim(s);
  int traced = 0;
  ASSERT_NE(sim.Connectivity(), nullptr);
  sim.Connectivity()->measured.Connect([&traced](const ConnectivitySnapshot&) { ++traced; });
  const SwarmResult r = sim.Run();
  std::map<int, int> snapshots;
  for (const auto& t : r.trajectories) snapshots[t.snapshot] = 1;
  ASSERT_EQ(r.connectivity.size(), snapshots.size());
  EXPECT_EQ(traced, static_cast<int>(r.connectivity.size()));
  const uint32_t n = static_cast<uint32_t>(s.vehicles.size());
  for (const auto& c : r.connectivity) {
    int linked = 0, bridges = 0;
    for (const auto& l : r.link_snapshots) {
      if (l.snapshot != c.snapshot) continue;
      EXPECT_LT(l.a, l.b);
      EXPECT_TRUE(l.success_ab > 0 || l.success_ba > 0);
      EXPECT_EQ(l.linked, l.success_ab >= s.connectivity.link_threshold &&
                              l.success_ba >= s.connectivity.link_threshold);
      linked += l.linked ? 1 : 0;
      bridges += l.bridge ? 1 : 0;
      EXPECT_TRUE(l.linked || !l.bridge);
    }
    EXPECT_EQ(linked, c.links);
    EXPECT_EQ(bridges, c.bridges);
    EXPECT_LE(c.nodes, static_cast<int>(n + 1));  // vehicles alive + the server
    EXPECT_GE(c.components, 1);
    EXPECT_LE(c.largest_component, c.nodes);
    if (c.components > 1) {
      EXPECT_EQ(c.lambda2, 0);
    } else {
      EXPECT_GT(c.lambda2, 0);
      EXPECT_LE(c.lambda2_weighted, c.lambda2 + 1e-9);  // weights are <= 1
    }
  }
  // Routes: one row per flow and snapshot; a path runs src .. dst.
  ASSERT_EQ(r.route_snapshots.size(), s.flows.size() * r.connectivity.size());
  int with_route = 0;
  for (const auto& rt : r.route_snapshots) {
    if (rt.hops < 0) {
      EXPECT_EQ(rt.path, "");
      continue;
    }
    ++with_route;
    std::istringstream in(rt.path);
    std::vector<int> nodes;
    for (int v; in >> v;) nodes.push_back(v);
    ASSERT_EQ(static_cast<int>(nodes.size()), rt.hops + 1) << rt.path;
    const FlowSpec* f = nullptr;
    for (const FlowSpec& g : s.flows) {
      if (static_cast<int>(g.id) == rt.flow_id) f = &g;
    }
    ASSERT_NE(f, nullptr) << rt.flow_id;
    EXPECT_EQ(nodes.front(), static_cast<int>(f->src));
    EXPECT_EQ(nodes.back(), static_cast<int>(f->dst));
  }
  EXPECT_GT(with_route, 0);  // fig2's flows find routes within the first seconds
}

TEST(ConnectivityScenario, RecordedInTheDatabase) {
  const SwarmScenario s = Fig2(true);
  const SwarmResult r = RunSwarmScenario(s);
  results::testing::TempPath path(".db");
  results::ResultsDb db(path.str(), "test");
  const results::RunRecord rec = scenario::ToRunRecord(s, r, "fig2");
  const int64_t id = db.WriteRun(rec, "", "");
  EXPECT_TRUE(results::SameRecord(db.ReadRun(id), rec));
  // Without record_links only linked pairs have rows.
  for (const auto& l : r.link_snapshots) EXPECT_TRUE(l.linked);
}

TEST(ConnectivityScenario, BadKeysAreRejected) {
  SwarmScenario s = Fig2(true);
  s.connectivity.link_threshold = 0;
  EXPECT_THROW(s.Validate(), std::invalid_argument);
  s.connectivity.link_threshold = 1.5;
  EXPECT_THROW(s.Validate(), std::invalid_argument);
  s = Fig2(true);
  s.connectivity.frame_bytes = 3;
  EXPECT_THROW(s.Validate(), std::invalid_argument);
  s = Fig2(true);
  s.connectivity.max_eigen_nodes = 1;
  EXPECT_THROW(s.Validate(), std::invalid_argument);
}

}  // namespace
}  // namespace swarmnet
