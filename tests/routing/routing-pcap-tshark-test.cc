// Cross-check against an independent decoder: write IPv4/UDP and IPv4/DSR
// packets to a pcap file (LINKTYPE_RAW = 101, raw IPv4, per the tcpdump.org
// link-layer header types list) and ARP in an Ethernet frame (LINKTYPE_ETHERNET
// = 1), then let tshark decode them with checksum validation on. Skipped when
// /usr/bin/tshark is not installed.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "swarmnet/core/byte-order.h"
#include "swarmnet/routing/wire/arp.h"
#include "swarmnet/routing/wire/dsr-header.h"
#include "swarmnet/routing/wire/ipv4.h"
#include "swarmnet/routing/wire/udp.h"

namespace swarmnet::wire {
namespace {

constexpr char kTshark[] = "/usr/bin/tshark";

Ipv4Address PcapNode(uint8_t n) { return Ipv4Address(10, 0, 0, n); }

// libpcap file format: 24-byte global header, then per packet a 16-byte record
// header (ts_sec, ts_usec, incl_len, orig_len), all in the writer's byte order
// (little-endian here, magic a1b2c3d4 read back as d4c3b2a1).
void WritePcap(const std::string& path, uint32_t linktype,
               const std::vector<std::vector<uint8_t>>& packets) {
  std::vector<uint8_t> f(24);
  StoreLe32(f.data(), 0xa1b2c3d4);
  StoreLe16(f.data() + 4, 2);
  StoreLe16(f.data() + 6, 4);
  StoreLe32(f.data() + 16, 65535);  // snaplen
  StoreLe32(f.data() + 20, linktype);
  uint32_t t = 0;
  for (const auto& p : packets) {
    uint8_t rec[16];
    StoreLe32(rec, ++t);
    StoreLe32(rec + 4, 0);
    StoreLe32(rec + 8, static_cast<uint32_t>(p.size()));
    StoreLe32(rec + 12, static_cast<uint32_t>(p.size()));
    f.insert(f.end(), rec, rec + 16);
    f.insert(f.end(), p.begin(), p.end());
  }
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(f.data()), static_cast<std::streamsize>(f.size()));
}

std::string RunCommand(const std::string& cmd) {
  std::string output;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) return output;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) output.append(buf, n);
  pclose(pipe);
  return output;
}

std::vector<std::string> Split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::string cur;
  std::istringstream in(s);
  while (std::getline(in, cur, sep)) parts.push_back(cur);
  if (!s.empty() && s.back() == sep) parts.emplace_back();
  return parts;
}

// IPv4 + optional DSR header + optional UDP datagram.
std::vector<uint8_t> Ipv4Bytes(Ipv4Address src, Ipv4Address dst, const DsrHeaderRepr* dsr,
                               const std::string& udp_payload, bool with_udp) {
  const UdpRepr udp{
      .src_port = 4000, .dst_port = 5000, .payload_len = static_cast<uint16_t>(udp_payload.size())};
  const size_t dsr_len = dsr ? dsr->BufferLen() : 0;
  const size_t udp_len = with_udp ? udp.BufferLen() : 0;
  const Ipv4Repr ip{.src = src,
                    .dst = dst,
                    .protocol = dsr ? ip_protocol::kDsr : ip_protocol::kUdp,
                    .ttl = 64,
                    .identification = 0x4242,
                    .payload_len = static_cast<uint16_t>(dsr_len + udp_len)};
  std::vector<uint8_t> p(ip.TotalLen());
  ip.Emit(p);
  if (dsr) dsr->Emit(std::span(p).subspan(20));
  if (with_udp) {
    auto u = std::span(p).subspan(20 + dsr_len);
    std::copy(udp_payload.begin(), udp_payload.end(), u.begin() + 8);
    udp.Emit(u, src, dst);
  }
  return p;
}

