// Scenario files (experiment/src/scenario): the built-in TOML files agree
// with PaperScenario key by key, every key round-trips through ToToml, and
// every kind of bad input is a ScenarioError naming file, line and key.
#include "swarmnet/experiment/scenario/scenario-file.h"

#include <gtest/gtest.h>

#include <array>

#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace swarmnet::scenario {
namespace {

std::string ErrorOf(const std::string& toml, const std::vector<std::string>& sets = {}) {
  try {
    ParseScenario(toml, "t.toml", sets);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "no error";
}

// A valid small scenario to break one key at a time.
const char* kBase = R"(name = "small"
[world]
server = [2, 38]
[world.area]
min = [0, 0]
max = [40, 40]
[vehicles]
starts = [[2, 2], [5, 2]]
[target]
center = [30, 30]
radius = 2
[[world.obstacles]]
center = [20, 20]
radius = 3
[[flows]]
id = 1
src = 0
dst = 1
)";

TEST(ScenarioFile, BuiltinFilesMatchPaperScenario) {
  for (int n = 2; n <= 5; ++n) {
    const std::string path =
        std::string(SWARMNET_SCENARIOS_DIR) + "/fig" + std::to_string(n) + ".toml";
    std::ifstream in(path);
    ASSERT_TRUE(in) << path;
    std::stringstream ss;
    ss << in.rdbuf();
    const SwarmScenario parsed = ParseScenario(ss.str(), path);
    SwarmScenario paper = PaperScenario(n);
    const auto a = EffectiveParams(parsed);
    const auto b = EffectiveParams(paper);
    ASSERT_EQ(a.size(), b.size()) << path;
    for (size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i], b[i]) << path << " differs from PaperScenario(" << n << ")";
    }
    // The figures differ from each other where the paper says they do.
    const auto builtin = FindBuiltin("fig" + std::to_string(n));
    ASSERT_TRUE(builtin);
    EXPECT_EQ(EffectiveParams(*builtin), b);
  }
  EXPECT_NE(EffectiveParams(PaperScenario(2)), EffectiveParams(PaperScenario(3)));
}

TEST(ScenarioFile, EveryFieldRoundTripsThroughToml) {
  SwarmScenario s = PaperScenario(5);
  s.name = "round \"trip\"";
  s.obstacles.push_back({{35, 35}, 0, {{34, 34}, {36, 34}, {35, 36.5}}});
  s.threats[0].phase = std::numbers::pi / 3;  // not short in decimal
  s.exchange = ExchangeMode::kInband;
  s.dsr.request_period = MilliSeconds(123);
  s.dsr.discovery_hop_limit = 7;
  s.rts_cts = true;
  s.interference = InterferenceModel::kNoDespreading;
  s.capture = CaptureModel::kMargin;
  s.capture_margin_db = 6.5;
  s.weights.link = 250;
  s.terms.link = {.threshold_db = -2.5, .margin_db = 4};
  s.link_pairs = "neighbours";
  s.seed = 12345678901234ULL;
  s.step.method = StepMethod::kProximal;
  s.step.proximal_iterations = 17;
  s.step.proximal_tolerance = 1e-7;
  const SwarmScenario back = ParseScenario(ToToml(s), "dump.toml");
  EXPECT_EQ(EffectiveParams(back), EffectiveParams(s));
  EXPECT_EQ(back.step.method, StepMethod::kProximal);
  EXPECT_EQ(back.step.proximal_iterations, 17);
  EXPECT_EQ(back.step.proximal_tolerance, 1e-7);
  EXPECT_EQ(back.dsr.request_period, MilliSeconds(123));
  EXPECT_EQ(back.threats[0].phase, std::numbers::pi / 3);  // exact: shortest round-trip digits
  EXPECT_EQ(back.obstacles.back().vertices.size(), 3u);
  EXPECT_EQ(back.interference, InterferenceModel::kNoDespreading);
  EXPECT_EQ(back.capture, CaptureModel::kMargin);
  EXPECT_EQ(back.capture_margin_db, 6.5);
  EXPECT_EQ(back.weights.link, 250);
  EXPECT_EQ(back.terms.link.threshold_db, -2.5);
  EXPECT_EQ(back.terms.link.margin_db, 4);
  EXPECT_EQ(back.link_pairs, "neighbours");
}

// radio.delivery_floor_dbm (issue #16): at the channel's default it is not
// printed (a scenario from before the key prints and digests as it did);
// otherwise it round-trips, and both the parser and Validate bound it.
TEST(ScenarioFile, DeliveryFloorPrintedOnlyWhenNotTheDefault) {
  SwarmScenario s = PaperScenario(3);
  EXPECT_EQ(ToToml(s).find("delivery_floor_dbm"), std::string::npos);
  for (const auto& [k, v] : EffectiveParams(s)) EXPECT_NE(k, "radio.delivery_floor_dbm");
  ApplySet(s, "radio.delivery_floor_dbm=-101");
  const std::string toml = ToToml(s);
  EXPECT_NE(toml.find("delivery_floor_dbm = -101"), std::string::npos) << toml;
  const SwarmScenario back = ParseScenario(toml, "dump.toml");
  EXPECT_EQ(back.delivery_floor_dbm, -101);
  EXPECT_EQ(EffectiveParams(back), EffectiveParams(s));
  EXPECT_THROW(ApplySet(s, "radio.delivery_floor_dbm=5"), ScenarioError);
  EXPECT_THROW(ApplySet(s, "radio.delivery_floor_dbm=-250"), ScenarioError);
  SwarmScenario c = PaperScenario(3);
  c.delivery_floor_dbm = std::nan("");
  EXPECT_THROW(c.Validate(), std::invalid_argument);
}

