#include "swarmnet/wifi/trace/pcap-tap.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "swarmnet/core/command-line.h"
#include "swarmnet/core/node.h"
#include "swarmnet/wifi/wire/radiotap.h"

namespace swarmnet {

using namespace wire;

WifiPcapTap::WifiPcapTap(Simulation& sim, WifiNetDevice& device, const std::string& path,
                         PcapFormat format)
    : sim_(sim), device_(device), format_(format) {
  std::string error;
  writer_ = PcapWriter::Open(
      path, format == PcapFormat::kRadiotap ? kLinkTypeIeee80211Radiotap : kLinkTypeIeee80211,
      &error);
  if (!writer_) throw std::runtime_error(error);
  device_.Phy().tx_begin.Connect([this](const Packet& p, const WifiTxVector& tx) {
    Record(p, *tx.mode, tx.preamble, nullptr);
  });
  device_.Phy().rx_ok.Connect(
      [this](const Packet& p, const RxInfo& rx) { Record(p, *rx.mode, rx.preamble, &rx); });
}

WifiPcapTap::~WifiPcapTap() {
  if (writer_) writer_->Flush();
}

void WifiPcapTap::Record(const Packet& psdu, const WifiMode& mode, Preamble preamble,
                         const RxInfo* rx) {
  ++records_;
  if (format_ == PcapFormat::kIeee80211) {
    writer_->Write(sim_.Now(), psdu.Bytes());
    return;
  }
  RadiotapRepr r;
  r.flags = static_cast<uint8_t>(
      kRadiotapFlagFcs |
      (!mode.IsOfdm() && preamble == Preamble::kShort ? kRadiotapFlagShortPreamble : 0));
  r.rate_500kbps = static_cast<uint8_t>(mode.data_rate_bps / 500000);
  r.channel =
      RadiotapChannel::For(static_cast<uint16_t>(std::lround(device_.Phy().FrequencyHz() / 1e6)),
                           mode.IsOfdm() ? RadiotapModulation::kOfdm : RadiotapModulation::kCck);
  if (rx != nullptr) {
    auto clamp = [](double dbm) {
      return static_cast<int8_t>(std::max(-128.0, std::min(127.0, std::round(dbm))));
    };
    r.antenna_signal_dbm = clamp(rx->rx_power_dbm);
    r.antenna_noise_dbm = clamp(10 * std::log10(device_.Phy().NoiseW()) + 30);
  }
  const size_t hl = r.BufferLen();
  scratch_.resize(hl + psdu.Size());
  r.Emit(std::span<uint8_t>(scratch_.data(), hl));
  std::copy(psdu.Bytes().begin(), psdu.Bytes().end(), scratch_.begin() + static_cast<long>(hl));
  writer_->Write(sim_.Now(), scratch_);
}

std::vector<WifiPcapTap*> EnablePcap(Simulation& sim, const std::vector<WifiNetDevice*>& devices,
                                     const std::string& dir, PcapFormat format,
                                     const std::string& prefix) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create pcap directory " + dir + ": " + ec.message());
  std::vector<WifiPcapTap*> taps;
  for (WifiNetDevice* d : devices) {
    const std::string path = dir + "/" + prefix + "-" + std::to_string(d->GetNode()->Id()) + "-" +
                             std::to_string(d->IfIndex()) + ".pcap";
    taps.push_back(&sim.Make<WifiPcapTap>(sim, *d, path, format));
  }
  return taps;
}

void PcapOptions::Bind(CommandLine& cmd) {
  cmd.Add("pcap", "write per-device pcap files into this directory", dir);
  cmd.AddChoice("pcap-format", "pcap link type", format, EnumChoices<PcapFormat>());
}

void PcapOptions::Enable(Simulation& sim, const std::vector<WifiNetDevice*>& devices) const {
  if (dir.empty()) return;
  const std::optional<PcapFormat> f = ParseEnum<PcapFormat>(format);
  if (!f) {
    throw std::invalid_argument("pcap format '" + format + "' is not " +
                                EnumChoiceList<PcapFormat>());
  }
  EnablePcap(sim, devices, dir, *f);
}

}  // namespace swarmnet
