#include "swarmnet/wifi/propagation/obstruction-loss-model.h"

namespace swarmnet {

double ObstructionLossModel::LossDb(const LinkEnds& link, double frequency_hz) const {
  // Obstacles are lower than the flight altitude: a link with an airborne end
  // is line of sight (docs/models/aerial-relays.md).
  if (link.Airborne()) return 0;
  return obstruction_->LossDb(link.tx, link.rx, WavelengthM(frequency_hz));
}

}  // namespace swarmnet