// controller.terms.link.pairs: a mode name or an explicit list of vehicle
// index pairs, from a file, --set and C++, printed back as written.
TEST(ScenarioFile, LinkPairsTakeAnExplicitList) {
  const SwarmScenario f = ParseScenario(
      "base = \"fig2\"\n[controller.terms.link]\npairs = [[0, 1], [3, 2]]\n", "pairs.toml");
  EXPECT_EQ(f.link_pairs.mode, "list");
  const std::vector<std::array<uint32_t, 2>> want{{0, 1}, {3, 2}};
  EXPECT_EQ(f.link_pairs.list, want);
  const std::string toml = ToToml(f);
  EXPECT_NE(toml.find("pairs = [[0, 1], [3, 2]]\n"), std::string::npos) << toml;
  const SwarmScenario back = ParseScenario(toml, "dump.toml");
  EXPECT_EQ(back.link_pairs, f.link_pairs);
  EXPECT_EQ(EffectiveParams(back), EffectiveParams(f));
  bool listed = false;
  for (const auto& [k, v] : EffectiveParams(f)) {
    if (k == "controller.terms.link.pairs") listed = v == "[[0, 1], [3, 2]]";
  }
  EXPECT_TRUE(listed);
  // --set: the value is TOML, so the list is written as in a file.
  SwarmScenario set = PaperScenario(2);
  ApplySet(set, "controller.terms.link.pairs=[[1, 2]]");
  EXPECT_EQ(set.link_pairs, LinkPairs(std::vector<std::array<uint32_t, 2>>{{1, 2}}));
  set.Validate();
  ApplySet(set, "controller.terms.link.pairs=neighbours");
  EXPECT_EQ(set.link_pairs, "neighbours");
  EXPECT_TRUE(set.link_pairs.list.empty());
  EXPECT_THROW(ApplySet(set, "controller.terms.link.pairs=[[1, 2, 3]]"), ScenarioError);
  EXPECT_THROW(ApplySet(set, "controller.terms.link.pairs=[1, 2]"), ScenarioError);
  EXPECT_THROW(LoadScenario("fig2", {"controller.terms.link.pairs=[[1, 1]]"}), ScenarioError);
  // C++: the same checks in Validate().
  SwarmScenario c = PaperScenario(2);
  c.link_pairs = std::vector<std::array<uint32_t, 2>>{{0, 3}, {1, 2}};
  EXPECT_NO_THROW(c.Validate());
  for (const auto& bad : std::vector<std::vector<std::array<uint32_t, 2>>>{
           {{0, 4}}, {{2, 2}}, {{0, 1}, {1, 0}}, {}}) {
    c.link_pairs = bad;
    EXPECT_THROW(c.Validate(), std::invalid_argument);
  }
  c.link_pairs = "everyone";
  EXPECT_THROW(c.Validate(), std::invalid_argument);
  c.link_pairs = "flows";
  c.link_pairs.list = {{0, 1}};  // a list without mode "list"
  EXPECT_THROW(c.Validate(), std::invalid_argument);
}

// The connectivity term's keys: absent from the printed form and the params
// while its weight is 0 (a scenario prints and digests as before the term
// existed), present and round-tripping when it is on.
TEST(ScenarioFile, ConnectivityKeysPrintedOnlyWhenTheTermIsOn) {
  SwarmScenario s = PaperScenario(3);
  // ([connectivity] is the link-graph measurement's section, always printed.)
  EXPECT_EQ(ToToml(s).find("[controller.terms.connectivity]"), std::string::npos);
  EXPECT_EQ(ToToml(s).find("\nconnectivity = "), std::string::npos);
  for (const auto& [k, v] : EffectiveParams(s)) {
    EXPECT_EQ(k.find("controller.terms.connectivity"), std::string::npos) << k;
    EXPECT_NE(k, "controller.weights.connectivity");
  }
  // Setting a parameter without the weight changes nothing printed.
  ApplySet(s, "controller.terms.connectivity.lambda2_min=0.8");
  EXPECT_EQ(ToToml(s), ToToml(PaperScenario(3)));
  ApplySet(s, "controller.weights.connectivity=200");
  ApplySet(s, "controller.terms.connectivity.threshold_db=6.5");
  ApplySet(s, "controller.terms.connectivity.width_db=12");
  ApplySet(s, "controller.terms.connectivity.max_neighbours=5");
  const std::string toml = ToToml(s);
  EXPECT_NE(toml.find("connectivity = 200"), std::string::npos) << toml;
  EXPECT_NE(toml.find("[controller.terms.connectivity]\nthreshold_db = 6.5\nwidth_db = 12\n"
                      "lambda2_min = 0.8\nmax_neighbours = 5\n"),
            std::string::npos)
      << toml;
  const SwarmScenario back = ParseScenario(toml, "dump.toml");
  EXPECT_EQ(back.weights.connectivity, 200);
  EXPECT_EQ(back.terms.connectivity.lambda2_min, 0.8);
  EXPECT_EQ(back.terms.connectivity.max_neighbours, 5u);
  EXPECT_EQ(EffectiveParams(back), EffectiveParams(s));
  EXPECT_THROW(ApplySet(s, "controller.terms.connectivity.width_db=0"), ScenarioError);
  EXPECT_THROW(ApplySet(s, "controller.terms.connectivity.max_neighbours=65"), ScenarioError);
  SwarmScenario c = PaperScenario(3);
  c.terms.connectivity.lambda2_min = -1;
  EXPECT_THROW(c.Validate(), std::invalid_argument);
}

