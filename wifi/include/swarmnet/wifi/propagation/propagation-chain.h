// The loss chain of a link, built from a plain description: a distance law
// (log-distance, Friis or two-ray ground), then log-normal shadowing, then
// Fresnel-zone obstruction by the obstacles of the world. WifiChannelHelper
// builds its channel's chain with it, and `swarmnet link` builds the same
// chain to print it term by term, so the two cannot disagree.
//
//   PropagationChainConfig c;               // log-distance, n = 3, 46.6777 dB at 1 m
//   c.obstacles = &world;                   // adds the obstruction term
//   PropagationChain built = BuildPropagationChain(c, seed, run);
//   double loss = built.loss->LossDb(link, frequency_hz);
#pragma once

#include <array>
#include <cstdint>
#include <memory>

#include "swarmnet/core/enum-names.h"
#include "swarmnet/core/geometry/obstacle-set.h"
#include "swarmnet/wifi/propagation/fresnel-obstruction.h"
#include "swarmnet/wifi/propagation/propagation-loss.h"

namespace swarmnet {

// The distance law, the chain's first term.
enum class PathLossLaw { kLogDistance, kFriis, kTwoRayGround };

// In the order `swarmnet link --loss` has always listed them.
template <>
struct EnumNames<PathLossLaw> {
  static constexpr std::array<EnumName<PathLossLaw>, 3> kTable{{
      {PathLossLaw::kFriis, "friis"},
      {PathLossLaw::kLogDistance, "log-distance"},
      {PathLossLaw::kTwoRayGround, "two-ray"},
  }};
};

struct PropagationChainConfig {
  PathLossLaw law = PathLossLaw::kLogDistance;      // ns-3's default (n = 3, 46.6777 dB at 1 m)
  double log_distance_exponent = 3.0;               // log-distance only
  double log_distance_reference_loss_db = 46.6777;  // at 1 m; log-distance only
  double shadowing_sigma_db = 0;                    // > 0: add per-link log-normal shadowing
  const ObstacleSet* obstacles = nullptr;           // non-null: add Fresnel-zone obstruction loss
  ObstructionConfig obstruction;                    // knife edge, multi-edge method, dB/m inside
};

struct PropagationChain {
  // The terms, in this order: the distance law; shadowing if
  // shadowing_sigma_db > 0; obstruction if obstacles is set. Term(i).Name()
  // and LossDb(link, f, &per_term) give each term's share.
  std::unique_ptr<PropagationLossChain> loss;
  // The obstruction term's model (owned by `loss`), for the per-obstacle
  // EdgeReports; nullptr when there is no obstruction term.
  const FresnelObstructionLoss* obstruction = nullptr;
};

// Builds the chain `config` describes. `seed` and `run` are the simulation's:
// they key the shadowing draws (unused without shadowing). The obstacle set
// must outlive the chain. Throws std::invalid_argument for an out-of-range
// option (from the models' constructors).
PropagationChain BuildPropagationChain(const PropagationChainConfig& config, uint64_t seed,
                                       uint64_t run);

}  // namespace swarmnet
