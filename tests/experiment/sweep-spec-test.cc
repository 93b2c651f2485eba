#include "swarmnet/experiment/sweep/sweep-spec.h"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "temp-path.h"

namespace swarmnet::sweep {
namespace {

std::vector<std::string> Values(const SweepSpec& spec, const std::string& name) {
  for (const SweepParameter& p : spec.parameters)
    if (p.name == name) return p.values;
  ADD_FAILURE() << "no parameter " << name;
  return {};
}

TEST(SweepSpec, TwoParamsThreeValuesFourReplicationsIs36InOrder) {
  const SweepSpec spec = ParseSweep(R"(
base = "paper-flows"
seed = 5
replications = 4
[parameters]
speed = [1, 2.5, 4]
algorithm = ["dsr", "aodv", "olsr"]
)",
                                    "study.toml");
  EXPECT_EQ(spec.name, "study");
  EXPECT_EQ(spec.base, "paper-flows");
  EXPECT_EQ(spec.seed, 5u);
  EXPECT_EQ(spec.Count(), 36u);
  const auto specs = Expand(spec);
  ASSERT_EQ(specs.size(), 36u);
  // File order nests: speed outermost (although "algorithm" sorts first),
  // then algorithm, then the run number fastest.
  size_t i = 0;
  std::set<std::string> keys;
  for (const char* speed : {"1", "2.5", "4"})
    for (const char* algorithm : {"dsr", "aodv", "olsr"})
      for (uint64_t run = 1; run <= 4; ++run, ++i) {
        const results::RunSpec& s = specs[i];
        EXPECT_EQ(s.scenario, "paper-flows");
        EXPECT_EQ(s.seed, 5u);
        EXPECT_EQ(s.run, run) << i;
        ASSERT_EQ(s.params.size(), 2u);
        EXPECT_EQ(s.params[0], (std::pair<std::string, std::string>{"speed", speed})) << i;
        EXPECT_EQ(s.params[1], (std::pair<std::string, std::string>{"algorithm", algorithm})) << i;
        keys.insert(s.Key());
      }
  EXPECT_EQ(keys.size(), 36u);
  // Expansion is deterministic.
  const auto again = Expand(ParseSweep(R"(
base = "paper-flows"
seed = 5
replications = 4
[parameters]
speed = [1, 2.5, 4]
algorithm = ["dsr", "aodv", "olsr"]
)",
                                       "study.toml"));
  for (size_t k = 0; k < specs.size(); ++k) EXPECT_EQ(specs[k].Key(), again[k].Key());
}

TEST(SweepSpec, FloatRangeIsInclusiveWithoutAccumulatedError) {
  const SweepSpec spec = ParseSweep(R"(
base = "s"
[parameters]
a = { from = 0.1, to = 0.3, step = 0.1 }
b = { from = 0.0, to = 1.0, step = 0.1 }
c = { from = 0, to = 1, step = 0.4 }
d = { from = 3, to = 1, step = -1 }
e = { from = 2.5, to = 2.5, step = 1 }
)",
                                    "r.toml");
  // (0.3 - 0.1) / 0.1 = 1.9999999999999998 in binary; still three values.
  EXPECT_EQ(Values(spec, "a"), (std::vector<std::string>{"0.1", "0.2", "0.3"}));
  const auto b = Values(spec, "b");
  ASSERT_EQ(b.size(), 11u);
  EXPECT_EQ(b[3], "0.3");  // a + 3c, not 0.1 + 0.1 + 0.1 = 0.30000000000000004
  EXPECT_EQ(b.back(), "1");
  // 1 is not reached from 0 in steps of 0.4: no overshoot to 1.2.
  EXPECT_EQ(Values(spec, "c"), (std::vector<std::string>{"0", "0.4", "0.8"}));
  EXPECT_EQ(Values(spec, "d"), (std::vector<std::string>{"3", "2", "1"}));
  EXPECT_EQ(Values(spec, "e"), (std::vector<std::string>{"2.5"}));
  EXPECT_EQ(spec.Count(), 3u * 11u * 3u * 3u * 1u);
}

TEST(SweepSpec, ExplicitRunsScalarsAndBooleans) {
  const SweepSpec spec = ParseSweep(R"(
base = "s"
name = "custom"
runs = [3, 7]
[parameters]
pcap = true
flows = [false, true]
)",
                                    "dir/x.toml");
  EXPECT_EQ(spec.name, "custom");
  EXPECT_EQ(spec.runs, (std::vector<uint64_t>{3, 7}));
  EXPECT_EQ(spec.seed, 1u);
  EXPECT_EQ(Values(spec, "pcap"), (std::vector<std::string>{"true"}));
  const auto specs = Expand(spec);
  ASSERT_EQ(specs.size(), 4u);
  EXPECT_EQ(specs[1].run, 7u);
  EXPECT_EQ(specs[2].params[1].second, "true");
}

TEST(SweepSpec, NoParametersIsJustTheReplications) {
  const auto specs = Expand(ParseSweep("base = \"s\"\nreplications = 3\n", "x.toml"));
  ASSERT_EQ(specs.size(), 3u);
  EXPECT_TRUE(specs[0].params.empty());
  EXPECT_EQ(specs[2].run, 3u);
  EXPECT_EQ(Expand(ParseSweep("base = \"s\"\n", "x.toml")).size(), 1u);
}

struct ErrorCase {
  const char* name;
  const char* toml;
  const char* location;  // "FILE:LINE:"
  const char* key;
  const char* explains;  // part of what is allowed / wrong
};

class SweepSpecError : public ::testing::TestWithParam<ErrorCase> {};

