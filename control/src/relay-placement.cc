// Relay placement: deterministic annealing with the coverage and
// connectivity constraints as penalties, a k-means++ baseline and an
// exhaustive grid reference (see the header and
// docs/models/relay-placement.md).
#include "swarmnet/control/relay-placement.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "swarmnet/core/random.h"

namespace swarmnet {
namespace {

constexpr double kSlack = 1e-9;  // metres of tolerance in the exact constraint checks

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("relay placement: " + what);
}

void ValidateInput(std::span<const Vec2> ground, const PlacementProblem& p) {
  Require(!ground.empty(), "no ground vehicles");
  for (size_t i = 0; i < ground.size(); ++i) {
    Require(std::isfinite(ground[i].x) && std::isfinite(ground[i].y),
            "ground vehicle " + std::to_string(i) + " has a non-finite position");
  }
  Require(std::isfinite(p.r1) && p.r1 > 0, "r1 must be finite and > 0");
  Require(std::isfinite(p.r2) && p.r2 > 0, "r2 must be finite and > 0");
  Require(std::isfinite(p.r_ground), "r_ground must be finite");
  Require(p.min_avs >= 0, "min_avs must be >= 0");
  Require(p.max_avs >= 1 && p.max_avs <= 64, "max_avs must be in [1, 64]");
  Require(p.min_avs <= p.max_avs, "min_avs must be <= max_avs");
}

void ValidateAnnealing(const AnnealingConfig& c) {
  Require(std::isfinite(c.initial_temperature), "initial_temperature must be finite");
  Require(c.cooling > 0 && c.cooling < 1, "cooling must be in (0, 1)");
  Require(std::isfinite(c.min_temperature) && c.min_temperature > 0,
          "min_temperature must be finite and > 0");
  Require(std::isfinite(c.split_perturbation) && c.split_perturbation > 0,
          "split_perturbation must be finite and > 0");
  Require(std::isfinite(c.penalty_weight) && c.penalty_weight > 0,
          "penalty_weight must be finite and > 0");
  Require(c.max_iterations_per_temperature >= 1, "max_iterations_per_temperature must be >= 1");
  Require(std::isfinite(c.tolerance) && c.tolerance > 0, "tolerance must be finite and > 0");
  Require(c.polish_rounds >= 0, "polish_rounds must be >= 0");
  Require(c.projection_sweeps >= 0, "projection_sweeps must be >= 0");
  Require(c.constraint_margin >= 0 && c.constraint_margin < 0.5,
          "constraint_margin must be in [0, 0.5)");
}

// Symmetric 2x2 matrix [a b; b c]: largest eigenvalue and its unit eigenvector.
std::pair<double, Vec2> PrincipalAxis(double a, double b, double c) {
  const double mean = 0.5 * (a + c);
  const double half = 0.5 * (a - c);
  const double lambda = mean + std::sqrt(half * half + b * b);
  Vec2 v;
  if (std::abs(b) > 1e-300) {
    v = Normalized(Vec2{lambda - c, b});
  } else {
    v = a >= c ? Vec2{1, 0} : Vec2{0, 1};
  }
  return {lambda, v};
}

// Edges (j, k) of a Euclidean minimum spanning tree of pts (Prim, O(K^2)).
std::vector<std::pair<int, int>> SpanningTree(std::span<const Vec2> pts) {
  const int k = static_cast<int>(pts.size());
  std::vector<std::pair<int, int>> edges;
  if (k < 2) return edges;
  std::vector<bool> in(k, false);
  std::vector<double> best(k, std::numeric_limits<double>::infinity());
  std::vector<int> from(k, -1);
  best[0] = 0;
  for (int step = 0; step < k; ++step) {
    int u = -1;
    for (int j = 0; j < k; ++j) {
      if (!in[j] && (u < 0 || best[j] < best[u])) u = j;
    }
    in[u] = true;
    if (from[u] >= 0) edges.emplace_back(from[u], u);
    for (int j = 0; j < k; ++j) {
      const double d = DistanceSquared(pts[u], pts[j]);
      if (!in[j] && d < best[j]) {
        best[j] = d;
        from[j] = u;
      }
    }
  }
  return edges;
}

bool AvsConnected(std::span<const Vec2> avs, double r2) {
  const size_t k = avs.size();
  if (k <= 1) return true;
  std::vector<bool> seen(k, false);
  std::vector<size_t> stack{0};
  seen[0] = true;
  size_t reached = 1;
  const double lim = (r2 + kSlack) * (r2 + kSlack);
  while (!stack.empty()) {
    const size_t u = stack.back();
    stack.pop_back();
    for (size_t v = 0; v < k; ++v) {
      if (!seen[v] && DistanceSquared(avs[u], avs[v]) <= lim) {
        seen[v] = true;
        ++reached;
        stack.push_back(v);
      }
    }
  }
  return reached == k;
}

std::vector<int> NearestAv(std::span<const Vec2> ground, std::span<const Vec2> avs) {
  std::vector<int> nearest(ground.size(), -1);
  for (size_t i = 0; i < ground.size(); ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (size_t j = 0; j < avs.size(); ++j) {
      const double d = DistanceSquared(ground[i], avs[j]);
      if (d < best) {
        best = d;
        nearest[i] = static_cast<int>(j);
      }
    }
  }
  return nearest;
}

// Fill in the derived fields of a placement.
void Finish(std::span<const Vec2> ground, const PlacementProblem& p, RelayPlacement& r) {
  r.association = NearestAv(ground, r.avs);
  r.check = CheckPlacement(ground, r.cluster, r.clusters, r.avs, p);
  r.constraints_hold = r.check.Holds();
  r.distortion = PlacementDistortion(ground, r.avs);
}

// ---- deterministic annealing -------------------------------------------

class Annealer {
 public:
  Annealer(std::span<const Vec2> ground, std::span<const int> cluster, int clusters,
           const PlacementProblem& p, const AnnealingConfig& c)
      : x_(ground),
        cluster_(cluster),
        clusters_(clusters),
        p_(p),
        c_(c),
        weight_(1.0 / static_cast<double>(ground.size())),
        r1_(p.r1 * (1 - c.constraint_margin)),
        r2_(p.r2 * (1 - c.constraint_margin)) {}