TEST(ScenarioFile, RelaysRoundTripAndStayOutOfTheTomlWhenDefault) {
  SwarmScenario s = PaperScenario(3);
  // Defaults: no [relays] section, so the TOML (and ContentDigest) of a
  // scenario without relays is what it was before relays existed.
  EXPECT_EQ(ToToml(s).find("[relays]"), std::string::npos);
  s.relays.mode = RelayMode::kEvent;
  s.relays.count = 3;
  s.relays.altitude = 35.5;
  s.relays.hold_time = 2.5;
  s.relays.max_retries = 0;
  s.relays.planner = RelayPlannerKind::kChainCover;
  s.relays.r_ground = 7.5;
  const std::string toml = ToToml(s);
  EXPECT_NE(toml.find("planner = \"chain-cover\""), std::string::npos) << toml;
  EXPECT_NE(toml.find("r_ground = 7.5"), std::string::npos) << toml;
  EXPECT_NE(toml.find("[relays]\nmode = \"event\""), std::string::npos) << toml;
  const SwarmScenario back = ParseScenario(toml, "dump.toml");
  EXPECT_EQ(back.relays, s.relays);
  EXPECT_EQ(EffectiveParams(back), EffectiveParams(s));
  SwarmScenario set = PaperScenario(3);
  ApplySet(set, "relays.mode=always");
  EXPECT_EQ(set.relays.mode, RelayMode::kAlways);
  EXPECT_THROW(ApplySet(set, "relays.mode=sometimes"), ScenarioError);
  ApplySet(set, "relays.planner=chain-cover");
  EXPECT_EQ(set.relays.planner, RelayPlannerKind::kChainCover);
  EXPECT_THROW(ApplySet(set, "relays.planner=kmeans"), ScenarioError);
  EXPECT_THROW(ApplySet(set, "relays.r_ground=-1"), ScenarioError);
}

// The request criteria's keys (issue #15): at their defaults a relay
// scenario prints as it did before they existed; set, they round-trip
// through ToToml, --set (array, one name, the params rows' comma form).
TEST(ScenarioFile, RelayCriteriaRoundTripAndStayOutOfTheTomlWhenDefault) {
  SwarmScenario s = PaperScenario(3);
  s.relays.mode = RelayMode::kEvent;
  std::string toml = ToToml(s);
  for (const char* key : {"criteria", "link_snr_db", "snr_margin_db"}) {
    EXPECT_EQ(toml.find(key), std::string::npos) << key;
  }
  s.relays.criteria.bits =
      RelayCriteria::Bit(RelayCriterion::kSnrMargin) | RelayCriteria::Bit(RelayCriterion::kLoss);
  s.relays.link_snr_db = 12.5;
  s.relays.snr_margin_db = 0;
  toml = ToToml(s);
  EXPECT_NE(toml.find("criteria = [\"loss\", \"snr_margin\"]"), std::string::npos) << toml;
  EXPECT_NE(toml.find("link_snr_db = 12.5"), std::string::npos) << toml;
  const SwarmScenario back = ParseScenario(toml, "dump.toml");
  EXPECT_EQ(back.relays, s.relays);
  EXPECT_EQ(EffectiveParams(back), EffectiveParams(s));
  std::string plain;
  for (const auto& [k, v] : EffectiveParams(s)) {
    if (k == "relays.criteria") plain = v;
  }
  EXPECT_EQ(plain, "loss,snr_margin");
  SwarmScenario set = PaperScenario(3);
  ApplySet(set, "relays.criteria=" + plain);
  EXPECT_EQ(set.relays.criteria, s.relays.criteria);
  ApplySet(set, "relays.criteria=articulation");
  EXPECT_EQ(set.relays.criteria.bits, RelayCriteria::Bit(RelayCriterion::kArticulation));
  ApplySet(set, R"(relays.criteria=["discovery", "articulation"])");
  EXPECT_EQ(set.relays.criteria.bits, RelayCriteria::Bit(RelayCriterion::kDiscovery) |
                                          RelayCriteria::Bit(RelayCriterion::kArticulation));
  EXPECT_THROW(ApplySet(set, "relays.criteria=[]"), ScenarioError);
  EXPECT_THROW(ApplySet(set, "relays.criteria=loss,,discovery"), ScenarioError);
  EXPECT_THROW(ApplySet(set, R"(relays.criteria=["loss", "loss"])"), ScenarioError);
  EXPECT_THROW(ApplySet(set, "relays.criteria=bridge"), ScenarioError);
}

