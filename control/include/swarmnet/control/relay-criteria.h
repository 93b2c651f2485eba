// What a ground vehicle can judge about its links from what it knows
// (issue #15, event-triggered relay requests; docs/models/aerial-relays.md,
// "Event-triggered requests"): the predicted link graph of its known
// neighbourhood and the predicted SNR margin of one link. Pure functions of
// positions, the obstacles the vehicle knows and a LinkQualityPredictor (the
// communication-aware term's), so they are tested without a network; the
// swarm module's RelayService feeds them a vehicle's knowledge base.
//
// A predicted link a-b exists when the predicted SNR is at least
// `link_snr_db` both ways (the predictor may be asymmetric).
#pragma once

#include <span>

#include "swarmnet/control/graph-analysis.h"
#include "swarmnet/core/geometry/obstacle.h"
#include "swarmnet/core/geometry/vec2.h"
#include "swarmnet/core/link-quality-predictor.h"

namespace swarmnet {

// The lower of the two directions' predicted SNR [dB], minus `link_snr_db`:
// how far above (> 0) or below (< 0) the link threshold the link is predicted.
double PredictedLinkMarginDb(Vec2 a, Vec2 b, std::span<const Obstacle* const> known,
                             const LinkQualityPredictor& predictor, double link_snr_db);

// The predicted link graph of `positions` (vertex i is positions[i]), every
// edge of weight 1. O(n^2) predictions.
UndirectedGraph PredictedLinkGraph(std::span<const Vec2> positions,
                                   std::span<const Obstacle* const> known,
                                   const LinkQualityPredictor& predictor, double link_snr_db);

// The articulation criterion: `self` and the vehicles it knows (`known_
// vehicles`, their last known positions) form the predicted link graph; true
// when self is an articulation point of it (its loss would split the
// vehicles it knows into more components) or an end of a bridge (one
// predicted link whose loss cuts self, or what hangs on self, off). An
// isolated self (no predicted link to anyone it knows) is neither: there is
// no link left to lose, and the other criteria (loss, discovery, SNR margin)
// are the ones that see a vehicle already cut off.
bool IsCutOfKnownNeighbourhood(Vec2 self, std::span<const Vec2> known_vehicles,
                               std::span<const Obstacle* const> known,
                               const LinkQualityPredictor& predictor, double link_snr_db);

}  // namespace swarmnet
