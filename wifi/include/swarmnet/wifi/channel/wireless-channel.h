// The shared radio medium: delivers each transmission, after the
// propagation delay, to every attached PHY whose received power is above a
// floor (well below the noise floor by default, so weak signals still count
// as interference).
//
// Cost per transmission grows with the number of receivers in range, not
// with all nodes: candidates come from a uniform grid over positions (cell =
// the maximum range at which the floor can still be reached), and the loss of
// each link is cached until either end moves (when every loss term is
// cacheable). Moving nodes are re-binned lazily: the grid is refreshed when
// the time since the last refresh lets the fastest node drift more than a
// margin, and queries are widened by that drift.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

#include "swarmnet/core/channel.h"
#include "swarmnet/core/counter-fields.h"
#include "swarmnet/core/fault/fault-injector.h"
#include "swarmnet/core/geometry/spatial-grid.h"
#include "swarmnet/core/mobility-model.h"
#include "swarmnet/core/simulation.h"
#include "swarmnet/core/traced-callback.h"
#include "swarmnet/wifi/detail/link-loss-cache.h"
#include "swarmnet/wifi/phy/wifi-phy.h"
#include "swarmnet/wifi/phy/wifi-ppdu.h"
#include "swarmnet/wifi/propagation/propagation-delay.h"
#include "swarmnet/wifi/propagation/propagation-loss.h"

namespace swarmnet {

struct WirelessChannelConfig {
  // Signals weaker than this are not delivered at all (not even as
  // interference). The default is ~26 dB below an 802.11b noise floor
  // (-93.5 dBm with NF 7 dB): even 100 such signals add under 1 dB of noise.
  double delivery_floor_dbm = -120;
  // 0: derive the maximum range from the loss chain's distance lower bound,
  // the strongest transmitter's EIRP, the best receive gain and the floor.
  double max_range_m = 0;
  // Moving nodes: how far (m) the fastest node may drift before the grid is
  // refreshed; queries are widened by the drift so no receiver is missed.
  double refresh_drift_m = 10;
  // An approximation, off (0) by default: > 0 keeps a link's obstruction
  // loss (the chain's ReusableNearby() terms) while both of its ends stay
  // within this distance (m) of where it was computed; the distance law and
  // the other terms are evaluated at every packet as always. It trades an
  // error in the obstruction loss (measured in docs/models/propagation.md,
  // "Reusing the obstruction loss") for not redoing the Fresnel-zone
  // construction on every packet of a moving swarm.
  double obstruction_reuse_m = 0;
};

class WirelessChannel : public Channel, public SimObject {
 public:
  WirelessChannel(Simulation& sim, std::unique_ptr<PropagationLossChain> loss,
                  ConstantSpeedPropagationDelay delay = ConstantSpeedPropagationDelay(),
                  WirelessChannelConfig config = {});

  // Attaches a PHY located by `mobility` (both must outlive the channel).
  void Attach(WifiPhy& phy, MobilityModel& mobility, double antenna_height_m = 1.5);
  // Makes an attached PHY airborne at `altitude_m` (> 0; 0 returns it to the
  // ground): its links use the 3D distance and have no obstruction loss
  // (LinkEnds::Airborne). Cached losses of its links are dropped.
  void SetAltitude(const WifiPhy& phy, double altitude_m);
  double Altitude(const WifiPhy& phy) const { return ends_.at(IndexOf(phy)).altitude_m; }

  // Channel interface (device-level access is through the wifi devices).
  size_t DeviceCount() const override { return ends_.size(); }
  NetDevice& GetDevice(size_t i) const override;
  void SetNetDevice(size_t i, NetDevice* dev) { ends_.at(i).device = dev; }

  // Called by WifiPhy::Send.
  PpduRef NewPpdu() { return pool_.Acquire(); }
  void Transmit(WifiPhy& sender, const PpduRef& ppdu);

  // Received power (dBm) at `rx` of a transmission by `tx` at tx_power_dbm now.
  double RxPowerDbm(const WifiPhy& tx, const WifiPhy& rx, double tx_power_dbm);
  const PropagationLossChain& Loss() const { return *loss_; }
  double MaxRangeM() const { return max_range_m_; }

  // The loss of the link tx -> rx now, split for reports: the first term of
  // the chain (the path-loss law), the Fresnel obstruction terms, and the
  // total (shadowing included). Computed afresh: no cache entry, no counter
  // and no other state changes, so an observer asking it (the connectivity
  // monitor) leaves every run's results as they were.
  struct LinkTerms {
    double path_loss_db = 0, obstruction_db = 0, total_loss_db = 0;
  };
  LinkTerms InspectLink(const WifiPhy& tx, const WifiPhy& rx) const;
  // The largest distance at which the chain's loss lower bound is still
  // below `max_loss_db` (for any attached antenna height): no link longer
  // than this can have a loss under it.
  double RangeForLossM(double max_loss_db) const;

