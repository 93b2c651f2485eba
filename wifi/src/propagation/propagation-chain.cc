#include "swarmnet/wifi/propagation/propagation-chain.h"

#include "swarmnet/wifi/propagation/friis-loss.h"
#include "swarmnet/wifi/propagation/log-distance-loss.h"
#include "swarmnet/wifi/propagation/log-normal-shadowing.h"
#include "swarmnet/wifi/propagation/obstruction-loss-model.h"
#include "swarmnet/wifi/propagation/two-ray-ground-loss.h"

namespace swarmnet {

PropagationChain BuildPropagationChain(const PropagationChainConfig& config, uint64_t seed,
                                       uint64_t run) {
  PropagationChain out;
  out.loss = std::make_unique<PropagationLossChain>();
  PropagationLossChain& chain = *out.loss;
  switch (config.law) {
    case PathLossLaw::kLogDistance: {
      LogDistanceOptions o;
      o.exponent = config.log_distance_exponent;
      o.reference_loss_db = config.log_distance_reference_loss_db;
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
  if (config.shadowing_sigma_db > 0) {
    LogNormalShadowingOptions o;
    o.sigma_db = config.shadowing_sigma_db;
    chain.Emplace<LogNormalShadowing>(seed, run, o);
  }
  if (config.obstacles != nullptr) {
    out.obstruction =
        &chain.Emplace<ObstructionLossModel>(*config.obstacles, config.obstruction).Obstruction();
  }
  return out;
}

}  // namespace swarmnet
