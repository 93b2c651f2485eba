#include "swarmnet/wifi/propagation/fresnel-obstruction.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <span>
#include <stdexcept>

namespace swarmnet {
namespace {

// A point of the 1D profile: distance u along the path from a, signed lateral
// offset w from the line of sight (positive to the left of a -> b).
struct ProfilePoint {
  double u;
  double w;
};

// An obstacle reduced to a knife edge with two possible tips: side 0 means the
// ray passes on the +w side of the obstacle (so must stay at or above the
// tip), side 1 on the -w side (at or below it).
struct Edge {
  int id;
  ProfilePoint tip[2];
  bool usable[2];
  int side;  // the easier side against the direct path
  double h;  // penetration on that side against the direct path
  double v;
  double inside_m;
  double Position() const { return tip[side].u; }
};

// Fixed storage for the usual handful of edges; spills to the heap only for a
// link that passes near more than kSmall obstacles.
class EdgeList {
 public:
  static constexpr size_t kSmall = 32;
  void Push(const Edge& e) {
    if (size_ == kSmall && spill_.empty()) spill_.assign(small_.begin(), small_.end());
    if (!spill_.empty()) {
      spill_.push_back(e);
    } else {
      small_[size_] = e;
    }
    ++size_;
  }
  // Inserts e before position `at` (<= size).
  void Insert(size_t at, const Edge& e) {
    Push(e);
    const std::span<Edge> all = Edges();
    std::rotate(all.begin() + static_cast<std::ptrdiff_t>(at), all.end() - 1, all.end());
  }
  std::span<Edge> Edges() { return {spill_.empty() ? small_.data() : spill_.data(), size_}; }

