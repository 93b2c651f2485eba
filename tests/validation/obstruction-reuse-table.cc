// obstruction-reuse-table: what the obstruction-reuse approximation
// (radio.obstruction_reuse_m, WirelessChannelConfig::obstruction_reuse_m)
// costs in accuracy and saves in time, on the `swarm` built-in. For each
// reuse distance (0 = exact) and run number: every delivery's received power
// as the channel computed it, against the exact power of the same link at
// the same instant (WirelessChannel::InspectLink: the whole loss chain
// evaluated afresh, no cache), and the run's CPU time, cache hits and
// delivered flow packets. Prints a Markdown table; scripts/obstruction-reuse-table
// writes it into docs/models/propagation.md.
//   obstruction-reuse-table [--vehicles=N] [--duration=S] [--runs=R] [--reuse=0,0.1,...]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

#include "swarmnet/core/command-line.h"
#include "swarmnet/experiment/swarm-scenario.h"
#include "swarmnet/experiment/swarm-simulation.h"
#include "swarmnet/wifi/channel/wireless-channel.h"
#include "swarmnet/wifi/device/wifi-net-device.h"

using namespace swarmnet;

namespace {

struct Row {
  std::vector<double> abs_err_db;  // over all runs' deliveries
  std::vector<double> cpu_s, flow_rx, hit_rate, deliveries;
};

double Percentile(std::vector<double>& v, double p) {
  if (v.empty()) return NAN;
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(p * static_cast<double>(v.size())));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

double Mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? NAN : s / static_cast<double>(v.size());
}

// 95 % Student-t half-width of the mean (t for n - 1 = 1..9 degrees of freedom).
double HalfWidth(const std::vector<double>& v) {
  static constexpr double kT[] = {0,     12.706, 4.303, 3.182, 2.776,
                                  2.571, 2.447,  2.365, 2.306, 2.262};
  const size_t n = v.size();
  if (n < 2) return NAN;
  const double m = Mean(v);
  double ss = 0;
  for (double x : v) ss += (x - m) * (x - m);
  const double t = n - 1 < 10 ? kT[n - 1] : 1.96;
  return t * std::sqrt(ss / static_cast<double>(n - 1) / static_cast<double>(n));
}

// "mean ± half-width", or the mean alone from one run.
std::string MeanText(const std::vector<double>& v, int digits) {
  char buf[64];
  if (v.size() < 2) {
    std::snprintf(buf, sizeof buf, "%.*f", digits, Mean(v));
  } else {
    std::snprintf(buf, sizeof buf, "%.*f ± %.*f", digits, Mean(v), digits, HalfWidth(v));
  }
  return buf;
}

std::string Label(double x) {
  if (x == 0) return "0 (exact)";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g m", x);
  return buf;
}

Row Measure(uint32_t vehicles, double duration, int runs, double reuse) {
  Row row;
  for (int run = 1; run <= runs; ++run) {
    SwarmScenario s = SwarmWorldScenario(vehicles, 1);
    s.duration = duration;
    s.run = static_cast<uint64_t>(run);
    s.obstruction_reuse_m = reuse;
    SwarmSimulation sim(s);
    WirelessChannel& channel = sim.Channel();
    std::unordered_map<uint32_t, const WifiPhy*> phy_of;
    for (size_t i = 0; i < channel.DeviceCount(); ++i) {
      const auto& dev = static_cast<const WifiNetDevice&>(channel.GetDevice(i));
      phy_of[dev.Phy().NodeId()] = &dev.Phy();
    }
    channel.delivery.Connect([&](uint32_t from, uint32_t to, double rx_dbm) {
      const WifiPhy& tx = *phy_of.at(from);
      const WifiPhy& rx = *phy_of.at(to);
      const double exact = tx.Config().tx_power_dbm + tx.Config().tx_gain_db +
                           rx.Config().rx_gain_db - channel.InspectLink(tx, rx).total_loss_db;
      row.abs_err_db.push_back(std::abs(rx_dbm - exact));
    });
    const std::clock_t c0 = std::clock();
    const SwarmResult r = sim.Run();
    row.cpu_s.push_back(static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
    double rx = 0;
    for (const auto& f : r.flows) rx += static_cast<double>(f.rx_packets);
    row.flow_rx.push_back(rx);
    const auto& c = channel.GetCounters();
    row.hit_rate.push_back(static_cast<double>(c.loss_cache_hits) /
                           static_cast<double>(c.loss_cache_hits + c.loss_cache_misses));
    row.deliveries.push_back(static_cast<double>(c.deliveries));
  }
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  int64_t vehicles = 40, runs = 3;
  double duration = 5;
  std::string reuse_list = "0,0.1,0.25,0.5,1";
  CommandLine cmd("obstruction-reuse approximation: error and cost (Markdown table)");
  cmd.Add("vehicles", "swarm.vehicles", vehicles);
  cmd.Add("duration", "simulated seconds per run", duration);
  cmd.Add("runs", "run numbers 1..R", runs);
  cmd.Add("reuse", "comma-separated reuse distances [m], 0 = exact", reuse_list);
  cmd.Parse(argc, argv);
  if (vehicles < 1 || runs < 1 || !(duration > 0)) {
    std::fprintf(stderr, "obstruction-reuse-table: vehicles, runs >= 1 and duration > 0\n");
    return 2;
  }
  std::vector<double> reuses;
  std::stringstream ss(reuse_list);
  for (std::string item; std::getline(ss, item, ',');) {
    char* end = nullptr;
    const double x = std::strtod(item.c_str(), &end);
    if (end == item.c_str() || *end != '\0' || !(x >= 0)) {
      std::fprintf(stderr, "obstruction-reuse-table: --reuse: '%s' is not a distance >= 0\n",
                   item.c_str());
      return 2;
    }
    reuses.push_back(x);
  }
  std::printf(
      "| reuse distance | deliveries per run | cache hits | \\|error\\| median | 95th pct | "
      "99th pct | max | share over 1 dB | flow packets received per run | CPU s per run |\n");
  std::printf("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (double x : reuses) {
    Row r = Measure(static_cast<uint32_t>(vehicles), duration, static_cast<int>(runs), x);
    double over = 0;
    for (double e : r.abs_err_db) over += e > 1.0 ? 1 : 0;
    const double n = static_cast<double>(r.abs_err_db.size());
    const double share = n > 0 ? over / n : NAN;
    const double med = Percentile(r.abs_err_db, 0.5), p95 = Percentile(r.abs_err_db, 0.95),
                 p99 = Percentile(r.abs_err_db, 0.99);
    const double mx =
        r.abs_err_db.empty() ? NAN : *std::max_element(r.abs_err_db.begin(), r.abs_err_db.end());
    std::printf(
        "| %s | %.0f | %.1f %% | %.3f dB | %.3f dB | %.3f dB | %.2f dB | %.2f %% | %s | %s |\n",
        Label(x).c_str(), Mean(r.deliveries), 100 * Mean(r.hit_rate), med, p95, p99, mx,
        100 * share, MeanText(r.flow_rx, 1).c_str(), MeanText(r.cpu_s, 2).c_str());
    std::fflush(stdout);
  }
  return 0;
}