TEST_P(SweepSpecError, NamesFileLineKeyAndWhatIsAllowed) {
  const ErrorCase& c = GetParam();
  try {
    ParseSweep(c.toml, "study.toml");
    FAIL() << c.name << ": no error";
  } catch (const SweepError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(c.location, 0), 0u) << c.name << ": " << msg;
    EXPECT_NE(msg.find(c.key), std::string::npos) << c.name << ": " << msg;
    EXPECT_NE(msg.find(c.explains), std::string::npos) << c.name << ": " << msg;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, SweepSpecError,
    ::testing::Values(
        ErrorCase{"unknown top-level key", "base = \"s\"\nreplication = 3\n", "study.toml:2:",
                  "replication", "allowed: base, name, seed, replications, runs, parameters"},
        ErrorCase{"missing base", "seed = 1\n", "study.toml:1:", "base", "missing"},
        ErrorCase{"base not a string", "base = 3\n", "study.toml:1:", "base",
                  "use a non-empty string"},
        ErrorCase{"empty list", "base = \"s\"\n[parameters]\n\nspeed = []\n",
                  "study.toml:4:", "parameters.speed", "empty"},
        ErrorCase{"nested array", "base = \"s\"\n[parameters]\nspeed = [1, [2, 3]]\n",
                  "study.toml:3:", "parameters.speed", "an array is not allowed"},
        ErrorCase{"table in list", "base = \"s\"\n[parameters]\nspeed = [{ a = 1 }]\n",
                  "study.toml:3:", "parameters.speed", "a table is not allowed"},
        ErrorCase{"date value", "base = \"s\"\n[parameters]\nwhen = 2024-05-01\n",
                  "study.toml:3:", "parameters.when", "a date is not allowed"},
        ErrorCase{"step zero",
                  "base = \"s\"\n[parameters]\nspeed = { from = 1, to = 2, step = 0 }\n",
                  "study.toml:3:", "parameters.speed.step", "must not be 0"},
        ErrorCase{"step wrong sign",
                  "base = \"s\"\n[parameters]\n\n\nspeed = { from = 1.0, to = 0.5, step = 0.1 }\n",
                  "study.toml:5:", "parameters.speed.step", "needs a negative step"},
        ErrorCase{"range key misspelt",
                  "base = \"s\"\n[parameters]\nspeed = { from = 1, to = 2, stepp = 1 }\n",
                  "study.toml:3:", "parameters.speed.stepp", "{ from = A, to = B, step = C }"},
        ErrorCase{"range lacks to", "base = \"s\"\n[parameters]\nspeed = { from = 1, step = 1 }\n",
                  "study.toml:3:", "parameters.speed", "lacks 'to'"},
        ErrorCase{"range bound not a number",
                  "base = \"s\"\n[parameters]\nspeed = { from = \"1\", to = 2, step = 1 }\n",
                  "study.toml:3:", "parameters.speed.from", "use an integer or a float"},
        ErrorCase{"range too long",
                  "base = \"s\"\n[parameters]\nspeed = { from = 0, to = 1, step = 1e-9 }\n",
                  "study.toml:3:", "parameters.speed", "at most 1000000"},
        ErrorCase{"duplicate value", "base = \"s\"\n[parameters]\nalg = [\"dsr\", \"dsr\"]\n",
                  "study.toml:3:", "parameters.alg", "appears twice"},
        ErrorCase{"nan value", "base = \"s\"\n[parameters]\nx = [nan]\n",
                  "study.toml:3:", "parameters.x", "finite"},
        ErrorCase{"replications zero", "base = \"s\"\nreplications = 0\n",
                  "study.toml:2:", "replications", ">= 1"},
        ErrorCase{"replications float", "base = \"s\"\nreplications = 2.5\n",
                  "study.toml:2:", "replications", "a float is not allowed"},
        ErrorCase{"runs and replications", "base = \"s\"\nreplications = 2\nruns = [1]\n",
                  "study.toml:3:", "runs", "not both"},
        ErrorCase{"runs empty", "base = \"s\"\nruns = []\n", "study.toml:2:", "runs", "empty"},
        ErrorCase{"run twice", "base = \"s\"\nruns = [1, 2, 1]\n", "study.toml:2:", "runs",
                  "appears twice"},
        ErrorCase{"negative seed", "base = \"s\"\nseed = -1\n", "study.toml:2:", "seed", ">= 0"},
        ErrorCase{"parameters not a table", "base = \"s\"\nparameters = 3\n",
                  "study.toml:2:", "parameters", "use a [parameters] table"},
        ErrorCase{"syntax error", "base = \"s\"\n[parameters\n", "study.toml:2:", "TOML syntax",
                  "error"},
        ErrorCase{"sweep too large",
                  "base = \"s\"\nreplications = 1000\n[parameters]\na = { from = 1, to = 1000, "
                  "step = 1 }\nb = { from = 1, to = 1000, step = 1 }\n",
                  "study.toml:", "parameters", "more than 10000000 runs"}),
    [](const ::testing::TestParamInfo<ErrorCase>& param_info) {
      std::string n = param_info.param.name;
      for (char& ch : n)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return n;
    });

TEST(SweepSpec, LoadsAFileAndNamesAMissingOne) {
  results::testing::TempPath path(".toml");
  {
    std::ofstream out(path.str());
    out << "base = \"s\"\n\n[parameters]\nx = [1, 2]\ny = \"oops\"\nz = [[1]]\n";
  }
  try {
    LoadSweepFile(path.str());
    FAIL();
  } catch (const SweepError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path.str() + ":6:", 0), 0u) << e.what();
  }
  try {
    LoadSweepFile(path.str() + ".missing");
    FAIL();
  } catch (const SweepError& e) {
    EXPECT_NE(std::string(e.what()).find(path.str() + ".missing"), std::string::npos);
  }
}

}  // namespace
}  // namespace swarmnet::sweep
