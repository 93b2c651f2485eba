#include "swarmnet/wifi/channel/wireless-channel.h"

#include <string_view>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "swarmnet/wifi/phy/noise.h"

namespace swarmnet {

WirelessChannel::WirelessChannel(Simulation& sim, std::unique_ptr<PropagationLossChain> loss,
                                 ConstantSpeedPropagationDelay delay, WirelessChannelConfig config)
    : sim_(sim),
      loss_(std::move(loss)),
      delay_(delay),
      config_(config),
      cacheable_(loss_ != nullptr && loss_->IsCacheable()),
      reusing_(cacheable_ && config_.obstruction_reuse_m > 0 && loss_->HasReusableTerms()) {
  if (loss_ == nullptr) throw std::invalid_argument("WirelessChannel: a loss chain is required");
  if (!(config_.obstruction_reuse_m >= 0) || !std::isfinite(config_.obstruction_reuse_m)) {
    throw std::invalid_argument(
        "WirelessChannelConfig: obstruction_reuse_m must be finite and >= 0 m (0 = off)");
  }
  loss_version_ = loss_->StateVersion();
  if (!(config_.refresh_drift_m > 0)) {
    throw std::invalid_argument("WirelessChannelConfig: refresh_drift_m must be > 0 m");
  }
  if (config_.max_range_m < 0) {
    throw std::invalid_argument("WirelessChannelConfig: max_range_m must be >= 0 (0 = derive)");
  }
}

void WirelessChannel::Attach(WifiPhy& phy, MobilityModel& mobility, double antenna_height_m) {
  if (index_.count(&phy) != 0) throw std::logic_error("WirelessChannel: PHY attached twice");
  if (frequency_hz_ == 0) {
    frequency_hz_ = phy.FrequencyHz();
  } else if (phy.FrequencyHz() != frequency_hz_) {
    throw std::invalid_argument("WirelessChannel: all PHYs on a channel must use one frequency");
  }
  const size_t i = ends_.size();
  const Vec2 p = mobility.Position(sim_.Now());
  ends_.push_back(End{&phy, &mobility, antenna_height_m, nullptr, p, mobility.MaxSpeed() == 0});
  ends_.back().node_id = phy.NodeId();
  ends_.back().rx_gain_db = phy.Config().rx_gain_db;
  index_[&phy] = i;
  phy.AttachChannel(this);
  max_speed_ = std::max(max_speed_, mobility.MaxSpeed());
  // A course change (teleport, new velocity) re-bins the node at once.
  mobility.course_change.Connect([this, i](const MobilityModel& m) {
    ends_[i].binned = m.Position(sim_.Now());
    ends_[i].stationary = m.MaxSpeed() == 0;
    grid_.Update(static_cast<uint32_t>(i), ends_[i].binned);
    max_speed_ = std::max(max_speed_, m.MaxSpeed());
  });
  max_rx_gain_db_ = std::max(max_rx_gain_db_, phy.Config().rx_gain_db);
  max_height_m_ = std::max(max_height_m_, antenna_height_m);
  RecomputeMaxRange(phy.Config().tx_power_dbm + phy.Config().tx_gain_db, /*force=*/true);
  grid_.Update(static_cast<uint32_t>(i), p);
}

void WirelessChannel::SetAltitude(const WifiPhy& phy, double altitude_m) {
  if (!(altitude_m >= 0) || !std::isfinite(altitude_m)) {
    throw std::invalid_argument("WirelessChannel::SetAltitude: altitude must be finite and >= 0 m");
  }
  ends_[IndexOf(phy)].altitude_m = altitude_m;
  // The cache keys a link by its two horizontal positions only.
  loss_cache_.Clear();
}

NetDevice& WirelessChannel::GetDevice(size_t i) const {
  NetDevice* d = ends_.at(i).device;
  if (d == nullptr) throw std::logic_error("WirelessChannel: PHY has no NetDevice");
  return *d;
}

size_t WirelessChannel::IndexOf(const WifiPhy& phy) const {
  auto it = index_.find(&phy);
  if (it == index_.end()) throw std::logic_error("WirelessChannel: PHY not attached");
  return it->second;
}

void WirelessChannel::RecomputeMaxRange(double eirp_dbm, bool force) {
  if (eirp_dbm <= max_eirp_dbm_ && !force) return;
  max_eirp_dbm_ = std::max(max_eirp_dbm_, eirp_dbm);
  double range = config_.max_range_m;
  if (range == 0) {
    // Largest distance at which the loss lower bound still lets the
    // strongest transmitter reach the floor at the best receiver.
    const double budget = max_eirp_dbm_ + max_rx_gain_db_ - config_.delivery_floor_dbm;
    double lo = 1.0, hi = 1.0;
    while (hi < 1e7 && loss_->MinLossDb(LinkBound{hi, frequency_hz_, max_height_m_}) < budget)
      hi *= 2;
    for (int it = 0; it < 60 && hi - lo > 0.01; ++it) {
      const double mid = 0.5 * (lo + hi);
      (loss_->MinLossDb(LinkBound{mid, frequency_hz_, max_height_m_}) < budget ? lo : hi) = mid;
    }
    range = hi;
  }
  if (range != max_range_m_) {
    max_range_m_ = range;
    grid_.SetCellSize(range);
  }
}

void WirelessChannel::RefreshGridIfStale(Time now) {
  if (max_speed_ <= 0) return;
  const double drift = max_speed_ * (now - grid_time_).Seconds();
  if (drift <= config_.refresh_drift_m) return;
  for (size_t i = 0; i < ends_.size(); ++i) {
    ends_[i].binned = ends_[i].mobility->Position(now);
    grid_.Update(static_cast<uint32_t>(i), ends_[i].binned);
  }
  grid_time_ = now;
  ++counters_.grid_refreshes;
}

void WirelessChannel::DropStaleLosses() {
  if (!cacheable_) return;
  const uint64_t v = loss_->StateVersion();
  if (v == loss_version_) return;
  loss_cache_.Clear();
  loss_version_ = v;
  ++counters_.loss_cache_flushes;
}

LinkEnds WirelessChannel::Link(size_t tx, size_t rx, Vec2 ptx, Vec2 prx) const {
  return LinkEnds{ptx,
                  prx,
                  ends_[tx].height_m,
                  ends_[rx].height_m,
                  ends_[tx].node_id,
                  ends_[rx].node_id,
                  ends_[tx].altitude_m,
                  ends_[rx].altitude_m};
}

double WirelessChannel::LinkLossDb(size_t tx, size_t rx, Vec2 ptx, Vec2 prx, double enough_db,
                                   bool* exact) {
  *exact = true;
  const LinkEnds link = Link(tx, rx, ptx, prx);
  if (!cacheable_) return loss_->LossDb(link, frequency_hz_);
  bool found = false;
  LinkLossCache::Entry& c =
      loss_cache_.Find(static_cast<uint32_t>(tx), static_cast<uint32_t>(rx), &found);
  const bool bounding = std::isfinite(enough_db);
  if (reusing_) {
    // The obstruction part is kept while both ends stay near where it was
    // computed; the distance law follows every step, so a hit costs the
    // distance law alone. A part that is only a bound (the link was below
    // the floor) decides only "below the floor" again; otherwise the link
    // is evaluated afresh, as on a miss.
    const double r2 = config_.obstruction_reuse_m * config_.obstruction_reuse_m;
    if (found && c.has_reusable && DistanceSquared(ptx, c.tx_at) <= r2 &&
        DistanceSquared(prx, c.rx_at) <= r2) {
      const double loss = loss_->LossDbReusing(link, frequency_hz_, c.value);
      if (!c.lower_bound) {
        ++counters_.loss_cache_hits;
        return loss;
      }
      if (bounding && loss >= enough_db) {
        ++counters_.loss_cache_hits;
        *exact = false;
        return loss;
      }
    }
    ++counters_.loss_cache_misses;
    c.tx_at = ptx;
    c.rx_at = prx;
    c.has_reusable = true;
    const double loss = bounding
                            ? loss_->LossBoundDb(link, frequency_hz_, enough_db, exact, &c.value)
                            : loss_->LossDb(link, frequency_hz_, &c.value);
    c.lower_bound = !*exact;
    return loss;
  }
  if (found && c.tx_at == ptx && c.rx_at == prx) {
    // A bounded entry is a hit too: the link is where it was when bounded.
    ++counters_.loss_cache_hits;
    if (!c.lower_bound) return c.value;
    if (std::isfinite(enough_db)) {
      *exact = false;
      return c.value;
    }
    c.value = loss_->LossDb(link, frequency_hz_);
    c.lower_bound = false;
    return c.value;
  }
  ++counters_.loss_cache_misses;
  c.tx_at = ptx;
  c.rx_at = prx;
  if (std::isfinite(enough_db)) {
    c.value = loss_->LossBoundDb(link, frequency_hz_, enough_db, exact);
  } else {
    c.value = loss_->LossDb(link, frequency_hz_);
  }
  c.lower_bound = !*exact;
  return c.value;
}

double WirelessChannel::ExactLinkLossDb(size_t tx, size_t rx, Vec2 ptx, Vec2 prx) {
  if (!cacheable_) return loss_->LossDb(Link(tx, rx, ptx, prx), frequency_hz_);
  bool found = false;
  LinkLossCache::Entry& c =
      loss_cache_.Find(static_cast<uint32_t>(tx), static_cast<uint32_t>(rx), &found);
  c.tx_at = ptx;
  c.rx_at = prx;
  c.lower_bound = false;
  if (reusing_) {
    c.has_reusable = true;
    return loss_->LossDb(Link(tx, rx, ptx, prx), frequency_hz_, &c.value);
  }
  c.value = loss_->LossDb(Link(tx, rx, ptx, prx), frequency_hz_);
  return c.value;
}

double WirelessChannel::RxPowerDbm(const WifiPhy& tx, const WifiPhy& rx, double tx_power_dbm) {
  const size_t t = IndexOf(tx), r = IndexOf(rx);
  const Time now = sim_.Now();
  DropStaleLosses();
  const Vec2 ptx = ends_[t].mobility->Position(now), prx = ends_[r].mobility->Position(now);
  bool exact;
  return tx_power_dbm + tx.Config().tx_gain_db + rx.Config().rx_gain_db -
         LinkLossDb(t, r, ptx, prx, std::numeric_limits<double>::infinity(), &exact);
}

WirelessChannel::LinkTerms WirelessChannel::InspectLink(const WifiPhy& tx,
                                                        const WifiPhy& rx) const {
  const size_t t = IndexOf(tx), r = IndexOf(rx);
  const Time now = sim_.Now();
  const LinkEnds link{ends_[t].mobility->Position(now),
                      ends_[r].mobility->Position(now),
                      ends_[t].height_m,
                      ends_[r].height_m,
                      tx.NodeId(),
                      rx.NodeId(),
                      ends_[t].altitude_m,
                      ends_[r].altitude_m};
  std::vector<double> per_term;
  LinkTerms out;
  out.total_loss_db = loss_->LossDb(link, frequency_hz_, &per_term);
  for (size_t i = 0; i < per_term.size(); ++i) {
    if (i == 0) {
      out.path_loss_db = per_term[i];
    } else if (std::string_view(loss_->Term(i).Name()) == "fresnel-obstruction") {
      out.obstruction_db += per_term[i];
    }
  }
  return out;
}

double WirelessChannel::RangeForLossM(double max_loss_db) const {
  double lo = 1.0, hi = 1.0;
  while (hi < 1e7 && loss_->MinLossDb(LinkBound{hi, frequency_hz_, max_height_m_}) < max_loss_db)
    hi *= 2;
  for (int it = 0; it < 60 && hi - lo > 0.01; ++it) {
    const double mid = 0.5 * (lo + hi);
    (loss_->MinLossDb(LinkBound{mid, frequency_hz_, max_height_m_}) < max_loss_db ? lo : hi) = mid;
  }
  return hi;
}

void WirelessChannel::Transmit(WifiPhy& sender, const PpduRef& ppdu) {
  const Time now = sim_.Now();
  const size_t t = IndexOf(sender);
  ppdu->id = ++next_ppdu_id_;
  ++counters_.transmissions;
  RecomputeMaxRange(ppdu->tx.tx_power_dbm + sender.Config().tx_gain_db, false);
  RefreshGridIfStale(now);
  DropStaleLosses();
  const Vec2 ptx = ends_[t].mobility->Position(now);
  const double drift = max_speed_ * (now - grid_time_).Seconds();
  const double range = max_range_m_;
  const double eirp = ppdu->tx.tx_power_dbm + sender.Config().tx_gain_db;
  // Gather first, then evaluate in the same order. A node binned farther
  // than the query's own radius (range + 2 drift; no end has moved more than
  // drift since it was binned) cannot be within range now, so it is
  // rejected from the position stored beside it in the grid cell, without
  // touching its End or asking its mobility model.
  const size_t first = in_range_.size();  // Transmit is not re-entered, but stay safe
  loss_cache_.Prepare(static_cast<uint32_t>(t));
  const double query = range + 2 * drift;
  const double reject2 = query * query * (1 + 1e-12);
  grid_.VisitStored(ptx, query, [&](uint32_t r, Vec2 stored) {
    if (r == t) return;
    ++counters_.candidates;
    if (DistanceSquared(ptx, stored) > reject2) return;
    const End& e = ends_[r];
    // A stationary node is where the grid put it: no call into its mobility model.
    const Vec2 prx = e.stationary ? e.binned : e.mobility->Position(now);
    if (DistanceSquared(ptx, prx) > range * range) return;
    // The link's cache slot starts loading now; a few hundred of them fit
    // in the L1 and L2 caches until the loop below reads them.
    loss_cache_.Prefetch(static_cast<uint32_t>(t), r);
    in_range_.push_back(InRange{r, prx});
  });
  const size_t last = in_range_.size();
  for (size_t k = first; k < last; ++k) {
    const uint32_t r = in_range_[k].index;
    const Vec2 prx = in_range_[k].p;
    const End& e = ends_[r];
    // Below the floor is all a loss above the budget needs to tell: the
    // chain may answer with a lower bound reaching it, which decides from
    // the same expression (the bound is at most the loss, so the received
    // power formed from it is at least the exact one). When the bound does
    // not decide, the exact loss does, as if there had been no bound.
    const double gain = e.rx_gain_db;
    const double budget = eirp + gain - config_.delivery_floor_dbm;
    bool exact;
    double rx_dbm = eirp + gain - LinkLossDb(t, r, ptx, prx, budget + 1e-6, &exact);
    if (!exact && !(rx_dbm < config_.delivery_floor_dbm)) {
      rx_dbm = eirp + gain - ExactLinkLossDb(t, r, ptx, prx);
    }
    if (rx_dbm < config_.delivery_floor_dbm) {
      ++counters_.below_floor;
      continue;
    }
    ++counters_.deliveries;
    delivery(sender.NodeId(), e.phy->NodeId(), rx_dbm);
    const double rx_w = DbmToW(rx_dbm);
    WifiPhy* phy = e.phy;
    if (faults_ != nullptr && faults_->HasLinkRules()) {
      const RxFault fault{faults_, faults_->Judge(sender.NodeId(), phy->NodeId())};
      if (fault.Any()) {
        sim_.Schedule(delay_.Delay(ptx, prx),
                      [phy, ppdu, rx_w, fault] { phy->StartReceive(ppdu, rx_w, fault); });
        continue;
      }
    }
    sim_.Schedule(delay_.Delay(ptx, prx), [phy, ppdu, rx_w] { phy->StartReceive(ppdu, rx_w); });
  }
  in_range_.resize(first);
}

}  // namespace swarmnet
