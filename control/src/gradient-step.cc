#include "swarmnet/control/gradient-step.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace swarmnet {

Vec2 ClippedGradientStep(Vec2 p, Vec2 grad, double gain, double max_step) {
  Vec2 d = -gain * grad;
  const double len = Norm(d);
  if (len > max_step) d = d * (max_step / len);
  return p + d;
}

Vec2 ProximalStep(Vec2 p, const PotentialField& field, const FieldInput& in, double gain,
                  double max_step, int iterations, double tolerance, int backtracking_iterations) {
  const double inv2a = 0.5 / gain;
  auto phi = [&](Vec2 q) { return field.Value(q, in) + inv2a * Dot(q - p, q - p); };
  // Projection on the reachable disc around p.
  auto project = [&](Vec2 q) {
    const Vec2 d = q - p;
    const double len = Norm(d);
    return len > max_step ? p + d * (max_step / len) : q;
  };
  Vec2 q = p;
  double phi_q = field.Value(p, in);
  double b = gain;  // first iterate: p - gain grad J(p), clipped
  for (int k = 0; k < iterations; ++k) {
    const Vec2 g = field.Gradient(q, in) + (q - p) * (2 * inv2a);
    bool found = false;
    Vec2 c = q;
    double phi_c = phi_q;
    for (int i = 0; i <= backtracking_iterations; ++i, b *= 0.5) {
      c = project(q - b * g);
      const Vec2 dq = c - q;
      phi_c = phi(c);
      if (phi_c <= phi_q + Dot(g, dq) + Dot(dq, dq) / (2 * b)) {
        found = true;
        break;
      }
    }
    if (!found) break;
    const double moved = Distance(c, q);
    if (phi_c > phi_q) break;  // rounding only: never let Phi rise
    q = c;
    phi_q = phi_c;
    if (moved < tolerance) break;
    b = std::min(2 * b, gain);  // let the step grow back after a cut
  }
  return q;
}

namespace {

bool Admissible(Vec2 from, Vec2 q, const Rect& area, std::span<const Obstacle* const> obstacles,
                double min_clearance) {
  if (!area.Contains(q)) return false;
  const Segment s{from, q};
  for (const Obstacle* o : obstacles) {
    const double need = std::min(min_clearance, o->Distance(from));
    if (o->Distance(q) < need) return false;
    if (o->Intersects(s)) return false;
  }
  return true;
}

}  // namespace

