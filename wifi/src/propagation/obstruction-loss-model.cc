#include "swarmnet/wifi/propagation/obstruction-loss-model.h"

namespace swarmnet {

double ObstructionLossModel::LossDb(const LinkEnds& link, double frequency_hz) const {
  // Obstacles are lower than the flight altitude: a link with an airborne end
  // is line of sight (docs/models/aerial-relays.md).
  if (link.Airborne()) return 0;
  return obstruction_->LossDb(link.tx, link.rx, WavelengthM(frequency_hz));
}

double ObstructionLossModel::LossBoundDb(const LinkEnds& link, double frequency_hz,
                                         double enough_db, bool* exact) const {
  *exact = true;
  if (link.Airborne()) return 0;
  return obstruction_->LossBoundDb(link.tx, link.rx, WavelengthM(frequency_hz), enough_db, exact);
}

}  // namespace swarmnet