TEST(ScenarioFile, EffectiveParamsListsEveryDocumentedKey) {
  SwarmScenario s = PaperScenario(5);
  s.faults.push_back({});  // the built-ins have no [[faults]]; one lists its keys
  const auto params = EffectiveParams(s);
  std::set<std::string> names;
  for (const auto& [k, v] : params) names.insert(k);
  for (const auto& k : DocumentedKeys()) {
    std::string key = k.key;
    if (const size_t n = key.find(".N."); n != std::string::npos) key.replace(n, 3, ".0.");
    // The swarm.* keys are listed only when the generator is on (below), the
    // connectivity term's only when its weight is > 0 (ConnectivityKeys...).
    const bool hidden = key.rfind("swarm.", 0) == 0 ||
                        key.rfind("controller.terms.connectivity.", 0) == 0 ||
                        key == "controller.weights.connectivity" ||
                        key == "radio.obstruction_reuse_m" || key == "radio.delivery_floor_dbm";
    EXPECT_EQ(names.count(key), hidden ? 0u : 1u) << key;
  }
  EXPECT_EQ(names.size(), params.size()) << "duplicate parameter names";
}

// With swarm.vehicles > 0 the params list the swarm.* keys instead of the
// generated world, and the generated keys cannot be set.
TEST(SwarmScenario, ParamsListTheGeneratorNotTheWorld) {
  const SwarmScenario s = SwarmWorldScenario(8);
  std::set<std::string> names;
  for (const auto& [k, v] : EffectiveParams(s)) names.insert(k);
  for (const auto& k : DocumentedKeys()) {
    if (k.key.rfind("swarm.", 0) == 0) {
      EXPECT_TRUE(names.count(k.key)) << k.key;
    }
  }
  for (const char* gone : {"world.obstacles.0.center", "vehicles.starts", "flows.0.src",
                           "target.center", "world.area.max", "world.server"}) {
    EXPECT_EQ(names.count(gone), 0u) << gone;
  }
  EXPECT_THROW(LoadScenario("swarm", {"world.obstacles=[]"}), ScenarioError);
  EXPECT_THROW(LoadScenario("swarm", {"vehicles.starts=[[1, 1]]"}), ScenarioError);
  EXPECT_THROW(ParseScenario("base = \"swarm\"\n[target]\nradius = 1\n", "t.toml"), ScenarioError);
  // Turned off, the world is the user's again (the generated one stays
  // until replaced, and Validate() holds it to the new starts).
  EXPECT_THROW(LoadScenario("swarm", {"swarm.vehicles=0", "vehicles.starts=[[1, 1]]"}),
               ScenarioError);
  EXPECT_NO_THROW(
      LoadScenario("swarm", {"swarm.vehicles=0", "vehicles.starts=[[1, 1]]", "flows=[]"}));
}

// N = 4 is the paper's setting: its area, starts, target, server and flows.
TEST(SwarmScenario, FourVehiclesAreThePapersSetting) {
  const SwarmScenario s = SwarmWorldScenario(4);
  const SwarmScenario paper = PaperScenario(4);
  EXPECT_EQ(s.area, paper.area);
  EXPECT_EQ(s.vehicles, paper.vehicles);
  EXPECT_EQ(s.server, paper.server);
  EXPECT_EQ(s.target.center, paper.target.center);
  EXPECT_EQ(s.target.radius, paper.target.radius);
  EXPECT_EQ(s.obstacles.size(), 9u);
  EXPECT_EQ(s.threats.size(), 1u);
  ASSERT_EQ(s.flows.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(s.flows[i].src, paper.flows[i].src) << i;
    EXPECT_EQ(s.flows[i].dst, paper.flows[i].dst) << i;
    EXPECT_EQ(s.flows[i].rate_bps, 100e3);
  }
  EXPECT_EQ(s.algorithm, 2);
  EXPECT_EQ(s.exchange, ExchangeMode::kInband);
}

// Constant density, nothing overlapping, reproducible from the seed, and a
// --show file that rebuilds the same world.
TEST(SwarmScenario, GeneratedWorldScalesAndIsReproducible) {
  for (uint32_t n : {1u, 7u, 40u, 1000u}) {
    const SwarmScenario s = SwarmWorldScenario(n);
    EXPECT_NO_THROW(s.Validate()) << n;
    ASSERT_EQ(s.vehicles.size(), n);
    EXPECT_NEAR(s.area.Width() * s.area.Height(), 400.0 * n, 1e-6 * n);
    // At most a few of round(9 N / 4) find no place.
    const double want = std::round(9.0 * n / 4);
    EXPECT_LE(static_cast<double>(s.obstacles.size()), want);
    EXPECT_GE(static_cast<double>(s.obstacles.size()), 0.98 * want) << n;
    for (size_t i = 0; i < s.obstacles.size(); ++i) {
      for (size_t j = 0; j < i; ++j) {
        const double gap = Distance(s.obstacles[i].center, s.obstacles[j].center) -
                           s.obstacles[i].radius - s.obstacles[j].radius;
        ASSERT_GE(gap, 1.0) << "obstacles " << i << " and " << j << " at N = " << n;
      }
      for (const Vec2& p : s.vehicles) {
        ASSERT_GE(Distance(s.obstacles[i].center, p), s.obstacles[i].radius + 1.0);
      }
    }
    // Flows: three per group of 4, ends distinct and within the swarm.
    for (const FlowSpec& f : s.flows) {
      EXPECT_NE(f.src, f.dst);
      EXPECT_LT(f.dst, n);
    }
    if (n == 1000) {
      EXPECT_EQ(s.flows.size(), 750u);
    }
    const SwarmScenario again = SwarmWorldScenario(n);
    EXPECT_EQ(EffectiveParams(again), EffectiveParams(s));
    EXPECT_EQ(ToToml(again), ToToml(s));
    ASSERT_EQ(again.obstacles.size(), s.obstacles.size());
    for (size_t i = 0; i < s.obstacles.size(); ++i) {
      EXPECT_EQ(again.obstacles[i].center, s.obstacles[i].center);
    }
    const SwarmScenario back = ParseScenario(ToToml(s), "back.toml");
    EXPECT_EQ(EffectiveParams(back), EffectiveParams(s));
    ASSERT_EQ(back.obstacles.size(), s.obstacles.size());
    for (size_t i = 0; i < s.obstacles.size(); ++i) {
      EXPECT_EQ(back.obstacles[i].center, s.obstacles[i].center);
    }
  }
  const SwarmScenario a = SwarmWorldScenario(40, 1), b = SwarmWorldScenario(40, 2);
  EXPECT_NE(a.obstacles[0].center, b.obstacles[0].center);
  // run.run does not move the world: replications fly the same one.
  SwarmScenario r = *FindBuiltin("swarm");
  ApplySet(r, "run.run=5");
  EXPECT_EQ(r.obstacles[0].center, a.obstacles[0].center);
  // A C++ user who sets swarm.vehicles must generate the world.
  SwarmScenario raw = PaperScenario(4);
  raw.swarm.vehicles = 10;
  EXPECT_THROW(raw.Validate(), std::invalid_argument);
  GenerateSwarmWorld(raw);
  EXPECT_NO_THROW(raw.Validate());
}

