// Cross-checks swarmnet's 802.11 encodings with an independent decoder:
// Wireshark's tshark reads pcap files of every frame kind, in DLT 105 (802.11
// with FCS) and DLT 127 (radiotap), and must agree on type/subtype,
// addresses, durations, the radiotap fields and FCS validity. Skipped when
// tshark is not installed.
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "swarmnet/core/mac48-address.h"
#include "swarmnet/core/pcap-writer.h"
#include "swarmnet/wifi/wire/fcs.h"
#include "swarmnet/wifi/wire/ieee80211-header.h"
#include "swarmnet/wifi/wire/llc-snap.h"
#include "swarmnet/wifi/wire/mpdu.h"
#include "swarmnet/wifi/wire/radiotap.h"

namespace swarmnet::wire {
namespace {

using Bytes = std::vector<uint8_t>;

bool HaveTshark() { return std::system("tshark --version >/dev/null 2>&1") == 0; }

class TempFile {
 public:
  explicit TempFile(const char* tag) {
    std::string name = std::string("/tmp/swarmnet-") + tag + "-XXXXXX";
    std::vector<char> buf(name.begin(), name.end());
    buf.push_back('\0');
    const int fd = mkstemp(buf.data());
    if (fd < 0) throw std::runtime_error("mkstemp failed");
    close(fd);
    path_ = buf.data();
  }
  ~TempFile() { std::remove(path_.c_str()); }
  const std::string& Path() const { return path_; }

 private:
  std::string path_;
};

// Runs a shell command and returns its stdout; fails the test on a non-zero
// exit status.
std::string RunCommand(const std::string& cmd) {
  std::FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) {
    ADD_FAILURE() << "popen failed: " << cmd;
    return {};
  }
  std::string out;
  std::array<char, 4096> buf{};
  size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
  const int status = pclose(p);
  EXPECT_EQ(status, 0) << cmd;
  return out;
}

std::vector<std::vector<std::string>> SplitRows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::vector<std::string> cells;
    size_t start = 0;
    for (;;) {
      const size_t tab = line.find('\t', start);
      cells.push_back(
          line.substr(start, tab == std::string::npos ? std::string::npos : tab - start));
      if (tab == std::string::npos) break;
      start = tab + 1;
    }
    rows.push_back(cells);
  }
  return rows;
}

struct Sample {
  Ieee80211HeaderRepr header;
  Bytes body;
  const char* type_subtype;  // as tshark prints wlan.fc.type_subtype
};

std::vector<Sample> Samples() {
  const Mac48Address a = Mac48Address::FromNodeIndex(0);
  const Mac48Address b = Mac48Address::FromNodeIndex(1);
  const Mac48Address bssid({0x02, 0x11, 0x22, 0x33, 0x44, 0x55});
  Bytes body(LlcSnapView::kLen);
  LlcSnapRepr{kEtherTypeLocalExperimental1}.Emit(body);
  for (uint8_t x : {0x01, 0x02, 0x03, 0x04, 0x05}) body.push_back(x);
  // Table 9-1 codes, as tshark combines them: type << 4 | subtype.
  return {
      {Ieee80211HeaderRepr::Rts(b, a, 1000), {}, "0x001b"},
      {Ieee80211HeaderRepr::Cts(a, 700), {}, "0x001c"},
      {Ieee80211HeaderRepr::Data(b, a, bssid, 1234, 44), body, "0x0020"},
      {Ieee80211HeaderRepr::Ack(a, 0), {}, "0x001d"},
  };
}

constexpr const char* kTshark =
    "tshark -n -r '%s' -o wlan.check_fcs:TRUE -o wlan.check_checksum:TRUE -T fields "
    "-E separator=/t -E occurrence=a -E aggregator=, "
    "-e frame.number -e wlan.fc.type_subtype -e _ws.malformed -e _ws.expert.message "
    "-e wlan.fcs.status -e wlan.ra -e wlan.ta -e wlan.duration -e llc.type %s 2>/dev/null";

std::string TsharkCommand(const std::string& path, const std::string& extra_fields = "") {
  std::vector<char> buf(1024);
  std::snprintf(buf.data(), buf.size(), kTshark, path.c_str(), extra_fields.c_str());
  return buf.data();
}

