// One control step of a vehicle: the discretised gradient flow of the paper's
// eq. (2), p* = p - alpha grad J(p), made safe for a kinematic vehicle.
//
//  1. Clip: the displacement is at most v_max * dt (the vehicle's speed
//     bound over one slot); the direction of -grad J is kept.
//     (StepMethod::kProximal replaces this proposal by the implicit step,
//     see StepMethod below; steps 2 and 3 apply to it as well.)
//  2. Guard: the straight move p -> p* must not enter or cross any obstacle
//     and must stay in the area. If it would, the move is shortened along the
//     same segment (bisection on the fraction travelled; see GuardedMove).
//  3. Sufficient decrease: the guarded move is halved until J drops by at
//     least c t grad J . d (Armijo backtracking; Nocedal & Wright, Numerical
//     Optimization, 2nd ed., 2006, Sec. 3.1, Algorithm 3.1). Near an obstacle
//     the Khatib term's curvature is unbounded, so no fixed alpha satisfies
//     alpha L < 2 there; without this rule a vehicle in front of an obstacle
//     flips between a point 1 m out and one at the clearance every slot.
//     With it J decreases on every gradient slot, so no cycle is possible.
//  4. Escape (optional): gradient descent stops at local minima of J (e.g. a
//     vehicle, an obstacle and the target on one line). After the paper's
//     reference [6] (Xi, Tan, Baras, "A hybrid scheme for distributed control
//     of autonomous swarms", ACC 2005: gradient descent switched to a
//     Gibbs-sampler / simulated-annealing step when stuck), a vehicle that has
//     moved less than epsilon in the last k slots while still away from the
//     target makes a few annealing slots: random candidates in its reachable
//     disc, accepted by the Metropolis rule at temperature T_k = T0 / ln(k+1).
//
// Stability (docs/models/controller.md): for the goal term alone, J = lg|p-c|^2
// has a Lipschitz gradient with L = 2 lg, and p <- p - alpha grad J contracts
// iff alpha L < 2, i.e. alpha lg < 1 (factor |1 - 2 alpha lg| per step).
// The default alpha = 0.25 with lg = 1 halves the remaining distance each
// unclipped step and leaves room for the extra curvature of the repulsive
// terms; far from the target the clip, not alpha, sets the speed.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <span>

#include "swarmnet/control/potential-field.h"
#include "swarmnet/core/enum-names.h"
#include "swarmnet/core/geometry/obstacle.h"
#include "swarmnet/core/geometry/rect.h"
#include "swarmnet/core/geometry/vec2.h"
#include "swarmnet/core/random.h"
#include "swarmnet/core/time.h"

namespace swarmnet {

// How a gradient slot picks its proposal p' (step 1 above); steps 2 and 3
// are the same for both.
//  - kGradient: the explicit step p' = p - alpha grad J(p), clipped (the
//    forward-Euler step of the gradient flow dp/dt = -alpha grad J).
//  - kProximal: the implicit (backward-Euler) step of the same flow,
//    p' = argmin over |q - p| <= v_max dt of J(q) + |q - p|^2 / (2 alpha),
//    found by projected gradient iterations started at p (the first iterate
//    is kGradient's proposal). Beside an obstacle the flow is stiff (the
//    Khatib term's curvature across the contour is far above 1/alpha) and
//    the explicit step overshoots the contour every slot: the zigzag of
//    issue #15. The implicit step is stable for any curvature of a convex
//    part of J, so it follows the contour; J itself is unchanged.
//    docs/models/contour-following.md has the reasoning and the numbers.
enum class StepMethod : uint8_t { kGradient, kProximal };
template <>
struct EnumNames<StepMethod> {
  static constexpr std::array<EnumName<StepMethod>, 2> kTable{
      {{StepMethod::kGradient, "gradient"}, {StepMethod::kProximal, "proximal"}}};
};

struct StepConfig {
  StepMethod method = StepMethod::kGradient;
  double gain = 0.25;      // alpha [m^2 per unit of J]: see the stability note above
  double max_speed = 1.0;  // v_max [m/s]
  Time slot = Seconds(1);  // dt: one control slot (the paper's snapshot)
  // The guard keeps at least this much from each obstacle boundary (or the
  // start point's own distance, if that is smaller) [m].
  double min_clearance = 0.01;
  int bisection_iterations = 40;     // guard precision: max_step / 2^40
  double armijo_c = 1e-4;            // sufficient-decrease constant (Nocedal & Wright's choice)
  int backtracking_iterations = 30;  // halvings before the vehicle stays put
  // kProximal: at most this many projected-gradient iterations per slot;
  // they stop earlier once an iteration moves less than proximal_tolerance [m].
  int proximal_iterations = 50;
  double proximal_tolerance = 1e-6;

