#include "swarmnet/wifi/mac/dcf-mac.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "config-check.h"
#include "swarmnet/core/simulation.h"
#include "swarmnet/wifi/wire/fcs.h"

namespace swarmnet {

using namespace wire;  // frames, FCS and LLC/SNAP

void DcfMacConfig::Validate() const {
  const ConfigCheck require("DcfMacConfig");
  require(short_retry_limit >= 1 && short_retry_limit <= 255, "short_retry_limit must be 1..255");
  require(long_retry_limit >= 1 && long_retry_limit <= 255, "long_retry_limit must be 1..255");
  require(queue_limit >= 1, "queue_limit must be >= 1 packet");
  require(group_rate_mbps >= 0 && std::isfinite(group_rate_mbps),
          "group_rate_mbps must be 0 (lowest basic rate) or a rate of the standard");
  require(!bssid.IsGroup(), "bssid must be an individual (non-group) address");
}

namespace {
DcfChannelAccess::Params AccessParams(WifiStandard standard, const DcfMacConfig& config) {
  if (config.erp_slot == ErpSlot::kShort && standard != WifiStandard::k80211g) {
    throw std::invalid_argument(
        "DcfMacConfig: erp_slot = short is 802.11g's only (the standard's slot is fixed)");
  }
  const MacTiming t = MacTimingFor(standard, config.erp_slot);
  return DcfChannelAccess::Params{t.slot, t.sifs, t.difs, t.eifs, t.cw_min, t.cw_max};
}

const WifiMode& GroupModeFor(WifiStandard standard, double rate_mbps) {
  if (rate_mbps == 0) return LowestBasicMode(standard);
  if (const WifiMode* m = FindMode(standard, rate_mbps)) return *m;
  throw std::invalid_argument(
      "DcfMacConfig: group_rate_mbps must be 0 (lowest basic rate) or one of " +
      AllowedRatesText(standard) + " Mbit/s for " + std::string(StandardName(standard)));
}

// The counter of each MacDropReason, in the enum's order.
constexpr std::array<uint64_t DcfMac::Counters::*, 2> kMacDropCounter = {
    &DcfMac::Counters::drop_queue_full,   // kQueueFull
    &DcfMac::Counters::drop_retry_limit,  // kRetryLimit
};
}  // namespace

DcfMac::DcfMac(Simulation& sim, WifiPhy& phy, std::unique_ptr<RateManager> rates, Mac48Address self,
               const DcfMacConfig& config)
    : sim_(sim),
      phy_(phy),
      rates_(std::move(rates)),
      self_(self),
      config_((config.Validate(), config)),
      standard_(phy.Config().standard),
      group_mode_(&GroupModeFor(standard_, config_.group_rate_mbps)),
      access_(sim, AccessParams(standard_, config_), sim.Stream("dcf-backoff", phy.NodeId())),
      log_(sim.Log().Component("wifi-mac")) {
  if (rates_ == nullptr) throw std::invalid_argument("DcfMac: a rate manager is required");
  phy_.AddListener(&access_);
  phy_.SetReceiveOkCallback([this](Packet p, const RxInfo& i) { OnRxOk(std::move(p), i); });
  phy_.SetReceiveErrorCallback([this](const RxInfo& i) { OnRxError(i); });
  phy_.rx_begin.Connect([this](const Packet&, const RxInfo&) { ++rx_starts_; });
  access_.SetGrantCallback([this] { OnAccessGranted(); });
  // A grant that came while the radio was off was ignored (OnAccessGranted):
  // when the radio comes back, the frame in hand asks for the medium again.
  phy_.state_change.Connect([this](WifiPhyState before, WifiPhyState now) {
    if (before == WifiPhyState::kOff && now != WifiPhyState::kOff && current_ &&
        waiting_ == Waiting::kNothing && !access_.AccessRequested()) {
      access_.RequestAccess();
    }
  });
}

const WifiMode& DcfMac::ResponseMode(const WifiMode& m) const {
  return ControlResponseMode(standard_, m);
}

uint16_t DcfMac::DurationUs(Time t) const {
  // The Duration field is in whole microseconds, rounded up (§9.2.5).
  const int64_t us = (t.NanoSeconds() + 999) / 1000;
  return static_cast<uint16_t>(std::min<int64_t>(us, kMaxDurationUs));
}

// §10.3.2.9: ACKTimeout = aSIFSTime + aSlotTime + aRxPHYStartDelay, counted
// from the end of the frame; aRxPHYStartDelay is the response's preamble and
// PLCP header. A response that has started by then is waited for.
Time DcfMac::AckTimeout(const WifiMode& response_mode) const {
  const DcfChannelAccess::Params& p = access_.GetParams();
  return p.sifs + p.slot + PreambleDuration(response_mode, phy_.Config().preamble) +
         PlcpHeaderDuration(response_mode, phy_.Config().preamble);
}

bool DcfMac::Enqueue(Packet msdu, Mac48Address dest) {
  if (queue_.size() >= config_.queue_limit) {
    Drop(msdu, MacDropReason::kQueueFull);
    return false;
  }
  queue_.emplace_back(std::move(msdu), dest);
  if (!current_) StartNext();
  return true;
}

void DcfMac::Drop(const Packet& msdu, MacDropReason why) {
  ++(counters_.*kMacDropCounter[static_cast<size_t>(why)]);
  drop(msdu, why);
}

void DcfMac::StartNext() {
  if (current_ || queue_.empty()) return;
  current_ = std::make_unique<Outgoing>();
  current_->msdu = std::move(queue_.front().first);
  current_->dest = queue_.front().second;
  queue_.pop_front();
  current_->seq = next_seq_;
  next_seq_ = static_cast<uint16_t>((next_seq_ + 1) & kMaxSequenceNumber);
  current_->mode = current_->dest.IsGroup() ? group_mode_ : &rates_->DataMode(current_->dest);
  const size_t mpdu = HeaderLen(FrameKind::kData) + current_->msdu.Size() + kFcsLen;
  current_->use_rts = !current_->dest.IsGroup() && mpdu > config_.rts_threshold;
  access_.RequestAccess();
}

void DcfMac::OnAccessGranted() {
  if (!current_ || phy_.State() == WifiPhyState::kTx || phy_.State() == WifiPhyState::kOff) {
    return;
  }
  if (current_->use_rts) {
    SendRts();
  } else {
    SendData();
  }
}

void DcfMac::TransmitMpdu(const Ieee80211HeaderRepr& h, const Packet* body, const WifiMode& mode) {
  Packet psdu = body != nullptr ? *body : Packet(0);
  h.Emit(psdu.Prepend(h.BufferLen()));
  psdu.Append(kFcsLen);
  WriteFcs(psdu.MutableBytes());
  mpdu_tx(psdu);
  phy_.Send(std::move(psdu), mode);
}

void DcfMac::SendRts() {
  Outgoing& o = *current_;
  const WifiMode& data_mode = *o.mode;
  const WifiMode& ctl = ResponseMode(data_mode);
  const Preamble pre = phy_.Config().preamble;
  const Time sifs = access_.GetParams().sifs;
  const uint32_t data_bytes =
      static_cast<uint32_t>(HeaderLen(FrameKind::kData) + o.msdu.Size() + kFcsLen);
  const Time nav = sifs + PpduDuration(ctl, pre, kAckBytes) + sifs +
                   PpduDuration(data_mode, pre, data_bytes) + sifs +
                   PpduDuration(ctl, pre, kAckBytes);
  const Ieee80211HeaderRepr rts = Ieee80211HeaderRepr::Rts(o.dest, self_, DurationUs(nav));
  ++counters_.rts_tx;
  const Time rts_time = PpduDuration(ctl, pre, static_cast<uint32_t>(rts.BufferLen() + kFcsLen));
  const Time timeout = rts_time + AckTimeout(ctl);
  waiting_ = Waiting::kCts;
  timeout_passed_rx_ = false;
  access_.WaitResponse(timeout);
  timeout_event_ = sim_.Schedule(timeout, [this] { OnResponseTimeout(); });
  TransmitMpdu(rts, nullptr, ctl);
}

void DcfMac::SendData() {
  Outgoing& o = *current_;
  const WifiMode& mode = *o.mode;
  const bool group = o.dest.IsGroup();
  const Preamble pre = phy_.Config().preamble;
  const WifiMode& ack_mode = ResponseMode(mode);
  const Time nav =
      group ? Time() : access_.GetParams().sifs + PpduDuration(ack_mode, pre, kAckBytes);
  FrameFlags flags;
  flags.retry = o.short_retries + o.long_retries > 0;
  const Ieee80211HeaderRepr h =
      Ieee80211HeaderRepr::Data(o.dest, self_, config_.bssid, o.seq, DurationUs(nav), flags);
  ++counters_.data_tx;
  if (flags.retry) ++counters_.retries;
  const Time tx_time =
      PpduDuration(mode, pre, static_cast<uint32_t>(h.BufferLen() + o.msdu.Size() + kFcsLen));
  if (group) {
    ++counters_.broadcast_tx;
    TransmitMpdu(h, &o.msdu, mode);
    // Sent once, no acknowledgement: done when the PPDU has left.
    sim_.Schedule(tx_time, [this] { Finish(true); });
    return;
  }
  waiting_ = Waiting::kAck;
  timeout_passed_rx_ = false;
  const Time timeout = tx_time + AckTimeout(ack_mode);
  access_.WaitResponse(timeout);
  timeout_event_ = sim_.Schedule(timeout, [this] { OnResponseTimeout(); });
  TransmitMpdu(h, &o.msdu, mode);
}

void DcfMac::OnResponseTimeout() {
  if (waiting_ == Waiting::kNothing) return;
  if (phy_.State() == WifiPhyState::kRx) {
    // A frame began inside the timeout window: its end decides (§10.3.2.9).
    timeout_passed_rx_ = true;
    return;
  }
  OnResponseMissing();
}

void DcfMac::OnResponseMissing() {
  ++(waiting_ == Waiting::kAck ? counters_.ack_timeouts : counters_.cts_timeouts);
  OnAttemptFailed();
}

void DcfMac::FailIfTimedOutDuringRx() {
  if (waiting_ != Waiting::kNothing && timeout_passed_rx_) OnResponseMissing();
}

void DcfMac::OnAttemptFailed() {
  Outgoing& o = *current_;
  const bool long_frame = waiting_ == Waiting::kAck && o.use_rts;
  waiting_ = Waiting::kNothing;
  timeout_passed_rx_ = false;
  access_.EndWaitResponse();
  rates_->ReportDataFailed(o.dest);
  uint32_t& count = long_frame ? o.long_retries : o.short_retries;
  const uint32_t limit = long_frame ? config_.long_retry_limit : config_.short_retry_limit;
  if (++count >= limit) {
    rates_->ReportFinalFailure(o.dest);
    Drop(o.msdu, MacDropReason::kRetryLimit);
    Finish(false);
    return;
  }
  access_.DoubleCw();
  access_.StartBackoff();
  o.mode = &rates_->DataMode(o.dest);
  access_.RequestAccess();
}

void DcfMac::Finish(bool delivered) {
  std::unique_ptr<Outgoing> done = std::move(current_);
  waiting_ = Waiting::kNothing;
  access_.ResetCw();
  access_.StartBackoff();  // post-backoff after every exchange
  if (!done->dest.IsGroup()) {
    if (delivered) ++counters_.unicast_delivered;
    tx_status(done->dest, done->msdu, delivered);
  }
  StartNext();
}

void DcfMac::OnRxError(const RxInfo&) {
  ++counters_.rx_errors;
  FailIfTimedOutDuringRx();
}

void DcfMac::OnRxOk(Packet psdu, const RxInfo& info) {
  // Every receiver of a transmission sees the same bytes: check once.
  bool fcs_ok;
  if (info.ppdu != nullptr && info.ppdu->fcs_ok >= 0) {
    fcs_ok = info.ppdu->fcs_ok == 1;
  } else {
    fcs_ok = CheckFcs(psdu.Bytes());
    if (info.ppdu != nullptr) info.ppdu->fcs_ok = fcs_ok ? 1 : 0;
  }
  if (!fcs_ok) {
    ++counters_.rx_errors;
    FailIfTimedOutDuringRx();
    return;
  }
  auto view = Ieee80211HeaderView::Check(psdu.Bytes());
  if (!view) {
    FailIfTimedOutDuringRx();
    return;
  }
  auto header = Ieee80211HeaderRepr::Parse(*view);
  if (!header) {
    FailIfTimedOutDuringRx();
    return;
  }
  mpdu_rx(psdu, info);
  Packet body = std::move(psdu);
  body.RemoveFront(header->BufferLen());
  body.RemoveBack(kFcsLen);
  const bool was_waiting = waiting_ != Waiting::kNothing;
  HandleFrame(*header, std::move(body), info);
  // Anything other than the awaited response, after the timeout, fails it.
  if (was_waiting) FailIfTimedOutDuringRx();
}

void DcfMac::HandleFrame(const Ieee80211HeaderRepr& h, Packet body, const RxInfo& info) {
  const bool for_me = h.addr1 == self_;
  if (!for_me) UpdateNav(h, sim_.Now());
  switch (h.kind) {
    case FrameKind::kAck:
      if (for_me && waiting_ == Waiting::kAck) {
        sim_.Cancel(timeout_event_);
        access_.EndWaitResponse();
        rates_->ReportDataOk(current_->dest, info.snr_db);
        Finish(true);
      }
      return;
    case FrameKind::kCts:
      if (for_me && waiting_ == Waiting::kCts) {
        sim_.Cancel(timeout_event_);
        ++counters_.cts_rx;
        waiting_ = Waiting::kNothing;
        access_.EndWaitResponse();
        // DATA follows SIFS after the CTS (§10.3.2.6).
        sim_.Schedule(access_.GetParams().sifs, [this] {
          if (current_) SendData();
        });
      }
      return;
    case FrameKind::kRts:
      if (for_me) {
        // Respond only if the NAV says the medium is idle (§10.3.2.6).
        if (access_.NavEnd() > sim_.Now()) return;
        const Time sifs = access_.GetParams().sifs;
        const WifiMode& mode = ResponseMode(*info.mode);
        const Time cts_time = PpduDuration(mode, phy_.Config().preamble, kAckBytes);
        const Time left = MicroSeconds(int64_t{h.duration_us}) - sifs - cts_time;
        RespondAfterSifs(Ieee80211HeaderRepr::Cts(h.addr2, DurationUs(std::max(left, Time()))),
                         mode);
        ++counters_.cts_tx;
      }
      return;
    case FrameKind::kData:
      break;
  }
  if (for_me) {
    RespondAfterSifs(Ieee80211HeaderRepr::Ack(h.addr2, 0), ResponseMode(*info.mode));
    ++counters_.ack_tx;
    if (IsDuplicate(h)) {
      ++counters_.rx_duplicates;
      return;
    }
    ++counters_.rx_data;
    if (forward_up_) forward_up_(std::move(body), h.addr2, h.addr1);
  } else if (h.addr1.IsGroup()) {
    ++counters_.rx_data;
    if (forward_up_) forward_up_(std::move(body), h.addr2, h.addr1);
  } else if (promisc_up_) {
    promisc_up_(std::move(body), h.addr2, h.addr1);
  }
}

bool DcfMac::IsDuplicate(const Ieee80211HeaderRepr& h) {
  // §10.3.2.11: a retransmission (Retry set) with the same <TA, sequence
  // control> as the last frame from that TA is a duplicate.
  const uint16_t sc = h.SequenceControl();
  auto [it, inserted] = last_seq_ctrl_.try_emplace(h.addr2, sc);
  if (inserted) return false;
  const bool dup = h.flags.retry && it->second == sc;
  it->second = sc;
  return dup;
}

void DcfMac::RespondAfterSifs(const Ieee80211HeaderRepr& h, const WifiMode& mode) {
  // Responses go out SIFS after the frame, without carrier sense (§10.3.2.3.3).
  sim_.Schedule(access_.GetParams().sifs, [this, h, &mode] {
    if (phy_.State() == WifiPhyState::kTx || phy_.State() == WifiPhyState::kOff) return;
    TransmitMpdu(h, nullptr, mode);
  });
}

void DcfMac::UpdateNav(const Ieee80211HeaderRepr& h, Time rx_end) {
  if (h.duration_us == 0) return;
  const Time until = rx_end + MicroSeconds(int64_t{h.duration_us});
  if (until <= access_.NavEnd()) return;
  ++counters_.nav_updates;
  access_.SetNav(until);
  nav_from_rts_ = h.kind == FrameKind::kRts;
  if (nav_from_rts_) {
    // §10.3.2.4: a NAV set by an RTS may be reset if no PHY-RXSTART follows
    // within 2 SIFS + CTS + aRxPHYStartDelay + 2 slots of the RTS's end.
    const DcfChannelAccess::Params& p = access_.GetParams();
    const WifiMode& ctl = *FindMode(standard_, standard_ == WifiStandard::k80211a ? 6 : 1);
    const Time wait = 2 * p.sifs + PpduDuration(ctl, phy_.Config().preamble, kAckBytes) +
                      PreambleDuration(ctl, phy_.Config().preamble) +
                      PlcpHeaderDuration(ctl, phy_.Config().preamble) + 2 * p.slot;
    nav_rts_rx_starts_ = rx_starts_;
    sim_.Schedule(wait, [this, until] {
      if (nav_from_rts_ && access_.NavEnd() == until && rx_starts_ == nav_rts_rx_starts_) {
        ++counters_.nav_resets;
        access_.ResetNav();
      }
    });
  }
}

}  // namespace swarmnet
