// The request criteria a vehicle judges from what it knows (issue #15,
// control/relay-criteria.h): articulation points and bridges of a small
// hand-made known neighbourhood, and the SNR margin crossing its threshold.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "swarmnet/control/relay-criteria.h"
#include "swarmnet/core/geometry/obstacle.h"
#include "swarmnet/core/geometry/segment.h"

namespace swarmnet {
namespace {

// SNR falls 2 dB per metre from 40 dB; a known obstacle the straight line
// meets takes 50 dB more. With link_snr_db = 10 a clear link reaches 15 m.
class LinearPredictor final : public LinkQualityPredictor {
 public:
  double SnrDb(Vec2 a, Vec2 b, std::span<const Obstacle* const> known) const override {
    double snr = 40 - 2 * Distance(a, b);
    for (const Obstacle* o : known) {
      if (o->Intersects(Segment{a, b})) snr -= 50;
    }
    return snr;
  }
};

constexpr double kLink = 10;

TEST(RelayCriteria, MarginIsTheWeakerDirectionAboveTheThreshold) {
  const LinearPredictor p;
  EXPECT_DOUBLE_EQ(PredictedLinkMarginDb({0, 0}, {10, 0}, {}, p, kLink), 10);
  EXPECT_DOUBLE_EQ(PredictedLinkMarginDb({0, 0}, {15, 0}, {}, p, kLink), 0);
  // The SNR margin criterion fires below relays.snr_margin_db = 3: at 13 m
  // the margin is 4 dB (holds), at 14 m it is 2 dB (fires).
  EXPECT_GE(PredictedLinkMarginDb({0, 0}, {13, 0}, {}, p, kLink), 3);
  EXPECT_LT(PredictedLinkMarginDb({0, 0}, {14, 0}, {}, p, kLink), 3);
  // A known obstacle across the line takes the margin far below.
  const Obstacle wall = Obstacle::Circle({5, 0}, 1);
  const std::vector<const Obstacle*> known{&wall};
  EXPECT_DOUBLE_EQ(PredictedLinkMarginDb({0, 0}, {10, 0}, known, p, kLink), -40);
}

TEST(RelayCriteria, PredictedGraphLinksPairsWithinTheThresholdBothWays) {
  const LinearPredictor p;
  const std::vector<Vec2> pos{{0, 0}, {10, 0}, {20, 0}};
  const UndirectedGraph g = PredictedLinkGraph(pos, {}, p, kLink);
  EXPECT_EQ(g.nodes, 3u);
  ASSERT_EQ(g.edges.size(), 2u);  // 0-1, 1-2; 0-2 is 20 m
  EXPECT_EQ(g.edges[0].a, 0u);
  EXPECT_EQ(g.edges[0].b, 1u);
  EXPECT_EQ(g.edges[1].a, 1u);
  EXPECT_EQ(g.edges[1].b, 2u);
}

TEST(RelayCriteria, MiddleOfAPathIsAnArticulationPoint) {
  const LinearPredictor p;
  // A - self - B, A and B 20 m apart: self holds them together.
  const std::vector<Vec2> known{{0, 0}, {20, 0}};
  EXPECT_TRUE(IsCutOfKnownNeighbourhood({10, 0}, known, {}, p, kLink));
}

TEST(RelayCriteria, ATriangleHasNoCut) {
  const LinearPredictor p;
  // C at (10, 8) links A (12.8 m), B (12.8 m) and self (8 m): biconnected.
  const std::vector<Vec2> known{{0, 0}, {20, 0}, {10, 8}};
  EXPECT_FALSE(IsCutOfKnownNeighbourhood({10, 0}, known, {}, p, kLink));
}

TEST(RelayCriteria, AKnownObstacleMakesTheCut) {
  const LinearPredictor p;
  // The triangle again, but the vehicle knows an obstacle between A and C
  // and between B and C (at C's foot, above the A-self-B line): only self
  // still joins C... and A to B only through self: self is a cut vertex.
  const std::vector<Vec2> known{{0, 0}, {20, 0}, {10, 8}};
  const Obstacle left = Obstacle::Circle({5, 4.5}, 1), right = Obstacle::Circle({15, 4.5}, 1);
  const std::vector<const Obstacle*> obstacles{&left, &right};
  EXPECT_TRUE(IsCutOfKnownNeighbourhood({10, 0}, known, obstacles, p, kLink));
  // Unknown to the vehicle, the same obstacles change nothing.
  EXPECT_FALSE(IsCutOfKnownNeighbourhood({10, 0}, known, {}, p, kLink));
}

TEST(RelayCriteria, ALeafOnABridgeIsCutButNotAnArticulationPoint) {
  const LinearPredictor p;
  // self - A - B: self is no articulation point, but its one link is a bridge.
  const std::vector<Vec2> known{{10, 0}, {20, 0}};
  EXPECT_TRUE(IsCutOfKnownNeighbourhood({0, 0}, known, {}, p, kLink));
  // A and B both in a triangle with self: no bridge.
  const std::vector<Vec2> triangle{{10, 0}, {5, 5}};
  EXPECT_FALSE(IsCutOfKnownNeighbourhood({0, 0}, triangle, {}, p, kLink));
}

TEST(RelayCriteria, IsolatedOrAloneIsNoCut) {
  const LinearPredictor p;
  EXPECT_FALSE(IsCutOfKnownNeighbourhood({0, 0}, {}, {}, p, kLink));
  // It knows two vehicles, each 50 m away: no predicted link, nothing to lose.
  const std::vector<Vec2> far{{50, 0}, {0, 50}};
  EXPECT_FALSE(IsCutOfKnownNeighbourhood({0, 0}, far, {}, p, kLink));
}

}  // namespace
}  // namespace swarmnet