  // Anneal with at most k codevectors; returns their positions.
  std::vector<Vec2> Run(int k, int& iterations, int& temperatures, int& splits) {
    iterations_ = 0;
    splits_ = 0;
    Vec2 mean;
    for (Vec2 xi : x_) mean += weight_ * xi;
    y_ = {mean};
    mass_ = {1.0};
    const double t_first = 2 * Covariance(0).first;
    double t = c_.initial_temperature > 0 ? c_.initial_temperature : std::max(1.25 * t_first, 1.0);
    t = std::max(t, c_.min_temperature);
    double mu = c_.penalty_weight;
    int steps = 0;
    for (; t >= c_.min_temperature; t *= c_.cooling) {
      ++steps;
      Converge(t, mu);
      if (SplitCritical(t, k)) Converge(t, mu);
    }
    t = c_.min_temperature;
    // Codevectors the distortion never asked for (the data have fewer
    // natural clusters than k), placed where a constraint is violated.
    while (static_cast<int>(y_.size()) < k) {
      if (!Insert()) break;
      Converge(t, mu);
    }
    for (int round = 0; round < c_.polish_rounds && !Feasible(); ++round) {
      mu *= 10;
      Converge(t, mu);
    }
    if (!Feasible()) Project();
    iterations += iterations_;
    temperatures += steps;
    splits = splits_;
    return y_;
  }

 private:
  bool Feasible() const { return CheckPlacement(x_, cluster_, clusters_, y_, p_).Holds(); }

