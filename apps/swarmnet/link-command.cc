// `swarmnet link`: what the simulator's channel would make of one link, term
// by term. ComputeLinkReport (experiment/link-report.h) computes everything
// with the same propagation chain, obstruction, noise and error-rate models
// the PHY uses; this file only parses options and prints.
// docs/swarmnet-link.md documents the output.
#include "link-command.h"

#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "swarmnet/core/geometry/obstacle.h"
#include "swarmnet/core/geometry/vec2.h"
#include "swarmnet/experiment/link-report.h"
#include "swarmnet/wifi/phy/frame-duration.h"
#include "swarmnet/wifi/phy/wifi-mode.h"
#include "swarmnet/wifi/phy/wifi-phy.h"
#include "swarmnet/wifi/propagation/knife-edge.h"

namespace swarmnet::cli {
namespace {

// The largest PSDU the DSSS, HR/DSSS and OFDM PHYs carry: aMPDUMaxLength /
// aPSDUMaxLength = 4095 octets (IEEE Std 802.11-2016, PHY characteristics
// tables of Clauses 15, 16 and 17).
constexpr uint32_t kMaxPsduBytes = 4095;

// Exactly `n` comma-separated finite numbers, or nullopt. std::from_chars
// accepts "nan" and "inf", hence the explicit isfinite.
std::optional<std::vector<double>> ParseNumbers(std::string_view text, size_t n) {
  std::vector<double> out;
  size_t pos = 0;
  while (true) {
    const size_t comma = text.find(',', pos);
    const std::string_view field =
        text.substr(pos, comma == std::string_view::npos ? std::string_view::npos : comma - pos);
    double v = 0;
    const char* end = field.data() + field.size();
    const auto [ptr, ec] = std::from_chars(field.data(), end, v);
    if (ec != std::errc() || ptr != end || !std::isfinite(v)) return std::nullopt;
    out.push_back(v);
    if (comma == std::string_view::npos) break;
    pos = comma + 1;
  }
  if (out.size() != n) return std::nullopt;
  return out;
}

// CLI11 validators see the raw string and prefix their message with the
// option's name, so every bad value is reported as "--option: what is allowed".
CLI::Validator TupleCheck(size_t n, std::string shape, bool positive_last) {
  return CLI::Validator(
      [=](std::string& s) -> std::string {
        const auto v = ParseNumbers(s, n);
        if (!v) {
          return "expected " + shape + " (" + std::to_string(n) +
                 " finite numbers separated by commas), got '" + s + "'";
        }
        if (positive_last && !(v->back() > 0)) {
          return "the radius must be > 0, got '" + s + "'";
        }
        return "";
      },
      "");
}

// A finite number above (strict) or at least `min`.
CLI::Validator NumberCheck(std::optional<double> min, bool strict) {
  return CLI::Validator(
      [=](std::string& s) -> std::string {
        const auto v = ParseNumbers(s, 1);
        const bool in_range = v && (!min || (strict ? (*v)[0] > *min : (*v)[0] >= *min));
        if (in_range) return "";
        std::string want = "a finite number";
        if (min) want += (strict ? " > " : " >= ") + CLI::detail::to_string(*min);
        return "expected " + want + ", got '" + s + "'";
      },
      "");
}

CLI::Validator IntegerCheck(uint32_t min, uint32_t max) {
  return CLI::Validator(
      [=](std::string& s) -> std::string {
        uint64_t v = 0;
        const char* end = s.data() + s.size();
        const auto [ptr, ec] = std::from_chars(s.data(), end, v);
        if (ec == std::errc() && ptr == end && v >= min && v <= max) return "";
        return "expected an integer in " + std::to_string(min) + ".." + std::to_string(max) +
               ", got '" + s + "'";
      },
      "");
}

Vec2 ToPoint(const std::string& text) {
  const auto v = ParseNumbers(text, 2);  // validated by TupleCheck
  return {(*v)[0], (*v)[1]};
}

std::string FormatPoint(Vec2 p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%g, %g)", p.x, p.y);
  return buf;
}

class LinkCommand final : public Command {
 public:
  void Configure(CLI::App& app) override;
  int Run() override;

 private:
  LinkReport Compute() const;