TEST(WifiPcapTsharkTest, Dlt105WithFcsDecodesCleanly) {
  if (!HaveTshark()) GTEST_SKIP() << "tshark not installed";
  TempFile tmp("dlt105");
  const auto samples = Samples();
  {
    std::string error;
    auto w = PcapWriter::Open(tmp.Path(), kLinkTypeIeee80211, &error);
    ASSERT_NE(w, nullptr) << error;
    for (size_t i = 0; i < samples.size(); ++i) {
      w->Write(MicroSeconds(int64_t(100 * i)),
               EmitMpdu(samples[i].header, samples[i].body, FcsMode::kPresent));
    }
  }
  const auto rows = SplitRows(RunCommand(TsharkCommand(tmp.Path())));
  ASSERT_EQ(rows.size(), samples.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    const auto& h = samples[i].header;
    ASSERT_GE(r.size(), 9u);
    EXPECT_EQ(r[0], std::to_string(i + 1));
    EXPECT_EQ(r[1], samples[i].type_subtype) << "frame " << i + 1;
    EXPECT_EQ(r[2], "") << "malformed frame " << i + 1;
    EXPECT_EQ(r[3], "") << "expert info on frame " << i + 1;
    EXPECT_EQ(r[4], "1") << "FCS status of frame " << i + 1;  // 1 = good
    EXPECT_EQ(r[5], h.addr1.ToString());
    if (HasAddr2(h.kind)) {
      EXPECT_EQ(r[6], h.addr2.ToString());
    }
    EXPECT_EQ(r[7], std::to_string(h.duration_us));
    if (h.kind == FrameKind::kData) {
      EXPECT_EQ(r[8], "0x88b5");
    }
  }
}

TEST(WifiPcapTsharkTest, DetectsCorruptedFcs) {
  // The negative control: the same check must flag a flipped bit.
  if (!HaveTshark()) GTEST_SKIP() << "tshark not installed";
  TempFile tmp("badfcs");
  {
    auto w = PcapWriter::Open(tmp.Path(), kLinkTypeIeee80211, nullptr);
    ASSERT_NE(w, nullptr);
    Bytes f = EmitMpdu(Ieee80211HeaderRepr::Ack(Mac48Address::FromNodeIndex(3), 0), {},
                       FcsMode::kPresent);
    f[5] ^= 0x10;
    w->Write(MicroSeconds(1), f);
  }
  const auto rows = SplitRows(RunCommand(TsharkCommand(tmp.Path())));
  ASSERT_EQ(rows.size(), 1u);
  ASSERT_GE(rows[0].size(), 5u);
  EXPECT_EQ(rows[0][4], "0");  // 0 = bad
  EXPECT_NE(rows[0][3], "");   // and an expert message about it
}

TEST(WifiPcapTsharkTest, RadiotapDecodesCleanly) {
  if (!HaveTshark()) GTEST_SKIP() << "tshark not installed";
  TempFile tmp("dlt127");
  const auto samples = Samples();
  RadiotapRepr rt;
  rt.tsft_us = 123456789;
  rt.flags = kRadiotapFlagFcs;
  rt.rate_500kbps = 22;  // 11 Mbit/s
  rt.channel = RadiotapChannel::For(2437, RadiotapModulation::kCck);
  rt.antenna_signal_dbm = -61;
  rt.antenna_noise_dbm = -96;
  {
    auto w = PcapWriter::Open(tmp.Path(), kLinkTypeIeee80211Radiotap, nullptr);
    ASSERT_NE(w, nullptr);
    for (size_t i = 0; i < samples.size(); ++i) {
      const Bytes mpdu = EmitMpdu(samples[i].header, samples[i].body, FcsMode::kPresent);
      Bytes rec(rt.BufferLen());
      rt.Emit(rec);
      rec.insert(rec.end(), mpdu.begin(), mpdu.end());
      w->Write(MicroSeconds(int64_t(100 * i)), rec);
    }
  }
  const auto rows = SplitRows(
      RunCommand(TsharkCommand(tmp.Path(),
                               "-e radiotap.length -e radiotap.flags.fcs -e radiotap.datarate "
                               "-e radiotap.channel.freq -e radiotap.channel.flags.cck "
                               "-e radiotap.channel.flags.2ghz -e radiotap.dbm_antsignal "
                               "-e radiotap.dbm_antnoise -e radiotap.mactime")));
  ASSERT_EQ(rows.size(), samples.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    ASSERT_GE(r.size(), 18u);
    EXPECT_EQ(r[1], samples[i].type_subtype) << "frame " << i + 1;
    EXPECT_EQ(r[2], "") << "malformed frame " << i + 1;
    EXPECT_EQ(r[3], "") << "expert info on frame " << i + 1;
    EXPECT_EQ(r[4], "1") << "FCS status of frame " << i + 1;
    EXPECT_EQ(r[9], std::to_string(rt.BufferLen()));
    EXPECT_EQ(r[10], "1");     // FCS at end
    EXPECT_EQ(r[11], "11");    // Mb/s
    EXPECT_EQ(r[12], "2437");  // MHz
    EXPECT_EQ(r[13], "1");     // CCK
    EXPECT_EQ(r[14], "1");     // 2 GHz
    EXPECT_EQ(r[15], "-61");
    EXPECT_EQ(r[16], "-96");
    EXPECT_EQ(r[17], "123456789");
  }
}

}  // namespace
}  // namespace swarmnet::wire