  double MaxStep() const { return max_speed * slot.Seconds(); }
};

struct EscapeConfig {
  bool enabled = false;
  int window_slots = 5;       // k: the stuck test looks this many slots back
  double min_progress = 0.2;  // epsilon [m]: moved less than this over the window
  // No escape within this distance of the target [m]: vehicles that keep d0
  // from each other cannot all sit on a point target.
  double goal_tolerance = 1.0;
  int escape_slots = 5;  // annealing slots per stuck episode
  double t0 = 2.0;       // T0 [units of J]
  int proposals = 8;     // Metropolis proposals per annealing slot
};

// p - gain * grad, with the displacement clipped to max_step.
Vec2 ClippedGradientStep(Vec2 p, Vec2 grad, double gain, double max_step);

// kProximal's proposal: an approximate minimiser of
// Phi(q) = J(q) + |q - p|^2 / (2 gain) over the disc |q - p| <= max_step,
// by projected gradient descent from q = p with backtracking (the step b is
// halved until Phi(q+) <= Phi(q) + grad Phi . (q+ - q) + |q+ - q|^2 / (2 b),
// the standard sufficient-decrease test of the projected gradient method).
// Phi never increases, so J(result) <= J(p) - |result - p|^2 / (2 gain).
// Obstacles are not checked here: the caller guards the result.
Vec2 ProximalStep(Vec2 p, const PotentialField& field, const FieldInput& in, double gain,
                  double max_step, int iterations, double tolerance,
                  int backtracking_iterations = 30);

struct GuardedMoveResult {
  Vec2 position;
  bool shortened = false;
};

// The farthest point q = from + t (to - from), t in [0, 1], found by
// bisection, such that the closed segment [from, q] meets no obstacle
// (Obstacle::Intersects), q is at least min(min_clearance, d_o(from)) from
// every obstacle o, and q is inside the area. `from` must be inside the area
// and outside every obstacle; then t = 0 always qualifies, so the result is
// never worse than standing still. Moving away from a close obstacle is never
// blocked by the clearance rule. The area is convex, so its constraint is
// exactly monotone in t; for obstacles the bisection keeps a qualifying t
// (lo) at every iteration, so the result is always safe even where the
// admissible set of t is not an interval.
GuardedMoveResult GuardedMove(Vec2 from, Vec2 to, const Rect& area,
                              std::span<const Obstacle* const> obstacles, double min_clearance,
                              int bisection_iterations = 40);

struct StepOutcome {
  Vec2 position;           // p*, where the vehicle is to be at the end of the slot
  bool shortened = false;  // the guard or the backtracking cut the move
  bool escaping = false;   // an annealing slot, not a gradient step
  bool accepted = false;   // escaping: a Metropolis proposal was accepted
};

// Per-vehicle stepping state (the stuck detector's history and the annealing
// counter); one instance per vehicle.
class GradientStepper {
 public:
  explicit GradientStepper(StepConfig step = {}, EscapeConfig escape = {});

  // One slot from p. The guard uses in.obstacles (what the vehicle knows):
  // with R_d > v_max dt every obstacle a step could reach is sensed.
  // Randomness (escape only) comes from rng.
  StepOutcome Step(Vec2 p, const PotentialField& field, const FieldInput& in, const Rect& area,
                   RandomStream& rng);

  // Forget the history (e.g. after the target changed).
  void Reset();

  // Temperature of the k-th annealing slot (k >= 1): T0 / ln(k + 1).
  double Temperature(int k) const;

  const StepConfig& GetStepConfig() const { return step_; }
  const EscapeConfig& GetEscapeConfig() const { return escape_; }
  bool Escaping() const { return escape_left_ > 0; }

 private:
  bool Stuck(Vec2 p, const FieldInput& in) const;
  StepOutcome AnnealingStep(Vec2 p, const PotentialField& field, const FieldInput& in,
                            const Rect& area, RandomStream& rng);

  StepConfig step_;
  EscapeConfig escape_;
  std::deque<Vec2> history_;  // positions at the start of the last window_slots + 1 slots
  int escape_left_ = 0;
  int anneal_k_ = 0;
};

}  // namespace swarmnet