  std::string from_, to_;
  std::vector<std::string> obstacles_;
  std::string standard_ = "80211b";
  uint32_t channel_ = 0;  // 0: channel 1 (2.4 GHz) or 36 (802.11a), as WifiPhyConfig
  double frequency_hz_ = 0;
  double tx_power_dbm_ = WifiPhyConfig{}.tx_power_dbm;
  double noise_figure_db_ = WifiPhyConfig{}.noise_figure_db;
  std::string loss_ = "log-distance";
  double exponent_ = 3;
  // The simulation's default channel (WifiChannelHelper, ns-3's default):
  // 46.6777 dB at 1 m, whatever the carrier, so the tool and a run agree.
  double reference_loss_db_ = 46.6777;
  double antenna_height_m_ = LinkEnds{}.tx_height_m;
  std::string knife_edge_ = "exact";
  std::string multi_edge_ = "deygout";
  double db_per_meter_ = 0;
  uint32_t packet_bytes_ = 1000;
  std::string preamble_ = "long";
  bool json_ = false;
};

void LinkCommand::Configure(CLI::App& app) {
  app.footer(
      "Prints distance, each loss term of the propagation chain, every obstacle reaching into "
      "the first Fresnel zone (h, v, J(v)), received power, noise floor, SNR and the packet "
      "success rate at each rate of the standard. See docs/swarmnet-link.md.\n"
      "Example: swarmnet link --from 0,0 --to 20,0 --obstacle 10,0.5,3 --json");
  app.add_option("--from", from_, "transmitter position (m)")
      ->required()
      ->type_name("X,Y")
      ->check(TupleCheck(2, "X,Y", false));
  app.add_option("--to", to_, "receiver position (m)")
      ->required()
      ->type_name("X,Y")
      ->check(TupleCheck(2, "X,Y", false));
  app.add_option("--obstacle", obstacles_,
                 "circular obstacle: centre and radius (m); repeat for several")
      ->type_name("CX,CY,R")
      ->check(TupleCheck(3, "CX,CY,R", true));
  app.add_option("--standard", standard_, "802.11 PHY whose rates are evaluated")
      ->capture_default_str()
      ->check(CLI::IsMember(EnumChoices<WifiStandard>()));
  auto* channel = app.add_option("--channel", channel_,
                                 "channel number; its centre frequency is the carrier "
                                 "(default 1, or 36 for 80211a)")
                      ->check(IntegerCheck(1, 200));
  app.add_option("--frequency", frequency_hz_, "carrier frequency (Hz), instead of --channel")
      ->type_name("HZ")
      ->check(NumberCheck(0.0, true))
      ->excludes(channel);
  app.add_option("--tx-power", tx_power_dbm_, "transmit power (dBm)")
      ->type_name("DBM")
      ->capture_default_str()
      ->check(NumberCheck(std::nullopt, false));
  app.add_option("--noise-figure", noise_figure_db_, "receiver noise figure (dB)")
      ->type_name("DB")
      ->capture_default_str()
      ->check(NumberCheck(0.0, false));
  app.add_option("--loss", loss_, "distance law, the first term of the chain")
      ->capture_default_str()
      ->check(CLI::IsMember(EnumChoices<PathLossLaw>()));
  app.add_option("--reference-loss", reference_loss_db_,
                 "log-distance loss at 1 m (dB); the default is the simulator's default channel")
      ->type_name("DB")
      ->capture_default_str();
  app.add_option("--exponent", exponent_, "log-distance path-loss exponent n")
      ->type_name("N")
      ->capture_default_str()
      ->check(NumberCheck(0.0, false));
  app.add_option("--antenna-height", antenna_height_m_,
                 "height of both antennas (m), used by two-ray")
      ->type_name("M")
      ->capture_default_str()
      ->check(NumberCheck(0.0, true));
  app.add_option("--knife-edge", knife_edge_, "J(v): exact (ITU-R P.526 eq. 31) or approx (eq. 32)")
      ->capture_default_str()
      ->check(CLI::IsMember(EnumChoices<KnifeEdgeMethod>()));
  app.add_option("--multi-edge", multi_edge_, "how several obstacles combine")
      ->capture_default_str()
      ->check(CLI::IsMember(EnumChoices<MultiEdgeMethod>()));
  app.add_option("--db-per-meter", db_per_meter_,
                 "extra loss per metre of line of sight inside obstacles (dB/m)")
      ->type_name("DB")
      ->capture_default_str()
      ->check(NumberCheck(0.0, false));
  app.add_option("--packet-size", packet_bytes_, "PSDU length for the success rate (bytes)")
      ->type_name("BYTES")
      ->capture_default_str()
      ->check(IntegerCheck(1, kMaxPsduBytes));
  app.add_option("--preamble", preamble_, "DSSS PLCP preamble (OFDM has one format)")
      ->capture_default_str()
      ->check(CLI::IsMember(EnumChoices<Preamble>()));
  app.add_flag("--json", json_, "print JSON instead of a table");
}

LinkReport LinkCommand::Compute() const {
  LinkQuery q;
  q.from = ToPoint(from_);
  q.to = ToPoint(to_);
  if (!(Distance(q.from, q.to) > 0)) {
    throw UsageError("--from and --to are the same point (" + from_ +
                     "); a link needs a distance > 0");
  }
  q.standard = *ParseEnum<WifiStandard>(standard_);  // checked by IsMember
  q.channel = channel_;
  q.frequency_hz = frequency_hz_;
  q.tx_power_dbm = tx_power_dbm_;
  q.noise_figure_db = noise_figure_db_;
  q.antenna_height_m = antenna_height_m_;
  for (const std::string& o : obstacles_) {
    const auto v = ParseNumbers(o, 3);  // validated by TupleCheck
    q.obstacles.push_back(Obstacle::Circle({(*v)[0], (*v)[1]}, (*v)[2]));
  }
  q.chain.law = *ParseEnum<PathLossLaw>(loss_);
  q.chain.log_distance_exponent = exponent_;
  q.chain.log_distance_reference_loss_db = reference_loss_db_;
  q.chain.obstruction = {.knife_edge = *ParseEnum<KnifeEdgeMethod>(knife_edge_),
                         .multi_edge = *ParseEnum<MultiEdgeMethod>(multi_edge_),
                         .db_per_meter_inside = db_per_meter_};
  q.packet_bytes = packet_bytes_;
  q.preamble = *ParseEnum<Preamble>(preamble_);
  // Vehicles never enter obstacles (paper, Sec. II), so an end inside one is
  // most likely a typo; the diffraction numbers for it mean little.
  for (size_t id = 0; id < q.obstacles.size(); ++id) {
    for (const auto& [name, p] : {std::pair{"--from", q.from}, std::pair{"--to", q.to}}) {
      if (q.obstacles[id].Contains(p)) {
        std::fprintf(stderr, "swarmnet link: warning: %s %s lies inside obstacle %zu\n", name,
                     FormatPoint(p).c_str(), id);
      }
    }
  }
  try {
    return ComputeLinkReport(q);
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    // The library names the channel; the user typed --channel.
    throw UsageError(what.rfind("channel ", 0) == 0 ? "--" + what : what);
  }
}

void PrintTable(const LinkReport& b) {
  std::printf("Link %s -> %s\n", FormatPoint(b.query.from).c_str(),
              FormatPoint(b.query.to).c_str());
  std::printf("  %-24s %10.3f m\n", "distance", b.distance_m);
  if (b.channel) {
    std::printf("  %-24s %10.3f MHz  (%s channel %u, wavelength %.4f m)\n", "carrier",
                b.frequency_hz * 1e-6, std::string(StandardName(b.query.standard)).c_str(),
                *b.channel, b.wavelength_m);
  } else {
    std::printf("  %-24s %10.3f MHz  (wavelength %.4f m)\n", "carrier", b.frequency_hz * 1e-6,
                b.wavelength_m);
  }
  std::printf("  %-24s %10.2f dBm\n", "tx power", b.query.tx_power_dbm);

  std::printf("\nPropagation chain\n");
  for (const auto& [name, db] : b.terms) std::printf("  %-24s %10.2f dB\n", name.c_str(), db);
  std::printf("  %-24s %10.2f dB\n", "total", b.total_loss_db);

  std::printf("\nObstacles reaching into the first Fresnel zone (v > %.2f)\n", kKnifeEdgeNoLossV);
  if (b.edges.empty()) {
    std::printf("  none\n");
  } else {
    std::printf("  %3s  %-18s %7s %8s %8s %7s %7s %9s\n", "id", "centre, R (m)", "d1 (m)", "h (m)",
                "r1 (m)", "v", "J (dB)", "inside(m)");
    for (const EdgeReport& e : b.edges) {
      const Obstacle& o = b.query.obstacles[static_cast<size_t>(e.obstacle_id)];
      char where[64];
      std::snprintf(where, sizeof where, "%s, %g", FormatPoint(o.Center()).c_str(), o.Radius());
      std::printf("  %3d  %-18s %7.2f %8.3f %8.3f %7.3f %7.2f %9.2f\n", e.obstacle_id, where, e.d1,
                  e.h, e.r1, e.v, e.loss_db, e.inside_m);
    }
  }

  std::printf("\n  %-24s %10.2f dBm\n", "received power", b.rx_power_dbm);
  std::printf("  %-24s %10.2f dBm  (%g MHz, noise figure %g dB)\n", "noise floor", b.noise_dbm,
              b.noise_bandwidth_hz * 1e-6, b.query.noise_figure_db);
  std::printf("  %-24s %10.2f dB\n", "SNR", b.snr_db);

  std::printf("\nPacket success rate, %u-byte PSDU, %s preamble\n", b.query.packet_bytes,
              std::string(EnumToString(b.query.preamble)).c_str());
  std::printf("  %6s  %-20s %9s %9s\n", "Mbit/s", "mode", "SNR (dB)", "success");
  for (const LinkReport::Rate& r : b.rates) {
    std::printf("  %6g  %-20s %9.2f %9.6f\n", r.mode->DataRateMbps(),
                std::string(r.mode->name).c_str(), r.snr_db, r.success_rate);
  }
}

nlohmann::ordered_json ToJson(const LinkReport& b) {
  using nlohmann::ordered_json;
  ordered_json j;
  j["from"] = {b.query.from.x, b.query.from.y};
  j["to"] = {b.query.to.x, b.query.to.y};
  j["distance_m"] = b.distance_m;
  j["standard"] = StandardName(b.query.standard);
  j["channel"] = b.channel ? ordered_json(*b.channel) : ordered_json(nullptr);
  j["frequency_hz"] = b.frequency_hz;
  j["wavelength_m"] = b.wavelength_m;
  j["tx_power_dbm"] = b.query.tx_power_dbm;
  ordered_json terms = ordered_json::object();
  for (const auto& [name, db] : b.terms) terms[name] = db;
  j["terms"] = terms;
  j["path_loss_db"] = b.path_loss_db;
  j["obstruction_loss_db"] = b.obstruction_loss_db;
  j["total_loss_db"] = b.total_loss_db;
  ordered_json obstacles = ordered_json::array();
  for (const EdgeReport& e : b.edges) {
    const Obstacle& o = b.query.obstacles[static_cast<size_t>(e.obstacle_id)];
    obstacles.push_back({{"id", e.obstacle_id},
                         {"center", {o.Center().x, o.Center().y}},
                         {"radius", o.Radius()},
                         {"d1", e.d1},
                         {"d2", e.d2},
                         {"h", e.h},
                         {"r1", e.r1},
                         {"v", e.v},
                         {"loss_db", e.loss_db},
                         {"inside_m", e.inside_m}});
  }
  j["obstacles"] = obstacles;
  j["rx_power_dbm"] = b.rx_power_dbm;
  j["noise_bandwidth_hz"] = b.noise_bandwidth_hz;
  j["noise_figure_db"] = b.query.noise_figure_db;
  j["noise_dbm"] = b.noise_dbm;
  j["snr_db"] = b.snr_db;
  j["packet_size_bytes"] = b.query.packet_bytes;
  j["preamble"] = std::string(EnumToString(b.query.preamble));
  ordered_json rates = ordered_json::array();
  for (const LinkReport::Rate& r : b.rates) {
    rates.push_back({{"mbps", r.mode->DataRateMbps()},
                     {"mode", r.mode->name},
                     {"noise_dbm", r.noise_dbm},
                     {"snr_db", r.snr_db},
                     {"success_rate", r.success_rate}});
  }
  j["rates"] = rates;
  return j;
}

int LinkCommand::Run() {
  const LinkReport budget = Compute();
  if (json_) {
    std::printf("%s\n", ToJson(budget).dump(2).c_str());
  } else {
    PrintTable(budget);
  }
  return 0;
}

}  // namespace

std::unique_ptr<Command> MakeLinkCommand() { return std::make_unique<LinkCommand>(); }

}  // namespace swarmnet::cli