TEST(RoutingPcapTsharkTest, TsharkDecodesOurBytes) {
  if (!std::filesystem::exists(kTshark)) GTEST_SKIP() << "tshark not installed";

  const DsrHeaderRepr rreq{
      .options = {DsrRouteRequestRepr{
          .identification = 0x0101, .target = PcapNode(4), .addresses = {PcapNode(2)}}}};
  const DsrHeaderRepr rrep{
      .options = {DsrRouteReplyRepr{.addresses = {PcapNode(2), PcapNode(3), PcapNode(4)}}}};
  const DsrHeaderRepr rerr{
      .options = {DsrRouteErrorRepr{.error_type = DsrRouteErrorRepr::kNodeUnreachable,
                                    .salvage = 1,
                                    .error_source = PcapNode(2),
                                    .error_destination = PcapNode(1),
                                    .unreachable_node = PcapNode(3)}}};
  const DsrHeaderRepr data{
      .next_header = ip_protocol::kUdp,
      .options = {DsrAckRequestRepr{.identification = 0x0033},
                  DsrSourceRouteRepr{
                      .salvage = 2, .segments_left = 2, .addresses = {PcapNode(2), PcapNode(3)}}}};
  const DsrHeaderRepr ack{.options = {DsrAckRepr{.identification = 0x0033,
                                                 .ack_source = PcapNode(2),
                                                 .ack_destination = PcapNode(1)},
                                      DsrPad1Repr{}, DsrPadNRepr{.data_len = 1}}};

  const std::vector<std::vector<uint8_t>> packets = {
      Ipv4Bytes(PcapNode(1), PcapNode(4), nullptr, "hello swarm", true),     // 1 UDP
      Ipv4Bytes(PcapNode(1), Ipv4Address::Broadcast(), &rreq, "", false),    // 2 RREQ
      Ipv4Bytes(PcapNode(4), PcapNode(1), &rrep, "", false),                 // 3 RREP
      Ipv4Bytes(PcapNode(2), PcapNode(1), &rerr, "", false),                 // 4 RERR
      Ipv4Bytes(PcapNode(1), PcapNode(4), &data, "payload over dsr", true),  // 5 AckReq+SR+UDP
      Ipv4Bytes(PcapNode(2), PcapNode(1), &ack, "", false),                  // 6 Ack+Pad1+PadN
  };
  const std::string path = testing::TempDir() + "swarmnet-routing-wire.pcap";
  WritePcap(path, 101, packets);

  const std::string out =
      RunCommand(std::string(kTshark) + " -r " + path +
                 " -o ip.check_checksum:TRUE -o udp.check_checksum:TRUE -T fields -E separator=/t"
                 " -e frame.number -e _ws.malformed -e ip.checksum.status -e udp.checksum.status"
                 " -e dsr.option.type 2>/dev/null");
  const auto lines = Split(out, '\n');
  std::map<int, std::vector<std::string>> rows;
  for (const auto& line : lines) {
    if (line.empty()) continue;
    auto f = Split(line, '\t');
    f.resize(5);
    rows[std::stoi(f[0])] = f;
  }
  ASSERT_EQ(rows.size(), packets.size()) << out;
  // ip/udp checksum.status: 1 = good (Wireshark's PROTO_CHECKSUM_E_GOOD).
  const std::map<int, std::string> expected_dsr_types = {{1, ""},  {2, "1"},      {3, "2"},
                                                         {4, "3"}, {5, "160,96"}, {6, "32,224,0"}};
  for (const auto& [n, f] : rows) {
    SCOPED_TRACE("frame " + std::to_string(n) + ": " + out);
    EXPECT_EQ(f[1], "") << "malformed";
    EXPECT_EQ(f[2], "1") << "IPv4 checksum status";
    if (n == 1 || n == 5) {
      EXPECT_EQ(f[3], "1") << "UDP checksum status";
    }
    EXPECT_EQ(f[4], expected_dsr_types.at(n)) << "DSR option types";
  }

  // Field values, to catch a field that decodes but lands in the wrong place.
  const std::string detail = RunCommand(
      std::string(kTshark) + " -r " + path +
      " -T fields -E separator=/t -E occurrence=a -e dsr.option.rreq.id"
      " -e dsr.option.rreq.targetaddress -e dsr.option.rrep.address"
      " -e dsr.option.err.unreachablenode -e dsr.option.err.salvage"
      " -e dsr.option.srcrt.segsleft -e dsr.option.srcrt.salvage -e dsr.option.ack.source"
      " -e udp.length 2>/dev/null");
  const auto dl = Split(detail, '\n');
  ASSERT_GE(dl.size(), 6u) << detail;
  auto field = [&](int frame, int col) {
    auto f = Split(dl[static_cast<size_t>(frame - 1)], '\t');
    f.resize(9);
    return f[static_cast<size_t>(col)];
  };
  EXPECT_EQ(field(2, 0), "0x0101") << detail;  // BASE_HEX_DEC prints hex first
  EXPECT_EQ(field(2, 1), "10.0.0.4");
  EXPECT_EQ(field(3, 2), "10.0.0.2,10.0.0.3,10.0.0.4");
  EXPECT_EQ(field(4, 3), "10.0.0.3");
  EXPECT_EQ(field(4, 4), "0x01");
  EXPECT_EQ(field(5, 5), "2");
  EXPECT_EQ(field(5, 6), "0x02");
  EXPECT_EQ(field(6, 7), "10.0.0.2");
  EXPECT_EQ(field(5, 8), std::to_string(8 + 16));

  // ARP in Ethernet II frames (dst, src, EtherType 0x0806).
  const ArpRepr request{.operation = ArpOperation::kRequest,
                        .sender_hw = Mac48Address::FromNodeIndex(0),
                        .sender_ip = PcapNode(1),
                        .target_ip = PcapNode(2)};
  const ArpRepr reply{.operation = ArpOperation::kReply,
                      .sender_hw = Mac48Address::FromNodeIndex(1),
                      .sender_ip = PcapNode(2),
                      .target_hw = Mac48Address::FromNodeIndex(0),
                      .target_ip = PcapNode(1)};
  std::vector<std::vector<uint8_t>> frames;
  for (const ArpRepr* a : {&request, &reply}) {
    std::vector<uint8_t> f(14 + 28);
    (a == &request ? Mac48Address::Broadcast() : a->target_hw).CopyTo(f.data());
    a->sender_hw.CopyTo(f.data() + 6);
    StoreBe16(f.data() + 12, ether_type::kArp);
    a->Emit(std::span(f).subspan(14));
    frames.push_back(f);
  }
  const std::string arp_path = testing::TempDir() + "swarmnet-routing-arp.pcap";
  WritePcap(arp_path, 1, frames);
  const std::string arp_out =
      RunCommand(std::string(kTshark) + " -r " + arp_path +
                 " -T fields -E separator=/t -e _ws.malformed -e arp.opcode -e arp.src.proto_ipv4"
                 " -e arp.dst.proto_ipv4 -e arp.src.hw_mac 2>/dev/null");
  EXPECT_EQ(arp_out,
            "\t1\t10.0.0.1\t10.0.0.2\t00:00:00:00:00:01\n"
            "\t2\t10.0.0.2\t10.0.0.1\t00:00:00:00:00:02\n");
}

}  // namespace
}  // namespace swarmnet::wire
