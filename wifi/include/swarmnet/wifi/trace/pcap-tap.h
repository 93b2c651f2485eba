// Writes a device's frames to a pcap file, as Wireshark would capture them
// on that radio: every MPDU it transmits and every MPDU it receives
// correctly, with the FCS. A tap only listens to the device's trace sources,
// so it composes with anything else attached to the device.
//
// Link types: DLT 127 (radiotap: rate, channel frequency and flags, and for
// received frames the signal and noise in dBm) or DLT 105 (plain 802.11).
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "swarmnet/core/enum-names.h"
#include "swarmnet/core/pcap-writer.h"
#include "swarmnet/core/simulation.h"
#include "swarmnet/wifi/device/wifi-net-device.h"

namespace swarmnet {

class CommandLine;

enum class PcapFormat { kRadiotap, kIeee80211 };

// The --pcap-format values.
template <>
struct EnumNames<PcapFormat> {
  static constexpr std::array<EnumName<PcapFormat>, 2> kTable{{
      {PcapFormat::kRadiotap, "radiotap"},
      {PcapFormat::kIeee80211, "80211"},
  }};
};

class WifiPcapTap : public SimObject {
 public:
  // Opens `path` and starts recording; throws std::runtime_error naming the
  // path if it cannot be written.
  WifiPcapTap(Simulation& sim, WifiNetDevice& device, const std::string& path, PcapFormat format);
  ~WifiPcapTap() override;
  uint64_t Records() const { return records_; }
  const std::string& Path() const { return writer_->Path(); }

 private:
  void Record(const Packet& psdu, const WifiMode& mode, Preamble preamble, const RxInfo* rx);

  Simulation& sim_;
  WifiNetDevice& device_;
  PcapFormat format_;
  std::unique_ptr<PcapWriter> writer_;
  std::vector<uint8_t> scratch_;
  uint64_t records_ = 0;
};

// Taps every device: files DIR/<prefix>-<node>-<ifindex>.pcap (ns-3's naming).
// Creates DIR if needed. Returns the taps (owned by the simulation).
std::vector<WifiPcapTap*> EnablePcap(Simulation& sim, const std::vector<WifiNetDevice*>& devices,
                                     const std::string& dir,
                                     PcapFormat format = PcapFormat::kRadiotap,
                                     const std::string& prefix = "swarmnet");

// The `--pcap=DIR` / `--pcap-format=radiotap|80211` options every script
// offers, in one place:
//   PcapOptions pcap;  pcap.Bind(cmd);  ...  pcap.Enable(sim, devices);
struct PcapOptions {
  std::string dir;                                                        // empty: no pcap
  std::string format = std::string(EnumToString(PcapFormat::kRadiotap));  // a PcapFormat name
  void Bind(CommandLine& cmd);
  // Taps the devices if --pcap was given; throws std::runtime_error naming
  // the directory if it cannot be written, std::invalid_argument for a
  // format that is not a PcapFormat name.
  void Enable(Simulation& sim, const std::vector<WifiNetDevice*>& devices) const;
};

}  // namespace swarmnet