TEST(ScenarioFile, BaseStartsFromABuiltin) {
  const SwarmScenario s = ParseScenario("base = \"fig3\"\n[run]\nduration = 7\n", "b.toml");
  SwarmScenario want = PaperScenario(3);
  want.duration = 7;
  want.name = "b.toml";
  EXPECT_EQ(EffectiveParams(s), EffectiveParams(want));
}

// A --set VALUE is one TOML value; a word that is not TOML is a string (as
// a sweep's string values arrive), but what looks like a number must be one.
TEST(ScenarioFile, SetTakesOneValueAndNumbersMustBeTomlNumbers) {
  SwarmScenario s = *FindBuiltin("fig2");
  ApplySet(s, "name=2024-01");
  EXPECT_EQ(s.name, "2024-01");
  ApplySet(s, "name=1.5.2");
  EXPECT_EQ(s.name, "1.5.2");
  ApplySet(s, "name=two words");
  EXPECT_EQ(s.name, "two words");
  ApplySet(s, "run.duration=1_000");
  EXPECT_EQ(s.duration, 1000);
  auto message = [&](const std::string& assignment) {
    try {
      ApplySet(s, assignment);
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("run.duration=1\nrun.seed=5"),
            "--set: run.duration: \"1\nrun.seed=5\" is more than one value; give KEY=VALUE "
            "once each");
  EXPECT_EQ(s.seed, 1u);
  EXPECT_NE(message("run.seed=18446744073709551615")
                .find("run.seed: \"18446744073709551615\" is "
                      "not a TOML value"),
            std::string::npos);
  EXPECT_NE(message("run.duration=1e400").find("run.duration: \"1e400\" is not a TOML value"),
            std::string::npos);
  EXPECT_NE(message("run.duration=[1, 2").find("is not a TOML value"), std::string::npos);
}

TEST(ScenarioFile, SetOverridesScalarsListItemsAndWholeLists) {
  const SwarmScenario s =
      ParseScenario(kBase, "t.toml",
                    {"controller.algorithm=2", "radio.data_rate_mbps=2", "radio.standard=80211b",
                     "exchange.mode=inband", "flows.0.rate_bps=1e5", "world.obstacles.0.radius = 4",
                     "run.snapshot=0.5", "controller.weights={goal = 2, threat = 5}",
                     "world.threats=[{center = [10, 30], radius = 2}]"});
  EXPECT_EQ(s.algorithm, 2);
  EXPECT_EQ(s.data_rate_mbps, 2);
  EXPECT_EQ(s.exchange, ExchangeMode::kInband);
  EXPECT_EQ(s.flows[0].rate_bps, 1e5);
  EXPECT_EQ(s.obstacles[0].radius, 4);
  EXPECT_EQ(s.step.slot, MilliSeconds(500));  // the control slot follows the snapshot
  EXPECT_EQ(s.weights.goal, 2);
  EXPECT_EQ(s.weights.threat, 5);
  EXPECT_EQ(s.weights.obstacle, 1);  // untouched
  ASSERT_EQ(s.threats.size(), 1u);
  EXPECT_EQ(s.threats[0].center.y, 30);
  EXPECT_EQ(AlgorithmName(s), "alg2-inband");
}

TEST(ScenarioFile, UnknownKeyNamesFileLineKeyAndAllowed) {
  const std::string e = ErrorOf(std::string(kBase) + "[radio]\ndata_rate = 2\n");
  EXPECT_NE(e.find("t.toml:20: radio.data_rate: unknown key"), std::string::npos) << e;
  EXPECT_NE(e.find("data_rate_mbps"), std::string::npos) << e;
  const std::string top = ErrorOf(std::string("colour = 1\n") + kBase);
  EXPECT_NE(top.find("t.toml:1: colour: unknown key"), std::string::npos) << top;
  const std::string item = ErrorOf(std::string(kBase) + "rate = 3\n");  // inside [[flows]]
  EXPECT_NE(item.find("t.toml:19: flows.0.rate: unknown key; allowed here: id, src"),
            std::string::npos)
      << item;
}

TEST(ScenarioFile, WrongTypeNamesWhatIsAllowed) {
  const std::string e = ErrorOf(std::string(kBase) + "[run]\nduration = \"long\"\n");
  EXPECT_NE(e.find("t.toml:20: run.duration: got a string; allowed: a number > 0"),
            std::string::npos)
      << e;
  std::string one = kBase;  // line 3 sets world.server
  one.replace(one.find("server = [2, 38]"), 16, "server = [1]");
  const std::string p = ErrorOf(one);
  EXPECT_NE(p.find("t.toml:3: world.server: got an array; allowed: [x, y]"), std::string::npos)
      << p;
  const std::string i = ErrorOf(std::string(kBase) + "[controller]\nalgorithm = 1.5\n");
  EXPECT_NE(i.find("controller.algorithm: got a float; allowed: an integer in 1..2"),
            std::string::npos)
      << i;
}

TEST(ScenarioFile, OutOfRangeNamesTheRange) {
  const std::string e = ErrorOf(std::string(kBase) + "[dsr]\nmax_salvage_count = 16\n");
  EXPECT_NE(e.find("t.toml:20: dsr.max_salvage_count: 16 is out of range; allowed: an integer "
                   "in 0..15"),
            std::string::npos)
      << e;
  const std::string r = ErrorOf(std::string(kBase) + "[radio]\nstandard = \"80211n\"\n");
  EXPECT_NE(r.find("radio.standard: \"80211n\" is not allowed; one of \"80211b|80211a|80211g\""),
            std::string::npos)
      << r;
  const std::string c = ErrorOf(std::string(kBase) + "[radio]\ncapture = \"sometimes\"\n");
  EXPECT_NE(c.find("t.toml:20: radio.capture: \"sometimes\" is not allowed; one of "
                   "\"none|margin|simple|collision\""),
            std::string::npos)
      << c;
  const std::string i = ErrorOf(std::string(kBase) + "[radio]\ninterference = \"loud\"\n");
  EXPECT_NE(i.find("radio.interference: \"loud\" is not allowed; one of "
                   "\"noise-like|no-despreading\""),
            std::string::npos)
      << i;
  const std::string m = ErrorOf(std::string(kBase) + "[radio]\ncapture_margin_db = -1\n");
  EXPECT_NE(m.find("radio.capture_margin_db: -1 is out of range"), std::string::npos) << m;
  const std::string n = ErrorOf(std::string(kBase) + "[run]\nsnapshot = -1\n");
  EXPECT_NE(n.find("t.toml:20: run.snapshot: -1 is out of range"), std::string::npos) << n;
}

// Keys that would change nothing are not offered (issue #14): R_e has one
// key (world.kill_radius), and DSR's network-layer acknowledgement settings
// are gone with the acknowledgements themselves.
TEST(ScenarioFile, KeysWithoutEffectAreUnknown) {
  const std::string k = ErrorOf(std::string(kBase) + "[controller.terms]\nkill_radius = 2\n");
  EXPECT_NE(k.find("controller.terms.kill_radius: unknown key"), std::string::npos) << k;
  for (const char* key :
       {"rexmt_buffer_size = 50", "max_maint_hold_time = 0.25", "max_maint_rexmt = 2",
        "try_passive_acks = 1", "passive_ack_timeout = 0.1"}) {
    const std::string e = ErrorOf(std::string(kBase) + "[dsr]\n" + key + "\n");
    EXPECT_NE(e.find("unknown key"), std::string::npos) << key << ": " << e;
  }
}

// Durations print as the exact decimal of their nanoseconds, so a params row
// can be matched with `WHERE value = 30` (issue #14: it held
// 30.000000000000004), and they parse back to the same nanoseconds.
TEST(ScenarioFile, DurationsPrintAsExactDecimals) {
  const SwarmScenario s = PaperScenario(2);
  const std::string toml = ToToml(s);
  EXPECT_NE(toml.find("\nsend_buffer_timeout = 30\n"), std::string::npos) << toml;
  EXPECT_NE(toml.find("\nnonprop_request_timeout = 0.03\n"), std::string::npos) << toml;
  std::map<std::string, std::string> params;
  for (const auto& [k, v] : EffectiveParams(s)) params[k] = v;
  EXPECT_EQ(params["dsr.send_buffer_timeout"], "30");
  EXPECT_EQ(params["dsr.nonprop_request_timeout"], "0.03");
  const SwarmScenario back = ParseScenario(toml, "round-trip.toml");
  EXPECT_EQ(back.dsr.send_buffer_timeout, s.dsr.send_buffer_timeout);
  EXPECT_EQ(back.dsr.nonprop_request_timeout, s.dsr.nonprop_request_timeout);
}

// Other numbers in params are the shortest decimal that reads back, without
// an exponent where that stays short: SQLite compares a TEXT value with a
// number as text, so "4e+05" would not match `WHERE value = 400000`.
TEST(ScenarioFile, ParamsNumbersMatchTheNumbersUsersWrite) {
  SwarmScenario s = PaperScenario(2);
  s.kill_radius = 0.1 + 0.2;  // not a short decimal: all 17 digits stay
  std::map<std::string, std::string> params;
  for (const auto& [k, v] : EffectiveParams(s)) params[k] = v;
  EXPECT_EQ(params["flows.0.rate_bps"], "400000");
  EXPECT_EQ(params["radio.tx_power_dbm"], "16.0206");
  EXPECT_EQ(params["world.kill_radius"], "0.30000000000000004");
  EXPECT_EQ(std::stod(params["world.kill_radius"]), 0.1 + 0.2);
  s.flows[0].rate_bps = 1e20;  // too long in fixed notation: the exponent form
  for (const auto& [k, v] : EffectiveParams(s)) params[k] = v;
  EXPECT_EQ(params["flows.0.rate_bps"], "1e+20");
}

// Input that used to pass the file checks and then fail while the stack was
// built (issue #14) is refused by Validate, naming the key and what it allows.
TEST(ScenarioFile, ModelRulesAreInputErrors) {
  const std::string rate = ErrorOf(std::string(kBase) + "[radio]\ndata_rate_mbps = 6\n");
  EXPECT_NE(rate.find("t.toml:20: radio.data_rate_mbps: 6 Mbit/s is not a rate of 802.11b; "
                      "allowed: 1, 2, 5.5, 11"),
            std::string::npos)
      << rate;
  const std::string ctl = ErrorOf(std::string(kBase) + "[radio]\ncontrol_rate_mbps = 54\n");
  EXPECT_NE(ctl.find("radio.control_rate_mbps: 54 Mbit/s is not a rate of 802.11b"),
            std::string::npos)
      << ctl;
  const std::string d1 =
      ErrorOf(std::string(kBase) + "[controller.terms.neighbour]\nd0 = 2\nd1 = 2\n");
  EXPECT_NE(d1.find("controller.terms.neighbour: NeighbourTerm: need"), std::string::npos) << d1;
  const std::string esc =
      ErrorOf(std::string(kBase) + "[controller.escape]\nenabled = true\nmin_progress = 0\n");
  EXPECT_NE(esc.find("controller.escape: EscapeConfig: need"), std::string::npos) << esc;
  const std::string target = ErrorOf(kBase, {"target.center=[20, 20]"});
  EXPECT_NE(target.find("target.center: (20.000000, 20.000000) is inside world.obstacles[0]"),
            std::string::npos)
      << target;
  const std::string server = ErrorOf(kBase, {"world.server=[20, 21]"});
  EXPECT_NE(server.find("world.server: (20.000000, 21.000000) is inside world.obstacles[0]"),
            std::string::npos)
      << server;
}

// The file parser and Validate agree on every bound (issue #14 found three
// that differed): a value one accepts the other accepts too.
TEST(ScenarioFile, ParserAndValidateAgreeOnBounds) {
  EXPECT_NE(ErrorOf(kBase, {"flows.0.payload_bytes=1401"}).find("an integer in 1..1400"),
            std::string::npos);
  EXPECT_NO_THROW(ParseScenario(kBase, "t.toml", {"flows.0.payload_bytes=1400"}));
  EXPECT_NE(ErrorOf(kBase, {"exchange.ideal_min_success=0"}).find("a number > 0 and <= 1"),
            std::string::npos);
  EXPECT_NO_THROW(ParseScenario(kBase, "t.toml", {"exchange.ideal_min_success=1"}));
  EXPECT_NO_THROW(ParseScenario(kBase, "t.toml", {"radio.log_distance_exponent=0"}));
  EXPECT_NE(ErrorOf(kBase, {"radio.log_distance_exponent=-1"}).find("a number >= 0"),
            std::string::npos);
}

TEST(ScenarioFile, ImpossibleGeometryPointsAtTheKey) {
  // Vehicle 1 inside obstacle 0 (centre (20, 20), radius 3): line 8 sets starts.
  std::string inside = kBase;
  inside.replace(inside.find("[5, 2]"), 6, "[21, 20]");
  const std::string e = ErrorOf(inside);
  EXPECT_NE(e.find("t.toml:8: vehicles[1]"), std::string::npos) << e;
  EXPECT_NE(e.find("inside world.obstacles[0]"), std::string::npos) << e;
  // Target outside the area: line 10 sets target.center.
  std::string outside = kBase;
  outside.replace(outside.find("[30, 30]"), 8, "[50, 30]");
  const std::string t = ErrorOf(outside);
  EXPECT_NE(t.find("t.toml:10: target.center"), std::string::npos) << t;
  EXPECT_NE(t.find("outside the area"), std::string::npos) << t;
}

TEST(ScenarioFile, BadSetIsAnErrorNamingSet) {
  EXPECT_NE(ErrorOf(kBase, {"radio.colour=2"})
                .find("--set: radio.colour: unknown key; allowed "
                      "under radio: standard"),
            std::string::npos)
      << ErrorOf(kBase, {"radio.colour=2"});
  EXPECT_NE(ErrorOf(kBase, {"run.duration=abc"})
                .find("--set: run.duration: got a string; allowed: a number > 0"),
            std::string::npos);
  EXPECT_NE(ErrorOf(kBase, {"flows.3.rate_bps=1"})
                .find("--set: flows.3.rate_bps: index 3 is out "
                      "of range; the scenario has 1"),
            std::string::npos);
  EXPECT_NE(ErrorOf(kBase, {"controller.algorithm"}).find("expected KEY=VALUE"), std::string::npos);
  // Validation after --set: no line, "--set" is not a file.
  EXPECT_NE(ErrorOf(kBase, {"target.center=[45, 1]"}).find("target.center"), std::string::npos);
}

TEST(ScenarioFile, SyntaxErrorsAndBadBase) {
  EXPECT_NE(ErrorOf("name = \n").find("t.toml:1:"), std::string::npos);
  EXPECT_NE(ErrorOf("base = \"fig9\"\n")
                .find("t.toml:1: base: \"fig9\" is not a built-in; "
                      "allowed: fig2, fig3, fig4, fig5"),
            std::string::npos);
  try {
    LoadScenario("/no/such/file.toml");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("/no/such/file.toml: no such scenario file"),
              std::string::npos);
  }
}

