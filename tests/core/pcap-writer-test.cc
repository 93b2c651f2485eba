#include "swarmnet/core/pcap-writer.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace swarmnet {
namespace {

using Bytes = std::vector<uint8_t>;

// A unique file under /tmp, removed when the test ends.
class TempFile {
 public:
  TempFile() {
    char name[] = "/tmp/swarmnet-pcap-writer-test-XXXXXX";
    const int fd = mkstemp(name);
    if (fd < 0) throw std::runtime_error("mkstemp failed");
    close(fd);
    path_ = name;
  }
  ~TempFile() { std::remove(path_.c_str()); }
  const std::string& Path() const { return path_; }
  Bytes Read() const {
    std::ifstream in(path_, std::ios::binary);
    return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }

 private:
  std::string path_;
};

TEST(PcapWriterTest, FileAndRecordHeadersByteExact) {
  TempFile tmp;
  std::string error;
  {
    auto w = PcapWriter::Open(tmp.Path(), kLinkTypeIeee80211, &error);
    ASSERT_NE(w, nullptr) << error;
    const Bytes pkt = {0xd4, 0x00, 0x01};
    w->Write(Seconds(1) + NanoSeconds(500000007), pkt);
    w->Write(Seconds(4294967295LL) + NanoSeconds(999999999), {});
    w->Flush();
    EXPECT_TRUE(w->Ok());
  }
  // draft-ietf-opsawg-pcap §4 (file header) and §5 (record header), all
  // little-endian here.
  const Bytes expected = {
      0x4d, 0x3c, 0xb2, 0xa1,  // magic 0xA1B23C4D: nanosecond timestamps
      0x02, 0x00, 0x04, 0x00,  // version 2.4
      0x00, 0x00, 0x00, 0x00,  // thiszone (reserved, 0)
      0x00, 0x00, 0x00, 0x00,  // sigfigs (reserved, 0)
      0xff, 0xff, 0x00, 0x00,  // snaplen 65535
      0x69, 0x00, 0x00, 0x00,  // linktype 105 (IEEE 802.11)
      // record 1
      0x01, 0x00, 0x00, 0x00,  // ts_sec 1
      0x07, 0x65, 0xcd, 0x1d,  // ts_nsec 500000007 = 0x1DCD6507
      0x03, 0x00, 0x00, 0x00,  // incl_len 3
      0x03, 0x00, 0x00, 0x00,  // orig_len 3
      0xd4, 0x00, 0x01,        // data
      // record 2: the largest representable time, empty packet
      0xff, 0xff, 0xff, 0xff,  // ts_sec 2^32 - 1
      0xff, 0xc9, 0x9a, 0x3b,  // ts_nsec 999999999 = 0x3B9AC9FF
      0x00, 0x00, 0x00, 0x00,  // incl_len 0
      0x00, 0x00, 0x00, 0x00,  // orig_len 0
  };
  EXPECT_EQ(tmp.Read(), expected);
}

TEST(PcapWriterTest, CutsPacketsToSnapLen) {
  TempFile tmp;
  {
    auto w = PcapWriter::Open(tmp.Path(), kLinkTypeIeee80211Radiotap, nullptr);
    ASSERT_NE(w, nullptr);
    Bytes big(70000);
    for (size_t i = 0; i < big.size(); ++i) big[i] = static_cast<uint8_t>(i);
    w->Write(MicroSeconds(3), big);
  }
  const Bytes file = tmp.Read();
  ASSERT_EQ(file.size(), PcapWriter::kFileHeaderLen + PcapWriter::kRecordHeaderLen + 65535);
  EXPECT_EQ(file[20], 127);  // linktype radiotap
  const uint8_t* rec = file.data() + PcapWriter::kFileHeaderLen;
  EXPECT_EQ(rec[4] | rec[5] << 8, 3000);                     // 3 µs in ns
  EXPECT_EQ(rec[8] | rec[9] << 8 | rec[10] << 16, 65535);    // incl_len
  EXPECT_EQ(rec[12] | rec[13] << 8 | rec[14] << 16, 70000);  // orig_len
  EXPECT_EQ(file.back(), static_cast<uint8_t>(65534));       // last kept octet
}

TEST(PcapWriterTest, ReportsUnopenablePath) {
  std::string error;
  const std::string path = "/nonexistent-swarmnet-dir/trace.pcap";
  EXPECT_EQ(PcapWriter::Open(path, kLinkTypeIeee80211, &error), nullptr);
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_EQ(PcapWriter::Open(path, kLinkTypeIeee80211, nullptr), nullptr);
}

TEST(PcapWriterTest, RejectsTimesPcapCannotHold) {
  TempFile tmp;
  auto w = PcapWriter::Open(tmp.Path(), kLinkTypeIeee80211, nullptr);
  ASSERT_NE(w, nullptr);
  EXPECT_THROW(w->Write(NanoSeconds(-1), {}), std::out_of_range);
  EXPECT_THROW(w->Write(Seconds(int64_t{1} << 32), {}), std::out_of_range);
}

}  // namespace
}  // namespace swarmnet
