// Auto Rate Fallback: A. Kamerman, L. Monteban, "WaveLAN-II: A
// High-Performance Wireless LAN for the Unlicensed Band", Bell Labs Technical
// Journal 2(3), 1997.
//
// Per destination, on the standard's rate ladder (slowest first):
//  - up one rate after `success_threshold` consecutive ACKed frames, or after
//    `timer_threshold` attempts at this rate when that attempt is ACKed
//    (ns-3 ArfWifiManager defaults: 10 and 15);
//  - the first attempt after going up is a probe: if it fails, down at once;
//  - otherwise down one rate after 2 consecutive failed attempts.
// Every attempt counts, retries included (each one has its own backoff).
// Deterministic: no randomness, state only from the reports.
#pragma once

#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

#include "swarmnet/wifi/mac/rate-manager.h"

namespace swarmnet {

struct ArfParams {
  uint32_t success_threshold = 10;
  uint32_t timer_threshold = 15;
};

class ArfRateManager : public RateManager {
 public:
  // Every mode of `standard` (ModesFor), ordered by data rate.
  explicit ArfRateManager(WifiStandard standard, ArfParams params = {});
  // A chosen rate set; the modes must outlive the manager (those of ModesFor
  // do). Ordered by data rate here. Throws std::invalid_argument when empty.
  explicit ArfRateManager(std::span<const WifiMode> modes, ArfParams params = {});

  const WifiMode& DataMode(Mac48Address dest) override;
  void ReportDataOk(Mac48Address dest, double ack_snr_db) override;
  void ReportDataFailed(Mac48Address dest) override;
  const char* Name() const override { return EnumToString(RateControl::kArf).data(); }

  // The ladder, slowest first.
  std::span<const WifiMode* const> Ladder() const { return ladder_; }

 protected:
  struct Station {
    size_t rate = 0;       // index into the ladder; every destination starts at the lowest
    uint32_t success = 0;  // consecutive ACKed attempts
    uint32_t failed = 0;   // consecutive failed attempts
    uint32_t timer = 0;    // attempts since the last rate change (or failure pair)
    bool probing = false;  // the last change was an increase and nothing came back since
    uint32_t success_threshold = 0;
    uint32_t timer_threshold = 0;
  };

  // Hooks for AARF, run just before the rate goes down.
  virtual void OnProbeFailed(Station& /*station*/) {}
  virtual void OnFallback(Station& /*station*/) {}

  const ArfParams& Params() const { return params_; }
  // The destination's state, created at the lowest rate on first use.
  Station& StationFor(Mac48Address dest);

 private:
  ArfParams params_;
  std::vector<const WifiMode*> ladder_;
  std::unordered_map<Mac48Address, Station> stations_;
};

}  // namespace swarmnet
