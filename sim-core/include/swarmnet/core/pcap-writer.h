// A writer for classic libpcap capture files, so simulated traffic can be
// inspected with Wireshark/tshark.
//
// Format (draft-ietf-opsawg-pcap §4-§5; wiki.wireshark.org/Development/
// LibpcapFileFormat): a 24-octet file header
//   magic u32 | version_major u16 = 2 | version_minor u16 = 4 | thiszone i32 = 0 |
//   sigfigs u32 = 0 | snaplen u32 | linktype u32
// then per packet a 16-octet record header
//   ts_sec u32 | ts_frac u32 | incl_len u32 | orig_len u32
// followed by incl_len octets of packet data.
//
// Choices:
// - Nanosecond magic 0xA1B23C4D: swarmnet::Time counts nanoseconds, so every
//   timestamp is written exactly; with the microsecond magic, 802.11 timing
//   (slot 9 or 20 µs, SIFS 10 or 16 µs, preamble and symbol boundaries in
//   fractions of a µs) would be rounded, and distinct events could show the
//   same time. libpcap >= 1.5 and Wireshark/tshark read it.
// - Little-endian fields regardless of the host: readers detect the byte
//   order from the magic, and the same simulation yields byte-identical files
//   on every machine (reproducibility, diffable golden files).
#pragma once

#include <cstdint>
#include <cstdio>
#include <memory>
#include <span>
#include <string>

#include "swarmnet/core/time.h"

namespace swarmnet {

// Link-layer header types (tcpdump.org/linktypes.html).
inline constexpr uint32_t kLinkTypeEthernet = 1;
inline constexpr uint32_t kLinkTypeIeee80211 = 105;          // 802.11 MAC frame, no PHY header
inline constexpr uint32_t kLinkTypeIeee80211Radiotap = 127;  // radiotap header + 802.11 frame

class PcapWriter {
 public:
  static constexpr uint32_t kMagicNanoseconds = 0xA1B23C4D;
  static constexpr uint32_t kSnapLen = 65535;
  static constexpr size_t kFileHeaderLen = 24;
  static constexpr size_t kRecordHeaderLen = 16;

  // Creates (truncates) `path` and writes the file header. On failure returns
  // nullptr and, if `error` is not null, stores a message naming the path.
  static std::unique_ptr<PcapWriter> Open(const std::string& path, uint32_t linktype,
                                          std::string* error);

  PcapWriter(const PcapWriter&) = delete;
  PcapWriter& operator=(const PcapWriter&) = delete;
  ~PcapWriter();  // flushes and closes

  // Appends one packet captured at `t` (t >= 0; pcap timestamps are unsigned
  // seconds since the epoch, here since the start of the simulation). Packets
  // longer than kSnapLen are cut to it, with orig_len the full length.
  // Throws std::out_of_range for negative times or times past 2^32 s.
  void Write(Time t, std::span<const uint8_t> bytes);
  // Pushes buffered records to the file.
  void Flush();

  // False once a write to the file has failed (disk full, ...).
  bool Ok() const { return ok_; }
  const std::string& Path() const { return path_; }

 private:
  PcapWriter(std::FILE* file, std::string path);
  void Put(std::span<const uint8_t> bytes);

  std::FILE* file_;
  std::string path_;
  bool ok_ = true;
};

}  // namespace swarmnet
