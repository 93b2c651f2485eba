// PropagationLinkPredictor: with every obstacle known it predicts what the
// channel's own chain computes; unknown obstacles are left out; its default
// gradient matches a central difference of a closed form where smooth.
#include "swarmnet/wifi/propagation/propagation-link-predictor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "swarmnet/wifi/propagation/propagation-chain.h"

namespace swarmnet {
namespace {

TEST(PropagationLinkPredictor, AgreesWithTheChannelChainWhenEveryObstacleIsKnown) {
  ObstacleSet world(
      std::vector<Obstacle>{Obstacle::Circle({10, 0.5}, 2), Obstacle::Circle({25, -1}, 1.5)});
  PropagationChainConfig with;
  with.obstacles = &world;
  const PropagationChain chain = BuildPropagationChain(with, 1, 1);
  const LinkPredictorConfig config;
  const PropagationLinkPredictor predictor(config);
  const Obstacle* known[] = {&world[0], &world[1]};
  for (Vec2 b : {Vec2{40, 0}, Vec2{20, 3}, Vec2{5, -8}}) {
    const LinkEnds link{.tx = {0, 0}, .rx = b};
    const double loss = chain.loss->LossDb(link, config.frequency_hz);
    EXPECT_NEAR(predictor.SnrDb({0, 0}, b, known),
                config.tx_power_dbm - loss - config.noise_floor_dbm, 1e-9);
  }
  // Knowing no obstacle, it predicts the unobstructed link: more SNR.
  const double open = predictor.SnrDb({0, 0}, {40, 0}, {});
  EXPECT_NEAR(open,
              config.tx_power_dbm - predictor.PathLossDb({0, 0}, {40, 0}) - config.noise_floor_dbm,
              1e-12);
  EXPECT_GT(open, predictor.SnrDb({0, 0}, {40, 0}, known) + 1);
}

TEST(PropagationLinkPredictor, DefaultGradientMatchesTheLogDistanceClosedForm) {
  const PropagationLinkPredictor predictor;  // log-distance, n = 3
  const Vec2 a{30, 40}, b{0, 0};
  const Vec2 g = predictor.SnrGradientDb(a, b, {});
  // d/da of -10 n log10 |a - b| = -10 n / ln 10 (a - b) / |a - b|^2.
  const Vec2 want = (-30 / std::log(10.0) / DistanceSquared(a, b)) * (a - b);
  EXPECT_NEAR(g.x, want.x, 1e-6);
  EXPECT_NEAR(g.y, want.y, 1e-6);
}

TEST(PropagationLinkPredictor, RejectsBadConfiguration) {
  LinkPredictorConfig c;
  c.frequency_hz = 0;
  EXPECT_THROW(PropagationLinkPredictor{c}, std::invalid_argument);
  c = {};
  c.gradient_step_m = 0;
  EXPECT_THROW(PropagationLinkPredictor{c}, std::invalid_argument);
  c = {};
  c.tx_power_dbm = std::nan("");
  EXPECT_THROW(PropagationLinkPredictor{c}, std::invalid_argument);
}

}  // namespace
}  // namespace swarmnet