const char* kFaults = R"(
[[faults]]
kind = "node-down"
node = 1
start = 5
end = 12

[[faults]]
kind = "drop"
tx = 0
rx = 2
probability = 0.25

[[faults]]
kind = "corrupt"
node = 2
ber = 1e-4
above_fcs = true
)";

TEST(ScenarioFaults, ParseValidateAndRoundTrip) {
  const SwarmScenario s = ParseScenario(std::string(kBase) + kFaults, "t.toml");
  ASSERT_EQ(s.faults.size(), 3u);
  EXPECT_EQ(s.faults[0].kind, FaultKind::kNodeDown);
  EXPECT_EQ(s.faults[0].node, 1);
  EXPECT_EQ(s.faults[0].tx, -1);
  EXPECT_EQ(s.faults[1].probability, 0.25);
  EXPECT_EQ(s.faults[1].end, -1);
  EXPECT_TRUE(s.faults[2].above_fcs);
  const FaultRule r = s.faults[0].ToRule();
  EXPECT_EQ(r.start, Seconds(5));
  EXPECT_EQ(r.end, Seconds(12));
  EXPECT_EQ(s.faults[1].ToRule().end, Time::Max());
  EXPECT_EQ(s.faults[1].ToRule().node, kAnyNode);
  const SwarmScenario back = ParseScenario(ToToml(s), "dump.toml");
  EXPECT_EQ(EffectiveParams(back), EffectiveParams(s));
  EXPECT_NE(ToToml(s).find("[[faults]]"), std::string::npos);
  // A scenario without faults prints no faults section (its digest is unchanged).
  EXPECT_EQ(ToToml(ParseScenario(kBase, "t.toml")).find("faults"), std::string::npos);
}