  // The penalty's infinite-weight limit, reached directly: Gauss-Seidel
  // projections onto the violated constraints (an AV onto its cluster's
  // r1 circle; both ends of a too-long spanning-tree edge to r2 apart),
  // sweep after sweep. A quadratic penalty spreads a residual violation
  // along a chain of relays and the averaging update removes it slowly; a
  // projection removes it where it is.
  void Project() {
    const size_t n = x_.size();
    for (int sweep = 0; sweep < c_.projection_sweeps; ++sweep) {
      ++iterations_;
      bool violated = false;
      for (int cl = 0; cl < clusters_; ++cl) {
        double best = std::numeric_limits<double>::infinity();
        size_t bi = 0, bj = 0;
        for (size_t i = 0; i < n; ++i) {
          if (cluster_[i] != cl) continue;
          for (size_t j = 0; j < y_.size(); ++j) {
            const double d = DistanceSquared(x_[i], y_[j]);
            if (d < best) {
              best = d;
              bi = i;
              bj = j;
            }
          }
        }
        const double d = std::sqrt(best);
        if (d <= r1_) continue;
        violated = true;
        y_[bj] = x_[bi] + (r1_ / d) * (y_[bj] - x_[bi]);
      }
      for (const auto& [j, l] : SpanningTree(y_)) {
        const double d = Distance(y_[j], y_[l]);
        if (d <= r2_) continue;
        violated = true;
        const Vec2 shift = (0.5 * (d - r2_) / d) * (y_[l] - y_[j]);
        y_[j] += shift;
        y_[l] -= shift;
      }
      if (!violated) break;
    }
  }

  // Gibbs associations p(y_j | x_i) for the current codevectors.
  void Associate(double t) {
    const size_t n = x_.size();
    const size_t k = y_.size();
    assoc_.assign(n * k, 0.0);
    std::vector<double> logit(k);
    for (size_t i = 0; i < n; ++i) {
      double top = -std::numeric_limits<double>::infinity();
      for (size_t j = 0; j < k; ++j) {
        logit[j] = mass_[j] > 0 ? std::log(mass_[j]) - DistanceSquared(x_[i], y_[j]) / t
                                : -std::numeric_limits<double>::infinity();
        top = std::max(top, logit[j]);
      }
      double sum = 0;
      for (size_t j = 0; j < k; ++j) {
        const double e = std::isfinite(logit[j]) ? std::exp(logit[j] - top) : 0.0;
        assoc_[i * k + j] = e;
        sum += e;
      }
      for (size_t j = 0; j < k; ++j) assoc_[i * k + j] /= sum;
    }
  }

  // Weighted covariance of codevector j's cluster: (lambda_max, axis).
  std::pair<double, Vec2> Covariance(size_t j) const {
    const size_t k = y_.size();
    double a = 0, b = 0, c = 0, m = 0;
    for (size_t i = 0; i < x_.size(); ++i) {
      const double w = weight_ * (k == 1 ? 1.0 : assoc_[i * k + j]);
      const Vec2 d = x_[i] - y_[j];
      a += w * d.x * d.x;
      b += w * d.x * d.y;
      c += w * d.y * d.y;
      m += w;
    }
    if (m <= 1e-12) return {0.0, Vec2{1, 0}};
    return PrincipalAxis(a / m, b / m, c / m);
  }

  // One majorise-minimise update of every codevector; returns the largest move.
  double Update(double t, double mu) {
    Associate(t);
    const size_t n = x_.size();
    const size_t k = y_.size();
    std::vector<Vec2> num(k);
    std::vector<double> den(k, 0.0);
    for (size_t j = 0; j < k; ++j) mass_[j] = 0;
    for (size_t i = 0; i < n; ++i) {
      for (size_t j = 0; j < k; ++j) {
        const double w = weight_ * assoc_[i * k + j];
        mass_[j] += w;
        num[j] += w * x_[i];
        den[j] += w;
      }
    }
    // Coverage: the cluster's closest member-AV pair, pulled to distance r1.
    std::vector<double> best(clusters_, std::numeric_limits<double>::infinity());
    std::vector<std::pair<size_t, size_t>> arg(clusters_);
    for (size_t i = 0; i < n; ++i) {
      for (size_t j = 0; j < k; ++j) {
        const double d = DistanceSquared(x_[i], y_[j]);
        if (d < best[cluster_[i]]) {
          best[cluster_[i]] = d;
          arg[cluster_[i]] = {i, j};
        }
      }
    }
    for (int cl = 0; cl < clusters_; ++cl) {
      const double d = std::sqrt(best[cl]);
      if (d <= r1_) continue;
      const auto [i, j] = arg[cl];
      const Vec2 target = x_[i] + (r1_ / d) * (y_[j] - x_[i]);
      num[j] += mu * target;
      den[j] += mu;
    }
    // Connectivity: every spanning-tree edge longer than r2, pulled to r2.
    // The term mu (|y_j - y_l| - r2)^2 couples both ends; with delta the
    // excess vector, 2 mu |y_j - (y_j0 - delta / 2)|^2 + (the same for l)
    // majorises it and separates (each end takes half of the correction,
    // at twice the weight), so the update still never increases the cost.
    for (const auto& [j, l] : SpanningTree(y_)) {
      const double d = Distance(y_[j], y_[l]);
      if (d <= r2_) continue;
      const Vec2 delta = ((d - r2_) / d) * (y_[j] - y_[l]);
      num[j] += 2 * mu * (y_[j] - 0.5 * delta);
      den[j] += 2 * mu;
      num[l] += 2 * mu * (y_[l] + 0.5 * delta);
      den[l] += 2 * mu;
    }
    double moved = 0;
    for (size_t j = 0; j < k; ++j) {
      if (den[j] <= 1e-300) continue;
      const Vec2 next = num[j] / den[j];
      moved = std::max(moved, Distance(next, y_[j]));
      y_[j] = next;
    }
    return moved;
  }

