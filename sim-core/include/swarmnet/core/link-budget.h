// A question about the physical layer asked without knowing which one it is:
// would a frame sent now from one device be decoded at another, on the
// channel as it is, with nothing else on the air? The ideal knowledge
// exchange (the paper's separate control channel) and link-graph analyses
// ask it; the wifi module answers it (WifiLinkBudget) from the same
// propagation chain and error model the PHY uses.
#pragma once

#include <cstdint>

namespace swarmnet {

class NetDevice;

class LinkBudget {
 public:
  virtual ~LinkBudget() = default;
  // Probability that a frame of `frame_bytes` (the whole MPDU, FCS included)
  // sent now by `from` is received by `to` without interference; 0 when the
  // received power is below `to`'s sensitivity.
  virtual double FrameSuccessRate(const NetDevice& from, const NetDevice& to,
                                  uint32_t frame_bytes) const = 0;
};

}  // namespace swarmnet