TEST(ScenarioFaults, SetAddsAndChangesRules) {
  const SwarmScenario s = ParseScenario(
      std::string(kBase) + kFaults, "t.toml",
      {"faults.1.probability=0.5", R"(faults=[{kind = "blackout", node = 0, start = 3}])"});
  ASSERT_EQ(s.faults.size(), 1u);
  EXPECT_EQ(s.faults[0].kind, FaultKind::kBlackout);
  const SwarmScenario t =
      ParseScenario(std::string(kBase) + kFaults, "t.toml", {"faults.1.probability=0.5"});
  EXPECT_EQ(t.faults[1].probability, 0.5);
}

TEST(ScenarioFaults, BadRulesNameFileLineAndKey) {
  auto with = [](const std::string& rule) { return std::string(kBase) + "[[faults]]\n" + rule; };
  // Lines: kBase has 18 lines, [[faults]] is line 19.
  EXPECT_EQ(ErrorOf(with("kind = \"flood\"\n")),
            "t.toml:20: faults.0.kind: \"flood\" is not allowed; one of "
            "\"drop|corrupt|blackout|node-down\"");
  EXPECT_NE(
      ErrorOf(with("kind = \"drop\"\nprobability = 1.5\n")).find("t.toml:21: faults.0.probability"),
      std::string::npos);
  EXPECT_NE(
      ErrorOf(with("kind = \"node-down\"\nstart = 1\n")).find("faults[0].node: node-down needs"),
      std::string::npos);
  // Vehicles 0 and 1, the server is node 2.
  EXPECT_NE(
      ErrorOf(with("kind = \"drop\"\ntx = 3\n")).find("t.toml:21: faults[0].tx: 3 is not a node"),
      std::string::npos);
  EXPECT_EQ(ErrorOf(with("kind = \"drop\"\ntx = 2\n")), "no error");
  EXPECT_NE(ErrorOf(with("kind = \"drop\"\nstart = 4\nend = 3\n")).find("t.toml:22: faults[0].end"),
            std::string::npos);
  EXPECT_NE(
      ErrorOf(with("kind = \"drop\"\nnode = 1\nrx = 0\n")).find("faults[0].node: give either"),
      std::string::npos);
  EXPECT_NE(ErrorOf(with("kind = \"drop\"\nwhen = 3\n")).find("faults.0.when: unknown key"),
            std::string::npos);
  EXPECT_NE(ErrorOf(with("kind = \"drop\"\n"), {"faults.0.bits=0"}).find("faults.0.bits"),
            std::string::npos);
}

TEST(ScenarioFaults, DocumentedKeysListTheFaultFields) {
  std::set<std::string> keys;
  for (const auto& k : DocumentedKeys()) keys.insert(k.key);
  for (const char* f :
       {"kind", "node", "tx", "rx", "start", "end", "probability", "bits", "ber", "above_fcs"}) {
    EXPECT_TRUE(keys.count(std::string("faults.N.") + f)) << f;
  }
}

}  // namespace
}  // namespace swarmnet::scenario