  void Converge(double t, double mu) {
    for (int it = 0; it < c_.max_iterations_per_temperature; ++it) {
      ++iterations_;
      if (Update(t, mu) < c_.tolerance) break;
    }
    Associate(t);
  }

  // Split every codevector whose critical temperature 2 lambda_max lies
  // above t, while fewer than k exist. Returns whether any split happened.
  bool SplitCritical(double t, int k) {
    bool any = false;
    const size_t existing = y_.size();
    std::vector<std::pair<double, Vec2>> axes(existing);
    for (size_t j = 0; j < existing; ++j) axes[j] = Covariance(j);
    for (size_t j = 0; j < existing && static_cast<int>(y_.size()) < k; ++j) {
      const auto [lambda, v] = axes[j];
      if (mass_[j] <= 1e-12 || t >= 2 * lambda) continue;
      const double delta = std::max(c_.split_perturbation * std::sqrt(lambda), 1e-6);
      const Vec2 base = y_[j];
      y_[j] = base + delta * v;
      y_.push_back(base - delta * v);
      mass_[j] *= 0.5;
      mass_.push_back(mass_[j]);
      ++splits_;
      any = true;
    }
    if (any) Associate(t);
    return any;
  }

  // Add one codevector where the constraints are violated: the midpoint of
  // the longest spanning-tree edge over r2, else on the way from the
  // nearest AV to an uncovered cluster's nearest member. False when both
  // constraints hold (no codevector is needed).
  bool Insert() {
    const auto edges = SpanningTree(y_);
    double longest = p_.r2;
    Vec2 where;
    bool found = false;
    for (const auto& [j, l] : edges) {
      const double d = Distance(y_[j], y_[l]);
      if (d > longest) {
        longest = d;
        where = 0.5 * (y_[j] + y_[l]);
        found = true;
      }
    }
    if (!found) {
      double worst = p_.r1;
      for (int cl = 0; cl < clusters_; ++cl) {
        double best = std::numeric_limits<double>::infinity();
        Vec2 xi, yj;
        for (size_t i = 0; i < x_.size(); ++i) {
          if (cluster_[i] != cl) continue;
          for (Vec2 y : y_) {
            const double d = Distance(x_[i], y);
            if (d < best) {
              best = d;
              xi = x_[i];
              yj = y;
            }
          }
        }
        if (best > worst) {
          worst = best;
          // Half of r1 from the member, on the segment towards the AV.
          where = xi + (0.5 * p_.r1 / best) * (yj - xi);
          found = true;
        }
      }
    }
    if (!found) return false;
    constexpr double kSeedMass = 1e-3;
    for (double& m : mass_) m *= 1 - kSeedMass;
    y_.push_back(where);
    mass_.push_back(kSeedMass);
    return true;
  }

