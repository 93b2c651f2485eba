// The communication-aware term (issue #15): its gradient against central
// finite differences of its value, the predictor's default (finite
// difference) gradient against a closed form, and the term inside J.
#include "swarmnet/control/link-term.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "swarmnet/control/potential-field.h"

namespace swarmnet {
namespace {

// Log-distance SNR with a smooth extra loss around each known circular
// obstacle's centre (a stand-in for obstruction: smooth, so finite
// differences are exact to O(h^2)).
class SmoothLinkPredictor : public LinkQualityPredictor {
 public:
  double SnrDb(Vec2 a, Vec2 b, std::span<const Obstacle* const> known) const override {
    double snr = 60 - 30 * std::log10(std::max(Distance(a, b), 1e-3));
    for (const Obstacle* o : known) snr -= 8 * std::exp(-DistanceSquared(a, o->Center()) / 25);
    return snr;
  }
};

// The same with its closed-form gradient.
class AnalyticPredictor : public SmoothLinkPredictor {
 public:
  Vec2 SnrGradientDb(Vec2 a, Vec2 b, std::span<const Obstacle* const> known) const override {
    const Vec2 d = a - b;
    Vec2 g = (-30 / std::log(10.0) / NormSquared(d)) * d;
    for (const Obstacle* o : known) {
      const Vec2 e = a - o->Center();
      g += (8 * 2.0 / 25 * std::exp(-NormSquared(e) / 25)) * e;
    }
    return g;
  }
};

Vec2 CentralDifference(const LinkTerm& t, Vec2 p, std::span<const Vec2> q,
                       std::span<const Obstacle* const> known, const LinkQualityPredictor& pr,
                       double h) {
  const Vec2 dx{h, 0}, dy{0, h};
  return {(t.Value(p + dx, q, known, pr) - t.Value(p - dx, q, known, pr)) / (2 * h),
          (t.Value(p + dy, q, known, pr) - t.Value(p - dy, q, known, pr)) / (2 * h)};
}

TEST(LinkQualityPredictor, DefaultGradientIsTheCentralDifference) {
  const Obstacle o = Obstacle::Circle({5, 5}, 1);
  const Obstacle* known[] = {&o};
  const SmoothLinkPredictor fd;
  const AnalyticPredictor exact;
  for (Vec2 a : {Vec2{3, 4}, Vec2{-7, 2}, Vec2{6, 6}}) {
    const Vec2 g = fd.SnrGradientDb(a, {20, 0}, known);
    const Vec2 e = exact.SnrGradientDb(a, {20, 0}, known);
    EXPECT_NEAR(g.x, e.x, 1e-4);
    EXPECT_NEAR(g.y, e.y, 1e-4);
  }
}

TEST(LinkTerm, GradientMatchesFiniteDifferences) {
  const Obstacle o = Obstacle::Circle({8, 3}, 1);
  const Obstacle* known[] = {&o};
  const AnalyticPredictor pr;
  // SNR at 20 m is 60 - 30 log10(20) = 21 dB: with threshold 15 and margin
  // 10 the term is active beyond ~ 12.6 m and zero inside.
  const LinkTerm t{.threshold_db = 15, .margin_db = 10};
  const std::vector<Vec2> partners{{0, 0}, {25, 10}};
  int active = 0;
  for (Vec2 p : {Vec2{20, 0}, Vec2{10, 4}, Vec2{-15, 9}, Vec2{30, -10}, Vec2{12, 5}}) {
    const Vec2 g = t.Gradient(p, partners, known, pr);
    const Vec2 fd = CentralDifference(t, p, partners, known, pr, 1e-5);
    const double scale = std::max(1.0, Norm(g));
    EXPECT_NEAR(g.x, fd.x, 1e-5 * scale) << p.x << "," << p.y;
    EXPECT_NEAR(g.y, fd.y, 1e-5 * scale) << p.x << "," << p.y;
    active += t.Value(p, partners, known, pr) > 0 ? 1 : 0;
  }
  EXPECT_GE(active, 3);  // the check covered the active branch, not just zeros
}

TEST(LinkTerm, ZeroInsideTheMarginAndPullsTowardsThePartnerBeyondIt) {
  const AnalyticPredictor pr;
  const LinkTerm t{.threshold_db = 15, .margin_db = 3};
  const std::vector<Vec2> partner{{0, 0}};
  // SNR(5 m) = 39 dB >= 18: no term, no gradient.
  EXPECT_EQ(t.Value({5, 0}, partner, {}, pr), 0);
  EXPECT_EQ(t.Gradient({5, 0}, partner, {}, pr), (Vec2{}));
  // SNR(200 m) = -9 dB: u = 27 dB; -grad points back at the partner.
  EXPECT_NEAR(t.Value({200, 0}, partner, {}, pr), 27.03 * 27.03, 1);
  const Vec2 g = t.Gradient({200, 0}, partner, {}, pr);
  EXPECT_GT(g.x, 0);
  EXPECT_NEAR(g.y, 0, 1e-12);
}

TEST(LinkTerm, EntersJOnlyWhenWeightedAndGivenAPredictor) {
  const AnalyticPredictor pr;
  const std::vector<Vec2> partners{{0, 0}};
  const std::vector<Vec2> neighbours{{3, 1}};
  FieldInput in;
  in.target = Target::Point({50, 0});
  in.neighbours = neighbours;
  in.link_partners = partners;
  in.predictor = &pr;
  const Vec2 p{60, 0};  // SNR(60 m) = 6.7 dB < 15 + 3
  const PotentialField off;
  PotentialWeights w;
  w.link = 0.5;
  PotentialTerms terms;
  terms.link = {.threshold_db = 15, .margin_db = 3};
  const PotentialField on(w, terms);
  EXPECT_EQ(off.Terms(p, in).link, 0);
  const double link = 0.5 * terms.link.Value(p, partners, {}, pr);
  EXPECT_GT(link, 0);
  EXPECT_DOUBLE_EQ(on.Terms(p, in).link, link);
  EXPECT_DOUBLE_EQ(on.Value(p, in), off.Value(p, in) + link);
  const Vec2 dg = on.Gradient(p, in) - off.Gradient(p, in);
  const Vec2 want = 0.5 * terms.link.Gradient(p, partners, {}, pr);
  EXPECT_NEAR(dg.x, want.x, 1e-12);
  EXPECT_NEAR(dg.y, want.y, 1e-12);
  // Without a predictor the term is absent, whatever the weight.
  in.predictor = nullptr;
  EXPECT_EQ(on.Gradient(p, in), off.Gradient(p, in));
  EXPECT_THROW(PotentialField(PotentialWeights{.link = -1}), std::invalid_argument);
  PotentialTerms bad;
  bad.link.margin_db = -1;
  EXPECT_THROW(PotentialField({}, bad), std::invalid_argument);
}

}  // namespace
}  // namespace swarmnet