GuardedMoveResult GuardedMove(Vec2 from, Vec2 to, const Rect& area,
                              std::span<const Obstacle* const> obstacles, double min_clearance,
                              int bisection_iterations) {
  if (Admissible(from, to, area, obstacles, min_clearance)) return {to, false};
  const Vec2 d = to - from;
  double lo = 0;  // admissible (precondition on `from`)
  double hi = 1;  // not admissible
  for (int i = 0; i < bisection_iterations; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (Admissible(from, from + mid * d, area, obstacles, min_clearance)) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return {from + lo * d, true};
}

GradientStepper::GradientStepper(StepConfig step, EscapeConfig escape)
    : step_(step), escape_(escape) {
  if (!(step.gain > 0) || !(step.max_speed > 0) || step.slot <= Time{} ||
      !(step.min_clearance >= 0) || step.bisection_iterations < 1 ||
      !(step.armijo_c > 0 && step.armijo_c < 1) || step.backtracking_iterations < 0 ||
      step.proximal_iterations < 1 || !(step.proximal_tolerance > 0) ||
      !ParseEnum<StepMethod>(EnumToString(step.method))) {
    throw std::invalid_argument(
        "StepConfig: need gain > 0, max_speed > 0, slot > 0, min_clearance >= 0, "
        "bisection_iterations >= 1, 0 < armijo_c < 1, backtracking_iterations >= 0, "
        "proximal_iterations >= 1, proximal_tolerance > 0, method gradient or proximal");
  }
  if (escape.enabled &&
      (escape.window_slots < 1 || !(escape.min_progress > 0) || !(escape.goal_tolerance >= 0) ||
       escape.escape_slots < 1 || !(escape.t0 > 0) || escape.proposals < 1)) {
    throw std::invalid_argument(
        "EscapeConfig: need window_slots >= 1, min_progress > 0, goal_tolerance >= 0, "
        "escape_slots >= 1, t0 > 0, proposals >= 1");
  }
}

void GradientStepper::Reset() {
  history_.clear();
  escape_left_ = 0;
  anneal_k_ = 0;
}

double GradientStepper::Temperature(int k) const {
  return escape_.t0 / std::log(static_cast<double>(k) + 1);
}

bool GradientStepper::Stuck(Vec2 p, const FieldInput& in) const {
  if (!in.target || in.target->Distance(p) <= escape_.goal_tolerance) return false;
  if (static_cast<int>(history_.size()) < escape_.window_slots + 1) return false;
  return Distance(history_.front(), history_.back()) < escape_.min_progress;
}

StepOutcome GradientStepper::Step(Vec2 p, const PotentialField& field, const FieldInput& in,
                                  const Rect& area, RandomStream& rng) {
  if (escape_.enabled) {
    history_.push_back(p);
    while (static_cast<int>(history_.size()) > escape_.window_slots + 1) history_.pop_front();
    if (escape_left_ == 0 && Stuck(p, in)) {
      escape_left_ = escape_.escape_slots;
      anneal_k_ = 0;
    }
    if (escape_left_ > 0) {
      --escape_left_;
      // A fresh window after the episode, so the detector judges the
      // gradient flow from where the annealing left the vehicle.
      if (escape_left_ == 0) history_.clear();
      return AnnealingStep(p, field, in, area, rng);
    }
  }
  const Vec2 grad = field.Gradient(p, in);
  const Vec2 explicit_proposal = ClippedGradientStep(p, grad, step_.gain, step_.MaxStep());
  if (step_.method == StepMethod::kProximal) {
    const Vec2 proposal =
        ProximalStep(p, field, in, step_.gain, step_.MaxStep(), step_.proximal_iterations,
                     step_.proximal_tolerance, step_.backtracking_iterations);
    const GuardedMoveResult g = GuardedMove(p, proposal, area, in.obstacles, step_.min_clearance,
                                            step_.bisection_iterations);
    // Accepted only if the guarded point still lowers J (the proximal
    // minimiser does by construction; a guard cut, e.g. before a thin wall
    // an iterate jumped over, may not). Otherwise the explicit step below
    // with its Armijo test, so J never rises on a gradient slot either way.
    if (g.position != p && field.Value(g.position, in) < field.Value(p, in)) {
      return {
          .position = g.position, .shortened = g.shortened, .escaping = false, .accepted = false};
    }
  }
  const Vec2& proposal = explicit_proposal;
  const GuardedMoveResult g =
      GuardedMove(p, proposal, area, in.obstacles, step_.min_clearance, step_.bisection_iterations);
  // Armijo backtracking along the guarded move d: every point of [p, p + d]
  // is as safe as its end (a sub-segment of a segment that meets no
  // obstacle meets none), so shortening never undoes the guard.
  const Vec2 d = g.position - p;
  const double slope = Dot(grad, d);  // < 0: d is along -grad J
  const double j0 = field.Value(p, in);
  double t = 1;
  for (int i = 0; i <= step_.backtracking_iterations; ++i, t *= 0.5) {
    const Vec2 c = p + t * d;
    if (field.Value(c, in) <= j0 + step_.armijo_c * t * slope) {
      return {
          .position = c, .shortened = g.shortened || i > 0, .escaping = false, .accepted = false};
    }
  }
  return {.position = p, .shortened = true, .escaping = false, .accepted = false};
}

StepOutcome GradientStepper::AnnealingStep(Vec2 p, const PotentialField& field,
                                           const FieldInput& in, const Rect& area,
                                           RandomStream& rng) {
  ++anneal_k_;
  const double temperature = Temperature(anneal_k_);
  const double j0 = field.Value(p, in);
  const double radius = step_.MaxStep();
  for (int i = 0; i < escape_.proposals; ++i) {
    // Uniform in the reachable disc: r = R sqrt(U) (area-preserving).
    const double r = radius * std::sqrt(rng.Uniform());
    const double theta = rng.Uniform(0, 2 * std::numbers::pi);
    const Vec2 candidate = p + Vec2{r * std::cos(theta), r * std::sin(theta)};
    const GuardedMoveResult g = GuardedMove(p, candidate, area, in.obstacles, step_.min_clearance,
                                            step_.bisection_iterations);
    const double dj = field.Value(g.position, in) - j0;
    // Metropolis: downhill always, uphill with probability exp(-dJ / T).
    if (dj <= 0 || rng.Uniform() < std::exp(-dj / temperature)) {
      return {.position = g.position, .shortened = g.shortened, .escaping = true, .accepted = true};
    }
  }
  return {.position = p, .shortened = false, .escaping = true, .accepted = false};
}

}  // namespace swarmnet