  std::span<const Vec2> x_;
  std::span<const int> cluster_;
  int clusters_;
  const PlacementProblem& p_;
  const AnnealingConfig& c_;
  double weight_;   // p(x_i) = 1 / N
  double r1_, r2_;  // the radii the penalties aim at, a margin inside r1 and r2
  std::vector<Vec2> y_;
  std::vector<double> mass_;   // p(y_j)
  std::vector<double> assoc_;  // p(y_j | x_i), row-major N x K
  int iterations_ = 0;
  int splits_ = 0;
};

// ---- exhaustive reference -------------------------------------------------

struct Grid {
  std::vector<Vec2> cells;
  std::vector<uint64_t> covers;  // bit c: the cell is within r1 of a member of cluster c
  std::vector<double> d2;        // cells x N squared distances
};

class Exhaustive {
 public:
  Exhaustive(std::span<const Vec2> ground, std::span<const int> cluster, int clusters,
             const PlacementProblem& p, double step)
      : x_(ground), p_(p) {
    double lox = ground[0].x, hix = lox, loy = ground[0].y, hiy = loy;
    for (Vec2 v : ground) {
      lox = std::min(lox, v.x);
      hix = std::max(hix, v.x);
      loy = std::min(loy, v.y);
      hiy = std::max(hiy, v.y);
    }
    lox -= p.r1;
    loy -= p.r1;
    hix += p.r1;
    hiy += p.r1;
    const int nx = static_cast<int>(std::floor((hix - lox) / step)) + 1;
    const int ny = static_cast<int>(std::floor((hiy - loy) / step)) + 1;
    Require(static_cast<double>(nx) * ny <= 20000,
            "exhaustive grid has more than 20000 cells: use a larger grid_step");
    const double r1sq = (p.r1 + kSlack) * (p.r1 + kSlack);
    for (int a = 0; a < nx; ++a) {
      for (int b = 0; b < ny; ++b) {
        const Vec2 c{lox + a * step, loy + b * step};
        uint64_t mask = 0;
        for (size_t i = 0; i < ground.size(); ++i) {
          const double d = DistanceSquared(c, ground[i]);
          g_.d2.push_back(d);
          if (d <= r1sq) mask |= uint64_t{1} << cluster[i];
        }
        g_.cells.push_back(c);
        g_.covers.push_back(mask);
      }
    }
    all_ = clusters == 64 ? ~uint64_t{0} : (uint64_t{1} << clusters) - 1;
  }

  // Best placement with exactly k <= 3 cells; false if none is feasible.
  // Every connected set of three points has one that links to both others,
  // so k = 3 enumerates a centre and two of its neighbours.
  bool Search(int k, std::vector<Vec2>& out, double& distortion, int& examined) {
    found_ = false;
    best_ = std::numeric_limits<double>::infinity();
    examined_ = 0;
    const size_t cells = g_.cells.size();
    if (k == 1) {
      for (size_t a = 0; a < cells; ++a) {
        ++examined_;
        Consider({a});
      }
    } else {
      Neighbours();
      for (size_t m = 0; m < cells; ++m) {
        const std::vector<size_t>& nb = neighbours_[m];
        if (k == 2) {
          for (size_t a : nb) {
            if (a < m) continue;
            ++examined_;
            Consider({m, a});
          }
          continue;
        }
        const uint64_t need = all_ & ~g_.covers[m];
        for (size_t i = 0; i < nb.size(); ++i) {
          for (size_t j = i + 1; j < nb.size(); ++j) {
            ++examined_;
            if (((g_.covers[nb[i]] | g_.covers[nb[j]]) & need) != need) continue;
            Consider({m, nb[i], nb[j]});
          }
        }
      }
    }
    examined += static_cast<int>(std::min<int64_t>(examined_, std::numeric_limits<int>::max()));
    if (!found_) return false;
    out.clear();
    for (size_t c : best_pick_) out.push_back(g_.cells[c]);
    distortion = best_;
    return true;
  }

 private:
  void Neighbours() {
    if (!neighbours_.empty()) return;
    const size_t cells = g_.cells.size();
    const double r2sq = (p_.r2 + kSlack) * (p_.r2 + kSlack);
    neighbours_.resize(cells);
    for (size_t a = 0; a < cells; ++a) {
      for (size_t b = 0; b < cells; ++b) {
        if (a != b && DistanceSquared(g_.cells[a], g_.cells[b]) <= r2sq) {
          neighbours_[a].push_back(b);
        }
      }
    }
  }

  // A connected candidate: keep it if it covers every cluster and has less
  // distortion than the best so far.
  void Consider(std::initializer_list<size_t> pick) {
    uint64_t mask = 0;
    for (size_t c : pick) mask |= g_.covers[c];
    if (mask != all_) return;
    double sum = 0;
    const size_t n = x_.size();
    for (size_t i = 0; i < n; ++i) {
      double m = std::numeric_limits<double>::infinity();
      for (size_t c : pick) m = std::min(m, g_.d2[c * n + i]);
      sum += m;
    }
    sum /= static_cast<double>(n);
    if (sum < best_) {
      best_ = sum;
      best_pick_.assign(pick.begin(), pick.end());
      found_ = true;
    }
  }

