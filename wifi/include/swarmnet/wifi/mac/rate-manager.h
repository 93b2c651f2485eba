// Rate control: which transmission mode the MAC uses for each data frame.
//
// One manager per device, with per-destination state: the MAC asks for the
// mode of the next data frame to a receiver and reports what happened to
// each attempt. Feedback only exists for individually addressed frames (group
// frames are not acknowledged), so the MAC should not ask about group
// addresses; it sends those at a basic rate. Models and parameters:
// docs/models/wifi-rate-control.md.
#pragma once

#include <array>

#include "swarmnet/core/enum-names.h"
#include "swarmnet/core/mac48-address.h"
#include "swarmnet/wifi/phy/wifi-mode.h"

namespace swarmnet {

// The rate managers WifiHelper can install; their names are also what
// RateManager::Name() returns.
enum class RateControl { kConstant, kArf, kAarf };

template <>
struct EnumNames<RateControl> {
  static constexpr std::array<EnumName<RateControl>, 3> kTable{{
      {RateControl::kConstant, "constant"},
      {RateControl::kArf, "arf"},
      {RateControl::kAarf, "aarf"},
  }};
};

class RateManager {
 public:
  virtual ~RateManager() = default;
  // Mode for the next data frame (first transmission or retry) to `dest`.
  virtual const WifiMode& DataMode(Mac48Address dest) = 0;
  // An ACK came back for a data frame to `dest`.
  virtual void ReportDataOk(Mac48Address /*dest*/, double /*ack_snr_db*/) {}
  // One attempt to `dest` got no ACK (the frame may still be retried).
  virtual void ReportDataFailed(Mac48Address /*dest*/) {}
  // The frame to `dest` was dropped after the retry limit. Called after the
  // ReportDataFailed of the last attempt.
  virtual void ReportFinalFailure(Mac48Address /*dest*/) {}
  virtual const char* Name() const = 0;
};

}  // namespace swarmnet