  // Link faults (drop, corrupt, blackout per transmitter/receiver pair):
  // every delivery is judged by `faults` when the transmission starts
  // (docs/models/fault-injection.md). Null (the default): none. The
  // injector must outlive the channel's transmissions.
  void SetFaultInjector(FaultInjector* faults) { faults_ = faults; }
  FaultInjector* Faults() const { return faults_; }

  // Trace: (sender node, receiver node, rx power dBm) for each delivery.
  TracedCallback<uint32_t, uint32_t, double> delivery;

  struct Counters {
    uint64_t transmissions = 0, deliveries = 0, candidates = 0, below_floor = 0;
    uint64_t loss_cache_hits = 0, loss_cache_misses = 0, grid_refreshes = 0;
    uint64_t loss_cache_flushes = 0;  // cached losses dropped: the obstacles changed

    static constexpr std::array<CounterField<Counters>, 8> kFields{{
        {"transmissions", &Counters::transmissions},
        {"deliveries", &Counters::deliveries},
        {"candidates", &Counters::candidates},
        {"below_floor", &Counters::below_floor},
        {"loss_cache_hits", &Counters::loss_cache_hits},
        {"loss_cache_misses", &Counters::loss_cache_misses},
        {"grid_refreshes", &Counters::grid_refreshes},
        {"loss_cache_flushes", &Counters::loss_cache_flushes},
    }};
  };
  const Counters& GetCounters() const { return counters_; }

 private:
  struct End {
    WifiPhy* phy;
    MobilityModel* mobility;
    double height_m;
    NetDevice* device = nullptr;
    Vec2 binned;              // position the grid holds
    bool stationary = false;  // MaxSpeed() == 0: `binned` is the current position
    double altitude_m = 0;    // platform altitude; 0: on the ground
    // Copies of the PHY's (fixed) node id and receive gain: the delivery loop
    // reads them for every candidate without touching the PHY object.
    uint32_t node_id = 0;
    double rx_gain_db = 0;
  };
  size_t IndexOf(const WifiPhy& phy) const;
  LinkEnds Link(size_t tx, size_t rx, Vec2 ptx, Vec2 prx) const;
  // The link's loss, exact (*exact = true) or, when `enough_db` is finite
  // and the chain found it cheaper, a lower bound of it that should reach
  // enough_db (*exact = false; PropagationLossModel::LossBoundDb). Counts
  // one cache hit or miss.
  double LinkLossDb(size_t tx, size_t rx, Vec2 ptx, Vec2 prx, double enough_db, bool* exact);
  // The exact loss of a link LinkLossDb has just bounded (no counter).
  double ExactLinkLossDb(size_t tx, size_t rx, Vec2 ptx, Vec2 prx);
  void RecomputeMaxRange(double eirp_dbm, bool force);
  void RefreshGridIfStale(Time now);
  // Empties the loss cache if the chain's state (the obstacles) changed
  // since the cached losses were computed.
  void DropStaleLosses();

  Simulation& sim_;
  std::unique_ptr<PropagationLossChain> loss_;
  ConstantSpeedPropagationDelay delay_;
  WirelessChannelConfig config_;
  bool cacheable_;
  bool reusing_;               // obstruction_reuse_m > 0 and the chain has reusable terms
  uint64_t loss_version_ = 0;  // loss_->StateVersion() the cached losses belong to
  double frequency_hz_ = 0;

  std::vector<End> ends_;
  std::unordered_map<const WifiPhy*, size_t> index_;
  SpatialGrid grid_{100.0};
  double max_range_m_ = 0;
  double max_eirp_dbm_ = -1e9;
  double max_rx_gain_db_ = -1e9;
  double max_height_m_ = 0;
  double max_speed_ = 0;
  Time grid_time_;

  FaultInjector* faults_ = nullptr;
  LinkLossCache loss_cache_;
  // One transmission's receivers within range, gathered before their losses
  // are looked up (so the lookups can be prefetched); reused, not reallocated.
  struct InRange {
    uint32_t index;
    Vec2 p;
  };
  std::vector<InRange> in_range_;
  PpduPool pool_;
  uint64_t next_ppdu_id_ = 0;
  Counters counters_;
};

static_assert(CountersCovered<WirelessChannel::Counters>(),
              "WirelessChannel::Counters::kFields misses a member");

}  // namespace swarmnet