  std::span<const Vec2> x_;
  const PlacementProblem& p_;
  Grid g_;
  uint64_t all_ = 0;
  std::vector<std::vector<size_t>> neighbours_;  // cells within r2 of each cell
  std::vector<size_t> best_pick_;
  bool found_ = false;
  double best_ = 0;
  int64_t examined_ = 0;
};

RelayPlacement Start(std::span<const Vec2> ground, const PlacementProblem& p) {
  ValidateInput(ground, p);
  RelayPlacement r;
  r.clusters = GroundClusters(ground, p.r_ground, r.cluster);
  return r;
}

}  // namespace

int GroundClusters(std::span<const Vec2> ground, double r_ground, std::vector<int>& cluster) {
  const size_t n = ground.size();
  std::vector<size_t> parent(n);
  std::iota(parent.begin(), parent.end(), size_t{0});
  auto find = [&](size_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  if (r_ground > 0) {
    const double lim = (r_ground + kSlack) * (r_ground + kSlack);
    for (size_t i = 0; i < n; ++i) {
      for (size_t j = i + 1; j < n; ++j) {
        if (DistanceSquared(ground[i], ground[j]) <= lim) {
          const size_t a = find(i), b = find(j);
          parent[std::max(a, b)] = std::min(a, b);
        }
      }
    }
  }
  cluster.assign(n, -1);
  std::vector<int> label(n, -1);
  int count = 0;
  for (size_t i = 0; i < n; ++i) {
    const size_t root = find(i);
    if (label[root] < 0) label[root] = count++;
    cluster[i] = label[root];
  }
  return count;
}

PlacementCheck CheckPlacement(std::span<const Vec2> ground, std::span<const int> cluster,
                              int clusters, std::span<const Vec2> avs, const PlacementProblem& p) {
  PlacementCheck out;
  if (avs.empty()) {
    // No relay: fine only if the ground graph is connected already.
    out.connected = true;
    out.coverage = clusters <= 1;
    out.uncovered_clusters = clusters <= 1 ? 0 : clusters;
    return out;
  }
  std::vector<bool> covered(clusters, false);
  const double lim = (p.r1 + kSlack) * (p.r1 + kSlack);
  for (size_t i = 0; i < ground.size(); ++i) {
    for (Vec2 y : avs) {
      if (DistanceSquared(ground[i], y) <= lim) {
        covered[cluster[i]] = true;
        break;
      }
    }
  }
  out.uncovered_clusters = static_cast<int>(std::count(covered.begin(), covered.end(), false));
  out.coverage = out.uncovered_clusters == 0;
  out.connected = AvsConnected(avs, p.r2);
  return out;
}

double PlacementDistortion(std::span<const Vec2> ground, std::span<const Vec2> avs) {
  if (avs.empty()) return std::numeric_limits<double>::infinity();
  double sum = 0;
  for (Vec2 x : ground) {
    double m = std::numeric_limits<double>::infinity();
    for (Vec2 y : avs) m = std::min(m, DistanceSquared(x, y));
    sum += m;
  }
  return sum / static_cast<double>(ground.size());
}

RelayPlacement PlaceRelays(std::span<const Vec2> ground, const PlacementProblem& problem,
                           const AnnealingConfig& config) {
  ValidateAnnealing(config);
  RelayPlacement r = Start(ground, problem);
  if (problem.min_avs == 0 && r.clusters <= 1) {
    Finish(ground, problem, r);
    return r;
  }
  Annealer annealer(ground, r.cluster, r.clusters, problem, config);
  for (int k = std::max(problem.min_avs, 1); k <= problem.max_avs; ++k) {
    r.avs = annealer.Run(k, r.iterations, r.temperatures, r.splits);
    Finish(ground, problem, r);
    if (r.constraints_hold) break;
  }
  return r;
}

RelayPlacement PlaceRelaysKMeans(std::span<const Vec2> ground, const PlacementProblem& problem,
                                 const KMeansConfig& config) {
  Require(config.restarts >= 1, "k-means restarts must be >= 1");
  Require(config.max_iterations >= 1, "k-means max_iterations must be >= 1");
  RelayPlacement r = Start(ground, problem);
  if (problem.min_avs == 0 && r.clusters <= 1) {
    Finish(ground, problem, r);
    return r;
  }
  const size_t n = ground.size();
  const int kmax = std::min<int>(problem.max_avs, static_cast<int>(n));
  for (int k = std::max(problem.min_avs, 1); k <= kmax; ++k) {
    std::vector<Vec2> best;
    double best_d = std::numeric_limits<double>::infinity();
    for (int restart = 0; restart < config.restarts; ++restart) {
      RandomStream rng(config.seed, static_cast<uint64_t>(k), "kmeans",
                       static_cast<uint64_t>(restart));
      // k-means++ seeding (Arthur and Vassilvitskii, SODA 2007).
      std::vector<Vec2> c{ground[static_cast<size_t>(rng.Integer(0, static_cast<int64_t>(n) - 1))]};
      std::vector<double> d2(n);
      while (static_cast<int>(c.size()) < k) {
        double total = 0;
        for (size_t i = 0; i < n; ++i) {
          d2[i] = std::numeric_limits<double>::infinity();
          for (Vec2 y : c) d2[i] = std::min(d2[i], DistanceSquared(ground[i], y));
          total += d2[i];
        }
        size_t pick = 0;
        if (total > 0) {
          double u = rng.Uniform() * total;
          for (pick = 0; pick + 1 < n && u >= d2[pick]; ++pick) u -= d2[pick];
        }
        c.push_back(ground[pick]);
      }
      // Lloyd.
      std::vector<int> assign(n, -1);
      for (int it = 0; it < config.max_iterations; ++it) {
        ++r.iterations;
        const std::vector<int> next = NearestAv(ground, c);
        if (next == assign) break;
        assign = next;
        std::vector<Vec2> sum(c.size());
        std::vector<int> count(c.size(), 0);
        for (size_t i = 0; i < n; ++i) {
          sum[assign[i]] += ground[i];
          ++count[assign[i]];
        }
        for (size_t j = 0; j < c.size(); ++j) {
          if (count[j] > 0) c[j] = sum[j] / count[j];
        }
      }
      const double d = PlacementDistortion(ground, c);
      if (d < best_d) {
        best_d = d;
        best = c;
      }
    }
    r.avs = best;
    Finish(ground, problem, r);
    if (r.constraints_hold) break;
  }
  return r;
}

RelayPlacement PlaceRelaysExhaustive(std::span<const Vec2> ground, const PlacementProblem& problem,
                                     const ExhaustiveConfig& config) {
  Require(std::isfinite(config.grid_step) && config.grid_step > 0,
          "exhaustive grid_step must be finite and > 0");
  Require(config.max_avs >= 1 && config.max_avs <= 3, "exhaustive max_avs must be in [1, 3]");
  RelayPlacement r = Start(ground, problem);
  Require(r.clusters <= 64, "exhaustive search handles at most 64 clusters");
  if (problem.min_avs == 0 && r.clusters <= 1) {
    Finish(ground, problem, r);
    return r;
  }
  Exhaustive search(ground, r.cluster, r.clusters, problem, config.grid_step);
  const int kmax = std::min(problem.max_avs, config.max_avs);
  for (int k = std::max(problem.min_avs, 1); k <= kmax; ++k) {
    double distortion = 0;
    if (search.Search(k, r.avs, distortion, r.iterations)) break;
    r.avs.clear();
  }
  Finish(ground, problem, r);
  if (r.avs.empty()) r.constraints_hold = false;
  return r;
}

double MatchedDistance(std::span<const Vec2> a, std::span<const Vec2> b) {
  Require(a.size() == b.size(), "MatchedDistance needs equally many positions");
  Require(a.size() <= 8, "MatchedDistance matches at most 8 positions");
  std::vector<size_t> perm(b.size());
  std::iota(perm.begin(), perm.end(), size_t{0});
  double best = std::numeric_limits<double>::infinity();
  if (a.empty()) return 0;
  do {
    double worst = 0;
    for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, Distance(a[i], b[perm[i]]));
    best = std::min(best, worst);
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

}  // namespace swarmnet
