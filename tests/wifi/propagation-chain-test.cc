// BuildPropagationChain: the chain it builds is, term for term, the chain
// WifiChannelHelper assembled by hand before the builder existed, and the
// helper's channel uses it.
#include "swarmnet/wifi/propagation/propagation-chain.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "swarmnet/core/mobility-model.h"
#include "swarmnet/core/simulation.h"
#include "swarmnet/wifi/helper/wifi-helper.h"
#include "swarmnet/wifi/propagation/friis-loss.h"
#include "swarmnet/wifi/propagation/log-distance-loss.h"
#include "swarmnet/wifi/propagation/log-normal-shadowing.h"
#include "swarmnet/wifi/propagation/obstruction-loss-model.h"
#include "swarmnet/wifi/propagation/two-ray-ground-loss.h"

namespace swarmnet {
namespace {

// The chain as WifiChannelHelper::Create built it before the builder (kept
// here verbatim as the reference).
struct ReferenceChain {
  std::unique_ptr<FresnelObstructionLoss> fresnel;
  PropagationLossChain chain;

  ReferenceChain(const PropagationChainConfig& c, uint64_t seed, uint64_t run) {
    switch (c.law) {
      case PathLossLaw::kLogDistance: {
        LogDistanceOptions o;
        o.exponent = c.log_distance_exponent;
        o.reference_loss_db = c.log_distance_reference_loss_db;
        chain.Emplace<LogDistanceLoss>(o);
        break;
      }
      case PathLossLaw::kFriis:
        chain.Emplace<FriisLoss>();
        break;
      case PathLossLaw::kTwoRayGround:
        chain.Emplace<TwoRayGroundLoss>();
        break;
    }
    if (c.shadowing_sigma_db > 0) {
      LogNormalShadowingOptions o;
      o.sigma_db = c.shadowing_sigma_db;
      chain.Emplace<LogNormalShadowing>(seed, run, o);
    }
    if (c.obstacles != nullptr) {
      fresnel = std::make_unique<FresnelObstructionLoss>(*c.obstacles, c.obstruction);
      chain.Emplace<ObstructionLossModel>(*fresnel);
    }
  }
};

std::vector<LinkEnds> Links() {
  std::vector<LinkEnds> out;
  const std::vector<std::pair<Vec2, Vec2>> ends = {
      {{0, 0}, {0.5, 0}},   {{0, 0}, {10, 0}},    {{0, 0}, {40, 3}},    {{-5, 2}, {25, 2}},
      {{3, -8}, {17, 9}},   {{0, 0}, {120, 40}},  {{10, 10}, {300, 0}}, {{0, 0}, {900, 0}},
      {{12, 3}, {18, 1.2}}, {{0, 0}, {2500, 10}},
  };
  uint32_t id = 0;
  for (const auto& [a, b] : ends) {
    LinkEnds l{a, b, 1.5, 1.5, id, id + 1};
    out.push_back(l);
    id += 2;
  }
  return out;
}

void ExpectSameChain(const PropagationChainConfig& c) {
  const uint64_t seed = 7, run = 3;
  const ReferenceChain ref(c, seed, run);
  const PropagationChain built = BuildPropagationChain(c, seed, run);
  ASSERT_NE(built.loss, nullptr);
  ASSERT_EQ(built.loss->Size(), ref.chain.Size());
  for (size_t i = 0; i < ref.chain.Size(); ++i) {
    EXPECT_STREQ(built.loss->Term(i).Name(), ref.chain.Term(i).Name()) << i;
  }
  EXPECT_EQ(built.loss->IsCacheable(), ref.chain.IsCacheable());
  EXPECT_EQ(built.obstruction != nullptr, c.obstacles != nullptr);
  std::vector<double> a, b;
  for (double f : {914e6, 2.412e9, 5.18e9}) {
    for (const LinkEnds& l : Links()) {
      // Bit for bit: the same models with the same options in the same order.
      EXPECT_EQ(built.loss->LossDb(l, f, &a), ref.chain.LossDb(l, f, &b));
      EXPECT_EQ(a, b);
    }
    for (double d : {1.0, 50.0, 400.0, 3000.0}) {
      const LinkBound bound{d, f, 1.5};
      EXPECT_EQ(built.loss->MinLossDb(bound), ref.chain.MinLossDb(bound));
    }
  }
}

ObstacleSet ChainWorld() {
  ObstacleSet w;
  w.Add(Obstacle::Circle({12, 3}, 2));
  w.Add(Obstacle::Circle({18, 1}, 1));
  w.Add(Obstacle::Circle({60, 20}, 8));
  w.Add(Obstacle::Polygon({{100, -5}, {140, -5}, {140, 30}, {100, 30}}));
  return w;
}

TEST(PropagationChain, DefaultIsTheHelpersLogDistanceChain) {
  PropagationChainConfig c;
  ExpectSameChain(c);
  const PropagationChain built = BuildPropagationChain(c, 1, 1);
  ASSERT_EQ(built.loss->Size(), 1u);
  EXPECT_STREQ(built.loss->Term(0).Name(), "log-distance");
  EXPECT_EQ(built.obstruction, nullptr);
}

TEST(PropagationChain, EveryLawShadowingAndObstructionMatchTheHandBuiltChain) {
  const ObstacleSet world = ChainWorld();
  for (PathLossLaw law :
       {PathLossLaw::kLogDistance, PathLossLaw::kFriis, PathLossLaw::kTwoRayGround}) {
    for (double sigma : {0.0, 4.0}) {
      for (bool obstacles : {false, true}) {
        SCOPED_TRACE(std::string(EnumToString(law)) + " sigma " + std::to_string(sigma) +
                     (obstacles ? " obstacles" : ""));
        PropagationChainConfig c;
        c.law = law;
        c.log_distance_exponent = 2.7;
        c.log_distance_reference_loss_db = 40.05;
        c.shadowing_sigma_db = sigma;
        c.obstacles = obstacles ? &world : nullptr;
        ExpectSameChain(c);
      }
    }
  }
}

TEST(PropagationChain, ObstructionOptionsReachTheObstructionTerm) {
  const ObstacleSet world = ChainWorld();
  for (KnifeEdgeMethod k : {KnifeEdgeMethod::kExact, KnifeEdgeMethod::kApprox}) {
    for (MultiEdgeMethod m : {MultiEdgeMethod::kDeygout, MultiEdgeMethod::kEpsteinPeterson,
                              MultiEdgeMethod::kSingleWorst}) {
      PropagationChainConfig c;
      c.law = PathLossLaw::kFriis;
      c.obstacles = &world;
      c.obstruction = {.knife_edge = k, .multi_edge = m, .db_per_meter_inside = 0.5};
      ExpectSameChain(c);
      const PropagationChain built = BuildPropagationChain(c, 1, 1);
      ASSERT_NE(built.obstruction, nullptr);
      EXPECT_EQ(built.obstruction->Config().knife_edge, k);
      EXPECT_EQ(built.obstruction->Config().multi_edge, m);
      EXPECT_EQ(built.obstruction->Config().db_per_meter_inside, 0.5);
      // The term and the exposed model are one: the term's share is the model's loss.
      const LinkEnds l{{0, 2}, {25, 2}, 1.5, 1.5, 0, 1};
      std::vector<double> parts;
      built.loss->LossDb(l, 2.412e9, &parts);
      EXPECT_EQ(parts.back(), built.obstruction->LossDb(l.tx, l.rx, WavelengthM(2.412e9)));
      EXPECT_GT(parts.back(), 0);
    }
  }
}

TEST(PropagationChain, AnEmptyObstacleSetStillGivesAnObstructionTerm) {
  // `swarmnet link` always prints the obstruction term, 0 dB without obstacles.
  const ObstacleSet none;
  PropagationChainConfig c;
  c.obstacles = &none;
  const PropagationChain built = BuildPropagationChain(c, 1, 1);
  ASSERT_EQ(built.loss->Size(), 2u);
  EXPECT_STREQ(built.loss->Term(1).Name(), "fresnel-obstruction");
  std::vector<double> parts;
  built.loss->LossDb(LinkEnds{{0, 0}, {40, 0}}, 2.412e9, &parts);
  EXPECT_EQ(parts[1], 0.0);
}

TEST(PropagationChain, BadOptionsThrow) {
  PropagationChainConfig c;
  c.log_distance_exponent = -1;
  EXPECT_THROW(BuildPropagationChain(c, 1, 1), std::invalid_argument);
}

TEST(PropagationChain, TheHelpersChannelUsesTheBuiltChain) {
  const ObstacleSet world = ChainWorld();
  Simulation sim({.seed = 5, .run = 2});
  NodeContainer nodes = NodeContainer::Create(sim, 2);
  nodes[0].Install<MobilityModel>(std::make_unique<ConstantPositionMobility>(Vec2{0, 2}));
  nodes[1].Install<MobilityModel>(std::make_unique<ConstantPositionMobility>(Vec2{25, 2}));
  WifiChannelHelper helper;
  helper.shadowing_sigma_db = 6;
  helper.obstacles = &world;
  WirelessChannel& channel = helper.Create(sim);
  auto dev = WifiHelper{}.Install(channel, nodes);
  const PropagationChain built = BuildPropagationChain(helper, 5, 2);
  const LinkEnds l{{0, 2}, {25, 2}, 1.5, 1.5, 0, 1};
  const double f = dev[0]->Phy().FrequencyHz();
  EXPECT_EQ(channel.Loss().LossDb(l, f), built.loss->LossDb(l, f));
  EXPECT_EQ(channel.RxPowerDbm(dev[0]->Phy(), dev[1]->Phy(), 16), 16 - built.loss->LossDb(l, f));
}

TEST(PropagationChain, LawNamesRoundTrip) {
  for (const auto& e : EnumNames<PathLossLaw>::kTable) {
    EXPECT_EQ(ParseEnum<PathLossLaw>(e.name), e.value);
    EXPECT_EQ(EnumToString(e.value), e.name);
  }
  EXPECT_EQ(ParseEnum<PathLossLaw>("two-ray"), PathLossLaw::kTwoRayGround);
  EXPECT_EQ(ParseEnum<PathLossLaw>("tworay"), std::nullopt);
  EXPECT_EQ(EnumChoiceList<PathLossLaw>(), "friis, log-distance or two-ray");
}

}  // namespace
}  // namespace swarmnet