 private:
  std::array<Edge, kSmall> small_;
  size_t size_ = 0;
  std::vector<Edge> spill_;
};

double Floored(double v, KnifeEdgeMethod method) {
  if (v <= kKnifeEdgeNoLossV) return 0;
  // The exact J(v) dips to about -0.1 dB near the cut-off (Fresnel-zone
  // ripple); an obstacle is never counted as a gain.
  return std::max(0.0, KnifeEdgeLossDb(v, method));
}

// v of one side of edge e on the sub-path p0 -> p1 of the profile: heights
// measured from the chord p0-p1, distances from p0 and to p1. This is the
// sub-path construction of Deygout and of Epstein-Peterson; for two tips on
// the same side it reduces to h' = h - h_m d / d_m.
bool SideV(const Edge& e, int side, ProfilePoint p0, ProfilePoint p1, double wavelength,
           double* v) {
  if (!e.usable[side]) return false;
  const ProfilePoint t = e.tip[side];
  const double d1 = t.u - p0.u, d2 = p1.u - t.u;
  if (!(d1 > 0 && d2 > 0)) return false;
  const double line = p0.w + (p1.w - p0.w) * d1 / (d1 + d2);
  const double h = side == 0 ? t.w - line : line - t.w;
  *v = DiffractionParameter(h, wavelength, d1, d2);
  return true;
}

// The easier side's v on a sub-path; false when neither tip lies inside it.
bool EdgeV(const Edge& e, ProfilePoint p0, ProfilePoint p1, double wavelength, double* v,
           int* side) {
  double best = std::numeric_limits<double>::infinity();
  bool found = false;
  for (int s = 0; s < 2; ++s) {
    double vs;
    if (SideV(e, s, p0, p1, wavelength, &vs) && vs < best) {
      best = vs;
      *side = s;
      found = true;
    }
  }
  *v = best;
  return found;
}

}  // namespace

FresnelObstructionLoss::FresnelObstructionLoss(const ObstacleSet& obstacles,
                                               ObstructionConfig config)
    : obstacles_(&obstacles), config_(config) {}

double FresnelObstructionLoss::LossDb(Vec2 a, Vec2 b, double wavelength_m) const {
  return LossDb(a, b, wavelength_m, nullptr);
}

double FresnelObstructionLoss::LossDb(Vec2 a, Vec2 b, double wavelength_m,
                                      std::vector<EdgeReport>* report) const {
  bool exact;
  return Evaluate(a, b, wavelength_m, report, std::numeric_limits<double>::infinity(), &exact);
}

double FresnelObstructionLoss::LossBoundDb(Vec2 a, Vec2 b, double wavelength_m, double enough_db,
                                           bool* exact) const {
  return Evaluate(a, b, wavelength_m, nullptr, enough_db, exact);
}

double FresnelObstructionLoss::Evaluate(Vec2 a, Vec2 b, double wavelength_m,
                                        std::vector<EdgeReport>* report, double enough_db,
                                        bool* exact) const {
  *exact = true;
  if (!(std::isfinite(wavelength_m) && wavelength_m > 0)) {
    throw std::invalid_argument("FresnelObstructionLoss: wavelength must be finite and > 0");
  }
  if (report != nullptr) report->clear();
  const double D = Distance(a, b);
  if (!(D > 0)) return 0;
  const Vec2 along = (b - a) / D;
  const Vec2 left = Perp(along);
  const auto to_profile = [&](Vec2 p) { return ProfilePoint{Dot(p - a, along), Dot(p - a, left)}; };
  const Segment los{a, b};
  const ProfilePoint start{0, 0}, end{D, 0};
  const KnifeEdgeMethod method = config_.knife_edge;

  // An edge clearing the line of sight by c at u has v = -c sqrt(2D/(lambda
  // u (D-u))), largest at mid-path, so nothing farther than
  // 0.78 sqrt(lambda D / 8) from the path can reach v > -0.78. 1% margin.
  const double half_width = 1.01 * -kKnifeEdgeNoLossV * std::sqrt(wavelength_m * D / 8.0);
  // Tips exactly at an end of the path (a polygon reaching past a or b) would
  // give r1 = 0; keep them a hair inside so they read as "very hard to pass".
  const double u_min = 1e-6 * D, u_max = D - u_min;
  const auto k_at = [&](double u) { return DiffractionParameter(1.0, wavelength_m, u, D - u); };

  // The knife edge of obstacle `id` in the direct path's profile, its easier
  // side and v against the direct path; false when no part of the obstacle
  // lies beside the path's span 0 < u < D.
  const auto make_edge = [&](int id, Edge* out) -> bool {
    const Obstacle& o = (*obstacles_)[id];
    Edge e{};
    e.id = id;
    if (o.IsCircle()) {
      // The circle's extreme points across the path lie on the perpendicular
      // through its centre. A centre beyond an end (possible only when that
      // end is inside the circle or the circle misses the span) is treated
      // like a polygon: its chord on the end's perpendicular, kept a hair
      // inside, reads as "very hard to pass".
      const ProfilePoint c = to_profile(o.Center());
      const double beyond = c.u < 0 ? -c.u : (c.u > D ? c.u - D : 0.0);
      if (!(beyond < o.Radius())) return false;
      const double half = std::sqrt(o.Radius() * o.Radius() - beyond * beyond);
      const double u = std::clamp(c.u, u_min, u_max);
      e.tip[0] = {u, c.w + half};
      e.tip[1] = {u, c.w - half};
      e.usable[0] = e.usable[1] = true;
    } else {
      // Candidate tips: the vertices within the path's span and the points
      // where the boundary crosses the span's ends (the part of the polygon
      // beside the path). For each side keep the candidate of largest v.
      double best[3] = {-std::numeric_limits<double>::infinity(),
                        -std::numeric_limits<double>::infinity(),
                        -std::numeric_limits<double>::infinity()};
      ProfilePoint clear{};  // least clearance when the polygon misses the path
      bool any = false, above = false, below = false;
      const auto consider = [&](ProfilePoint p) {
        p.u = std::clamp(p.u, u_min, u_max);
        any = true;
        above |= p.w > 0;
        below |= p.w < 0;
        const double k = k_at(p.u);
        if (p.w * k > best[0]) best[0] = p.w * k, e.tip[0] = p;
        if (-p.w * k > best[1]) best[1] = -p.w * k, e.tip[1] = p;
        if (-std::abs(p.w) * k > best[2]) best[2] = -std::abs(p.w) * k, clear = p;
      };
      const auto verts = o.Vertices();
      for (size_t i = 0; i < verts.size(); ++i) {
        const ProfilePoint p = to_profile(verts[i]);
        const ProfilePoint q = to_profile(verts[(i + 1) % verts.size()]);
        if (p.u > 0 && p.u < D) consider(p);
        for (const double cut : {0.0, D}) {
          if ((p.u < cut) != (q.u < cut)) {
            consider({cut, p.w + (q.w - p.w) * (cut - p.u) / (q.u - p.u)});
          }
        }
      }
      if (!any) return false;
      e.usable[0] = e.usable[1] = true;
      if (above && below && !o.Intersects(los)) {
        // Parts on both sides but the path threads between them (a concave
        // polygon around an end): one knife edge, its nearest part, passed
        // on the path's side.
        const int side = clear.w < 0 ? 0 : 1;
        e.tip[side] = clear;
        e.usable[1 - side] = false;
      }
    }
    int side = 0;
    if (!EdgeV(e, start, end, wavelength_m, &e.v, &side)) return false;
    e.side = side;
    e.h = side == 0 ? e.tip[side].w : -e.tip[side].w;
    *out = e;
    return true;
  };
  const auto to_world = [&](ProfilePoint p) { return a + along * p.u + left * p.w; };
  // Largest v against the chord p0-p1 of any obstacle but `skip` whose tip
  // lies strictly between them, found in the chord's own corridor: an edge
  // can matter for a sub-path while clearing the direct path's first zone.
  // Sets *worst_edge (side chosen against the chord) when one is in the zone.
  const auto worst_on_chord = [&](ProfilePoint p0, ProfilePoint p1, int skip_a, int skip_b,
                                  Edge* worst_edge) {
    double worst = -std::numeric_limits<double>::infinity();
    const double length = std::hypot(p1.u - p0.u, p1.w - p0.w);
    if (!(length > 0)) return worst;
    const double hw = 1.01 * -kKnifeEdgeNoLossV * std::sqrt(wavelength_m * length / 8.0);
    obstacles_->VisitCorridor({to_world(p0), to_world(p1)}, hw, [&](int id) {
      if (id == skip_a || id == skip_b) return;
      Edge e;
      if (!make_edge(id, &e)) return;
      double v;
      int side;
      if (!EdgeV(e, p0, p1, wavelength_m, &v, &side)) return;
      if (!(e.tip[side].u > p0.u && e.tip[side].u < p1.u) || v <= worst) return;
      worst = v;
      if (worst_edge != nullptr) {
        e.side = side;
        *worst_edge = e;
      }
    });
    return worst;
  };

  // Bounding (LossBoundDb): the total of kDeygout and kSingleWorst is at
  // least J of any one edge against the direct path (J floored at 0 is
  // non-decreasing in v and the main edge has the largest v) plus the
  // through-loss seen so far (non-negative terms), and every partial sum
  // below is formed in the order the exact total adds the same terms, so
  // rounding keeps it below the exact value.
  const bool bounding = std::isfinite(enough_db) && config_.db_per_meter_inside >= 0 &&
                        config_.multi_edge != MultiEdgeMethod::kEpsteinPeterson;
  if (bounding && enough_db <= 0) {
    *exact = false;  // the loss is never negative
    return 0;
  }
  // Below this v an edge alone cannot reach enough_db, so its J is not
  // worth evaluating on the direct path (a guess from P.526 eq. 32 inverted,
  // 0.6 dB below: eq. 32 is within 0.5 dB of eq. 31; only the cost depends
  // on it, never the result).
  double v_try = std::numeric_limits<double>::infinity();
  if (bounding) {
    const double y = std::pow(10.0, (std::min(enough_db, 1000.0) - 0.6 - 6.9) / 20.0);
    v_try = (y * y - 1) / (2 * y) + 0.1;
  }
  double bound = -1;     // >= 0 once the direct path's query found enough
  double best_v = -1e9;  // largest v tried so far

  // The largest v against the chord p0-p1 among `listed` edges (but
  // `skip`) that worst_on_chord(p0, p1, skip, -1) would visit and accept: a
  // lower bound of what it returns.
  const auto worst_listed_on_chord = [&](std::span<const Edge> listed, ProfilePoint p0,
                                         ProfilePoint p1, int skip) {
    double worst = -std::numeric_limits<double>::infinity();
    const double length = std::hypot(p1.u - p0.u, p1.w - p0.w);
    if (!(length > 0)) return worst;
    const double hw = 1.01 * -kKnifeEdgeNoLossV * std::sqrt(wavelength_m * length / 8.0);
    const Segment chord{to_world(p0), to_world(p1)};
    for (const Edge& e : listed) {
      if (e.id == skip || !obstacles_->InCorridor(e.id, chord, hw)) continue;
      double v;
      int side;
      if (!EdgeV(e, p0, p1, wavelength_m, &v, &side)) continue;
      if (!(e.tip[side].u > p0.u && e.tip[side].u < p1.u) || v <= worst) continue;
      worst = v;
    }
    return worst;
  };

  EdgeList list;
  double inside_db = 0;
  obstacles_->VisitCorridorUntil(los, half_width, [&](int id) {
    Edge e;
    if (!make_edge(id, &e)) return false;
    if (e.v < kKnifeEdgeNoLossV) return false;  // outside the first zone's reach
    // The line of sight's length inside counts for the obstacles that are
    // edges, and only for them (one that crosses the path always is).
    const bool want_chord = config_.db_per_meter_inside > 0 || report != nullptr;
    e.inside_m = want_chord ? (*obstacles_)[id].ChordLength(los) : 0.0;
    inside_db += config_.db_per_meter_inside * e.inside_m;
    list.Push(e);
    if (!bounding || !(e.v > best_v) || e.v < v_try) return false;
    best_v = e.v;
    // This edge need not be the main one: its J may exceed the main edge's
    // by rounding noise of the Fresnel integrals (their computed values need
    // not be monotone to the last bit), far below the 1e-9 dB given away.
    const double lb = Floored(e.v, method) + inside_db - 1e-9;
    if (!(lb >= enough_db)) return false;
    bound = lb;
    return true;
  });
  if (bound >= 0) {
    *exact = false;
    return bound;
  }

  const std::span<Edge> edges = list.Edges();
  std::sort(edges.begin(), edges.end(),
            [](const Edge& x, const Edge& y) { return x.Position() < y.Position(); });

  double loss = 0;
  if (!edges.empty()) {
    switch (config_.multi_edge) {
      case MultiEdgeMethod::kSingleWorst: {
        double worst = -std::numeric_limits<double>::infinity();
        for (const Edge& e : edges) worst = std::max(worst, e.v);
        loss = Floored(worst, method);
        break;
      }
      case MultiEdgeMethod::kDeygout: {
        // Deygout (1966): the main edge against the direct path, then the
        // worst edge of each sub-path from an end to the main edge's tip,
        // searched in that sub-path's own corridor.
        const Edge* main = &edges[0];
        for (const Edge& e : edges) {
          if (e.v > main->v) main = &e;
        }
        const ProfilePoint tip = main->tip[main->side];
        // The same sums as Jm + J1 + J2 + inside, in that order; each partial
        // one is a lower bound of the total.
        loss = Floored(main->v, method);
        if (bounding && loss + inside_db >= enough_db) {
          *exact = false;
          return loss + inside_db;
        }
        // Without the sub-paths' queries: their worst edges are at least as
        // bad as any edge of the direct path's list that the sub-path's
        // query would visit (the same make_edge, side choice and filters).
        if (bounding) {
          const double v1 = worst_listed_on_chord(edges, start, tip, main->id);
          const double v2 = worst_listed_on_chord(edges, tip, end, main->id);
          // Eq. 32 is within 0.5 dB of eq. 31 (v > -0.7): the Fresnel
          // integrals are only worth evaluating when the bound may decide.
          const bool may = method == KnifeEdgeMethod::kApprox ||
                           loss + Floored(v1, KnifeEdgeMethod::kApprox) +
                                   Floored(v2, KnifeEdgeMethod::kApprox) + inside_db + 1.2 >=
                               enough_db;
          if (may) {
            // v1, v2 are at most the sub-paths' worst v; 1e-9 dB as above.
            const double lb = loss + Floored(v1, method) + Floored(v2, method) + inside_db - 1e-9;
            if (lb >= enough_db) {
              *exact = false;
              return lb;
            }
          }
        }
        loss = loss + Floored(worst_on_chord(start, tip, main->id, -1, nullptr), method);
        if (bounding && loss + inside_db >= enough_db) {
          *exact = false;
          return loss + inside_db;
        }
        loss = loss + Floored(worst_on_chord(tip, end, main->id, -1, nullptr), method);
        break;
      }
      case MultiEdgeMethod::kEpsteinPeterson: {
        // Epstein & Peterson (1953): each edge against the chord between the
        // tips of its neighbours (or the path's ends), losses added. The
        // edges are those in the direct path's first zone plus, repeatedly,
        // the worst edge in the first zone of a chord between neighbours
        // (an edge the direct path clears may still stand in a chord's way).
        // `edges` (in `list`) grows in place; each round adds one edge.
        const auto n = [&] { return list.Edges().size(); };
        const auto point = [&](size_t i) {  // 0 = start, n() + 1 = end
          if (i == 0) return start;
          if (i == n() + 1) return end;
          const Edge& e = list.Edges()[i - 1];
          return e.tip[e.side];
        };
        const auto id_at = [&](size_t i) {
          return i == 0 || i == n() + 1 ? -1 : list.Edges()[i - 1].id;
        };
        const auto in_chain = [&](int id) {
          for (const Edge& c : list.Edges()) {
            if (c.id == id) return true;
          }
          return false;
        };
        for (size_t round = 0; round < 64; ++round) {
          bool added = false;
          for (size_t i = 0; i <= n() && !added; ++i) {
            Edge e;
            const double v = worst_on_chord(point(i), point(i + 1), id_at(i), id_at(i + 1), &e);
            if (v < kKnifeEdgeNoLossV || in_chain(e.id)) continue;
            list.Insert(i, e);
            added = true;
          }
          if (!added) break;
        }
        const std::span<const Edge> chain = list.Edges();
        for (size_t i = 1; i <= chain.size(); ++i) {
          double v;
          int side;
          if (EdgeV(chain[i - 1], point(i - 1), point(i + 1), wavelength_m, &v, &side)) {
            loss += Floored(v, method);
          }
        }
        break;
      }
    }
  }

  if (report != nullptr) {
    // The edges in the direct path's first zone (Epstein-Peterson may have
    // added others, which clear it).
    for (const Edge& e : list.Edges()) {
      if (e.v < kKnifeEdgeNoLossV) continue;
      const double d1 = e.Position();
      report->push_back({e.id, d1, D - d1, e.h, FirstFresnelZoneRadius(wavelength_m, d1, D - d1),
                         e.v, Floored(e.v, method), e.inside_m});
    }
  }
  return loss + inside_db;
}

}  // namespace swarmnet
