#include "swarmnet/wifi/phy/wifi-phy.h"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "config-check.h"
#include "swarmnet/core/simulation.h"
#include "swarmnet/wifi/channel/wireless-channel.h"
#include "swarmnet/wifi/ns2-wavelan.h"
#include "swarmnet/wifi/phy/noise.h"
#include "swarmnet/wifi/wire/fcs.h"
#include "swarmnet/wifi/wire/ieee80211-header.h"

namespace swarmnet {

namespace {
using Counters = WifiPhy::Counters;
// The counter of each RxDropReason, in the enum's order.
constexpr std::array<uint64_t Counters::*, 9> kPhyDropCounter = {
    &Counters::drop_below_sensitivity,  // kBelowSensitivity
    &Counters::drop_sinr,               // kSinr
    &Counters::drop_busy_rx,            // kBusyRx
    &Counters::drop_busy_tx,            // kBusyTx
    &Counters::drop_captured,           // kCaptured
    &Counters::drop_collision,          // kCollision
    &Counters::drop_aborted_by_tx,      // kAbortedByTx
    &Counters::drop_off,                // kOff
    &Counters::drop_fault,              // kFault
};
static_assert(kPhyDropCounter.size() == EnumNames<RxDropReason>::kTable.size());
}  // namespace

WifiPhyConfig WifiPhyConfig::Ns2WaveLan() {
  WifiPhyConfig c;
  c.standard = WifiStandard::k80211b;
  c.frequency_hz = Ns2WaveLanPreset::kFrequencyHz;
  c.tx_power_dbm = Ns2WaveLanPreset::kTxPowerDbm;
  c.rx_sensitivity_dbm = Ns2WaveLanPreset::kRxThresholdDbm;
  c.cca_ed_threshold_dbm = Ns2WaveLanPreset::kCsThresholdDbm;
  return c;
}

double WifiPhyConfig::FrequencyHz() const {
  if (frequency_hz > 0) return frequency_hz;
  const bool five = standard == WifiStandard::k80211a;
  const uint32_t ch = channel_number != 0 ? channel_number : (five ? 36 : 1);
  auto mhz = ChannelCenterFrequencyMhz(standard, ch);
  if (!mhz) {
    throw std::invalid_argument("WifiPhyConfig: channel_number " + std::to_string(ch) +
                                " is not a channel of " + std::string(StandardName(standard)) +
                                (five ? " (use a 5 GHz channel such as 36..165)" : " (use 1..14)"));
  }
  return *mhz * 1e6;
}

void WifiPhyConfig::Validate() const {
  const ConfigCheck require("WifiPhyConfig");
  require(std::isfinite(tx_power_dbm) && tx_power_dbm >= -50 && tx_power_dbm <= 50,
          "tx_power_dbm must be in [-50, 50] dBm");
  require(noise_figure_db >= 0 && noise_figure_db <= 30, "noise_figure_db must be in [0, 30] dB");
  require(std::isfinite(rx_sensitivity_dbm), "rx_sensitivity_dbm must be finite");
  require(std::isfinite(cca_ed_threshold_dbm), "cca_ed_threshold_dbm must be finite");
  require(std::isfinite(capture_margin_db) && capture_margin_db >= 0,
          "capture_margin_db must be >= 0 dB");
  require(EnumToString(interference) != "?",
          "interference must be " + EnumChoiceList<InterferenceModel>());
  require(EnumToString(capture) != "?", "capture must be " + EnumChoiceList<CaptureModel>());
  require(frequency_hz >= 0, "frequency_hz must be > 0 (or 0 for the channel's)");
  (void)FrequencyHz();
}

WifiPhy::WifiPhy(Simulation& sim, const WifiPhyConfig& config, uint32_t node_id)
    : sim_(sim),
      config_(config),
      node_id_(node_id),
      frequency_hz_((config.Validate(), config.FrequencyHz())),
      noise_w_(NoiseFloorW(NoiseBandwidthHz(LowestMandatoryMode(config.standard)),
                           config.noise_figure_db)),
      noise_dsss_w_(NoiseFloorW(22e6, config.noise_figure_db)),
      noise_ofdm_w_(NoiseFloorW(20e6, config.noise_figure_db)),
      rx_sensitivity_w_(DbmToW(config.rx_sensitivity_dbm)),
      cca_ed_w_(DbmToW(config.cca_ed_threshold_dbm)),
      rng_(sim.Stream("wifi-phy", node_id)),
      log_(sim.Log().Component("wifi-phy")) {}

WifiPhyState WifiPhy::State() const {
  if (off_) return WifiPhyState::kOff;
  if (transmitting_) return WifiPhyState::kTx;
  if (rx_) return WifiPhyState::kRx;
  if (cca_busy_until_ > sim_.Now()) return WifiPhyState::kCcaBusy;
  return WifiPhyState::kIdle;
}

Time WifiPhy::TxDuration(const WifiMode& mode, uint32_t psdu_bytes) const {
  return PpduDuration(mode, config_.preamble, psdu_bytes);
}

void WifiPhy::NotifyStateChange(WifiPhyState before) {
  const WifiPhyState now = State();
  if (now != before) state_change(before, now);
}

void WifiPhy::Send(Packet psdu, const WifiMode& mode) {
  if (off_) return;
  if (transmitting_) throw std::logic_error("WifiPhy::Send while already transmitting");
  const WifiPhyState before = State();
  if (rx_) AbortReception(RxDropReason::kAbortedByTx);
  PpduRef ppdu = channel_ != nullptr ? channel_->NewPpdu() : PpduRef();
  if (!ppdu) throw std::logic_error("WifiPhy::Send without a channel");
  const Preamble preamble = EffectivePreamble(mode, config_.preamble);
  ppdu->psdu = std::move(psdu);
  ppdu->tx = WifiTxVector{&mode, preamble, config_.tx_power_dbm};
  ppdu->duration = PpduDuration(mode, preamble, static_cast<uint32_t>(ppdu->psdu.Size()));
  ppdu->preamble_end = PreambleDuration(mode, preamble);
  ppdu->header_end = ppdu->preamble_end + PlcpHeaderDuration(mode, preamble);
  ppdu->start = sim_.Now();
  ppdu->tx_node = node_id_;
  transmitting_ = true;
  tx_end_ = sim_.Now() + ppdu->duration;
  ++counters_.tx;
  tx_begin(ppdu->psdu, ppdu->tx);
  for (WifiPhyListener* l : listeners_) l->OnTxStart(ppdu->duration);
  NotifyStateChange(before);
  sim_.Schedule(ppdu->duration, [this] { EndTx(); });
  channel_->Transmit(*this, ppdu);
}

void WifiPhy::EndTx() {
  const WifiPhyState before = State();
  transmitting_ = false;
  UpdateCca();
  NotifyStateChange(before);
}

void WifiPhy::SetOff(bool off) {
  if (off == off_) return;
  const WifiPhyState before = State();
  if (off && rx_) AbortReception(RxDropReason::kOff);
  off_ = off;
  NotifyStateChange(before);
}

RxInfo WifiPhy::MakeRxInfo(const Ppdu& p, double power_w) const {
  RxInfo info;
  info.mode = p.tx.mode;
  info.preamble = p.tx.preamble;
  info.rx_power_dbm = WToDbm(power_w);
  info.snr_db = RatioToDb(power_w / NoiseW(*p.tx.mode));
  info.min_sinr_db = info.snr_db;
  info.tx_node = p.tx_node;
  info.ppdu = &p;
  return info;
}

void WifiPhy::Drop(const Ppdu& p, RxDropReason why) {
  ++(counters_.*kPhyDropCounter[static_cast<size_t>(why)]);
  SWARMNET_LOG(log_, kDebug) << "node " << node_id_ << " drops frame from " << p.tx_node << ": "
                             << EnumToString(why);
  rx_drop(p.psdu, why);
}

void WifiPhy::StartReceive(const PpduRef& ppdu, double rx_power_w, const RxFault& fault) {
  const Ppdu& p = *ppdu;
  const Time now = sim_.Now();
  if (off_) {
    Drop(p, RxDropReason::kOff);
    return;
  }
  if (fault.Any() && fault.verdict.action == FaultInjector::Verdict::Action::kBlackout) {
    // The link is cut: the signal does not reach this receiver at all.
    Drop(p, RxDropReason::kFault);
    return;
  }
  const WifiPhyState before = State();
  interference_.PruneEndedBefore(rx_ ? std::min(rx_start_, now) : now);
  interference_.Add({p.id, now, now + p.duration, rx_power_w});
  if (rx_power_w < rx_sensitivity_w_) {
    Drop(p, RxDropReason::kBelowSensitivity);
  } else if (transmitting_) {
    Drop(p, RxDropReason::kBusyTx);
  } else if (rx_) {
    switch (ClassifyArrival(rx_power_w, now)) {
      case Arrival::kInterferes:
        Drop(p, RxDropReason::kBusyRx);
        break;
      case Arrival::kCaptures:
        ++counters_.captures;
        AbortReception(RxDropReason::kCaptured);
        BeginReceive(ppdu, rx_power_w, fault);
        break;
      case Arrival::kCollides:
        rx_collided_ = true;  // the frame being received is lost at its end
        Drop(p, RxDropReason::kCollision);
        break;
    }
  } else {
    BeginReceive(ppdu, rx_power_w, fault);
  }
  UpdateCca();
  NotifyStateChange(before);
}

WifiPhy::Arrival WifiPhy::ClassifyArrival(double power_w, Time now) const {
  switch (config_.capture) {
    case CaptureModel::kNone:
      return Arrival::kInterferes;
    case CaptureModel::kMargin:
      // ns-2: RxPr(current) / RxPr(new) >= CPThresh keeps the current frame.
      return rx_power_w_ >= power_w * DbToRatio(config_.capture_margin_db) ? Arrival::kInterferes
                                                                           : Arrival::kCollides;
    case CaptureModel::kSimple:
      // ns-3: dBm(current) + margin < dBm(new), within the window of the start.
      return WToDbm(rx_power_w_) + config_.capture_margin_db < WToDbm(power_w) &&
                     now <= rx_start_ + kSimpleCaptureWindow
                 ? Arrival::kCaptures
                 : Arrival::kInterferes;
    case CaptureModel::kCollision:
      return Arrival::kCollides;
  }
  return Arrival::kInterferes;
}

void WifiPhy::BeginReceive(const PpduRef& ppdu, double power_w, const RxFault& fault) {
  rx_ = ppdu;
  rx_collided_ = false;
  rx_power_w_ = power_w;
  rx_fault_ = fault;
  rx_start_ = sim_.Now();
  const uint64_t id = ppdu->id;
  rx_end_event_ = sim_.Schedule(ppdu->duration, [this, id] { EndReceive(id); });
  rx_begin(ppdu->psdu, MakeRxInfo(*ppdu, power_w));
  for (WifiPhyListener* l : listeners_) l->OnRxStart(ppdu->duration);
}

void WifiPhy::AbortReception(RxDropReason why) {
  sim_.Cancel(rx_end_event_);
  PpduRef p = std::move(rx_);
  rx_ = PpduRef();
  Drop(*p, why);
  for (WifiPhyListener* l : listeners_) l->OnRxEnd(false);
}

void WifiPhy::EndReceive(uint64_t ppdu_id) {
  if (!rx_ || rx_->id != ppdu_id) return;
  const WifiPhyState before = State();
  PpduRef ppdu = std::move(rx_);
  rx_ = PpduRef();
  const Ppdu& p = *ppdu;
  const Time header_start = rx_start_ + p.preamble_end;
  const Time payload_start = rx_start_ + p.header_end;
  const Time end = rx_start_ + p.duration;
  const WifiMode& header_mode = PlcpHeaderMode(*p.tx.mode, p.tx.preamble);
  const InterferenceTracker::Decision d = interference_.Decide(
      p.id, rx_power_w_, header_start, payload_start, end, header_mode, *p.tx.mode,
      NoiseW(*p.tx.mode), config_.interference == InterferenceModel::kNoiseLike, error_cache_);
  RxInfo info = MakeRxInfo(p, rx_power_w_);
  info.min_sinr_db = RatioToDb(d.min_sinr);
  // kCollision: any other detected signal on air during the frame destroys
  // it (including one that was already on air when the reception began).
  const bool collided =
      rx_collided_ || (config_.capture == CaptureModel::kCollision &&
                       interference_.Overlaps(p.id, rx_start_, end, rx_sensitivity_w_));
  using Action = FaultInjector::Verdict::Action;
  const bool decoded = !collided && rng_.Uniform() < d.success_rate;
  const RxFault fault = std::exchange(rx_fault_, RxFault{});
  const bool dropped = decoded && fault.Any() && fault.verdict.action == Action::kDrop;
  const bool ok = decoded && !dropped;
  for (WifiPhyListener* l : listeners_) l->OnRxEnd(ok);
  if (ok && fault.Any() && fault.verdict.action == Action::kCorrupt) {
    // This receiver's copy, damaged after decoding: the MAC's FCS check (or,
    // above the FCS, the network layer) meets it. Not the shared PSDU, so
    // the MAC must not reuse another receiver's FCS verdict.
    ++counters_.rx_ok;
    Packet copy = CorruptedCopy(p, fault);
    info.ppdu = nullptr;
    rx_ok(copy, info);
    if (rx_ok_cb_) rx_ok_cb_(std::move(copy), info);
  } else if (ok) {
    ++counters_.rx_ok;
    rx_ok(p.psdu, info);
    if (rx_ok_cb_) rx_ok_cb_(p.psdu, info);
  } else if (dropped) {
    Drop(p, RxDropReason::kFault);
    if (rx_error_cb_) rx_error_cb_(info);
  } else {
    Drop(p, collided ? RxDropReason::kCollision : RxDropReason::kSinr);
    if (rx_error_cb_) rx_error_cb_(info);
  }
  UpdateCca();
  NotifyStateChange(before);
}

Packet WifiPhy::CorruptedCopy(const Ppdu& p, const RxFault& fault) {
  const FaultInjector::Verdict& v = fault.verdict;
  Packet copy = p.psdu;
  std::span<uint8_t> bytes = copy.MutableBytes();
  if (!v.above_fcs) {
    fault.injector->Corrupt(v.rule, bytes);
    return copy;
  }
  // Above the FCS: the frame body only, then a valid FCS over the damage.
  // A frame without a body (ACK, RTS, CTS) is left alone.
  auto view = wire::Ieee80211HeaderView::Check(copy.Bytes());
  if (!view) return copy;
  auto header = wire::Ieee80211HeaderRepr::Parse(*view);
  if (!header || bytes.size() <= header->BufferLen() + wire::kFcsLen) return copy;
  const size_t body = header->BufferLen();
  if (fault.injector->Corrupt(v.rule, bytes.subspan(body, bytes.size() - body - wire::kFcsLen)) >
      0) {
    wire::WriteFcs(bytes);
  }
  return copy;
}

void WifiPhy::UpdateCca() {
  if (off_ || transmitting_ || rx_) return;  // RX/TX already tell the MAC the medium is busy
  const Time now = sim_.Now();
  const Time energy_until = interference_.EnergyBelow(now, cca_ed_w_);
  const Time detected_until = interference_.DetectedBusyUntil(now, rx_sensitivity_w_, 0);
  const Time until = std::max(energy_until, detected_until);
  if (until > now && until > cca_busy_until_) {
    cca_busy_until_ = until;
    for (WifiPhyListener* l : listeners_) l->OnCcaBusy(until - now);
  }
}

}  // namespace swarmnet
