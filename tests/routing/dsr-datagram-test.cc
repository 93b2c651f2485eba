// The one parse of an IPv4-carried DSR datagram (routing/src/dsr/dsr-datagram.h)
// that forwarding, route maintenance, overhearing and delivery share.
#include "dsr/dsr-datagram.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "swarmnet/core/packet.h"
#include "swarmnet/routing/wire/dsr-header.h"
#include "swarmnet/routing/wire/ipv4.h"

namespace swarmnet {
namespace {

Ipv4Address DatagramNode(uint8_t n) { return Ipv4Address(10, 0, 0, n); }

// A data packet from node 1 to node 4 over 2 and 3: an Ack Request ahead of
// the Source Route, then 8 octets of UDP-to-be.
wire::DsrHeaderRepr DataHeader() {
  return {.next_header = wire::ip_protocol::kUdp,
          .options = {wire::DsrAckRequestRepr{.identification = 5},
                      wire::DsrSourceRouteRepr{.segments_left = 2,
                                               .addresses = {DatagramNode(2), DatagramNode(3)}}}};
}

wire::Ipv4Repr IpFor(const wire::DsrHeaderRepr& dsr, size_t payload, uint8_t protocol = 48) {
  return {.src = DatagramNode(1),
          .dst = DatagramNode(4),
          .protocol = protocol,
          .ttl = 9,
          .identification = 77,
          .payload_len = static_cast<uint16_t>(dsr.BufferLen() + payload)};
}

// IPv4 header + DSR header + `payload` zero octets, emitted as a stack would.
Packet DsrPacket(const wire::Ipv4Repr& ip, const wire::DsrHeaderRepr& dsr, size_t payload) {
  Packet p(payload);
  dsr.Emit(p.Prepend(dsr.BufferLen()));
  ip.Emit(p.Prepend(wire::Ipv4Repr::kHeaderLen));
  return p;
}

TEST(DsrDatagramTest, ParsesIpAndDsrOnce) {
  const auto dsr = DataHeader();
  const auto ip = IpFor(dsr, 8);
  const Packet p = DsrPacket(ip, dsr, 8);
  auto d = DsrDatagram::Parse(p, wire::ChecksumMode::kVerify);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->ip, ip);
  EXPECT_EQ(d->header, dsr);
  EXPECT_EQ(d->ip_header_len, 20u);
  EXPECT_EQ(d->dsr_header_len, dsr.BufferLen());
  EXPECT_EQ(d->PayloadOffset(), p.Size() - 8);
  EXPECT_FALSE(d->IsControl());
  ASSERT_NE(d->SourceRoute(), nullptr);
  EXPECT_EQ(d->SourceRoute()->segments_left, 2);
  // The Source Route follows the 4-octet fixed part and the 4-octet Ack Request.
  ASSERT_TRUE(d->source_route_at);
  EXPECT_EQ(*d->source_route_at, 20u + 4 + 4);
  EXPECT_EQ(p.Bytes()[*d->source_route_at], wire::dsr_option_type::kSourceRoute);
}

TEST(DsrDatagramTest, SourceRouteOffsetIsWhereARelayRewrites) {
  const auto dsr = DataHeader();
  Packet p = DsrPacket(IpFor(dsr, 8), dsr, 8);
  auto d = DsrDatagram::Parse(p, wire::ChecksumMode::kVerify);
  ASSERT_TRUE(d);
  // What DsrRouting::Forward does with it.
  auto option = wire::DsrOptionMutView::Check(p.MutableBytes().subspan(*d->source_route_at));
  ASSERT_TRUE(option);
  auto sr = wire::DsrSourceRouteMutView::Check(*option);
  ASSERT_TRUE(sr);
  ASSERT_TRUE(sr->DecrementSegmentsLeft());
  auto again = DsrDatagram::Parse(p, wire::ChecksumMode::kVerify);  // IP header untouched
  ASSERT_TRUE(again);
  EXPECT_EQ(again->SourceRoute()->segments_left, 1);
}

TEST(DsrDatagramTest, PayloadParseAfterTheIpLayer) {
  const auto dsr = DataHeader();
  const auto ip = IpFor(dsr, 8);
  Packet p = DsrPacket(ip, dsr, 8);
  p.RemoveFront(wire::Ipv4Repr::kHeaderLen);  // as Ipv4 hands it to protocol 48
  auto d = DsrDatagram::ParsePayload(p, ip);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->ip, ip);
  EXPECT_EQ(d->header, dsr);
  EXPECT_EQ(d->ip_header_len, 0u);
  EXPECT_EQ(d->PayloadOffset(), dsr.BufferLen());
  EXPECT_EQ(*d->source_route_at, 4u + 4);
}

TEST(DsrDatagramTest, ControlPacketWithoutSourceRoute) {
  const wire::DsrHeaderRepr dsr{
      .options = {wire::DsrRouteRequestRepr{.identification = 3, .target = DatagramNode(4)}}};
  auto ip = IpFor(dsr, 0);
  ip.dst = Ipv4Address::Broadcast();
  auto d = DsrDatagram::Parse(DsrPacket(ip, dsr, 0), wire::ChecksumMode::kVerify);
  ASSERT_TRUE(d);
  EXPECT_TRUE(d->IsControl());
  EXPECT_EQ(d->SourceRoute(), nullptr);
  EXPECT_FALSE(d->source_route_at);
  EXPECT_EQ(d->PayloadOffset(), 20 + dsr.BufferLen());
}

TEST(DsrDatagramTest, NotDsr) {
  const auto dsr = DataHeader();
  const Packet udp = DsrPacket(IpFor(dsr, 8, wire::ip_protocol::kUdp), dsr, 8);
  auto d = DsrDatagram::Parse(udp, wire::ChecksumMode::kVerify);
  ASSERT_FALSE(d);
  EXPECT_EQ(d.error(), DsrDatagramError::kNotDsr);
}

TEST(DsrDatagramTest, TruncatedOrCorrupted) {
  const auto dsr = DataHeader();
  const Packet good = DsrPacket(IpFor(dsr, 8), dsr, 8);
  auto error = [](const Packet& p, wire::ChecksumMode mode = wire::ChecksumMode::kVerify) {
    auto d = DsrDatagram::Parse(p, mode);
    EXPECT_FALSE(d);
    return d ? DsrDatagramError::kNotDsr : d.error();
  };
  // Shorter than the IPv4 header, or than its Total Length.
  Packet short_ip = good;
  short_ip.RemoveBack(good.Size() - 19);
  EXPECT_EQ(error(short_ip), DsrDatagramError::kBadIpv4);
  Packet short_total = good;
  short_total.RemoveBack(1);
  EXPECT_EQ(error(short_total), DsrDatagramError::kBadIpv4);
  // A bad IPv4 checksum fails only when verified.
  Packet bad_sum = good;
  bad_sum.MutableBytes()[wire::ipv4_field::kTtl] ^= 1;
  EXPECT_EQ(error(bad_sum), DsrDatagramError::kBadIpv4);
  EXPECT_TRUE(DsrDatagram::Parse(bad_sum, wire::ChecksumMode::kIgnore));
  // A sound IPv4 header around a DSR header cut short: its Payload Length
  // runs past the datagram.
  const size_t cut = 6;
  auto ip = IpFor(dsr, 0);
  ip.payload_len = static_cast<uint16_t>(dsr.BufferLen() - cut);
  Packet short_dsr = DsrPacket(ip, dsr, 0);
  short_dsr.RemoveBack(cut);
  EXPECT_EQ(error(short_dsr), DsrDatagramError::kBadDsr);
  // Framing sound but an option malformed: Segs Left 3 with 2 addresses.
  Packet bad_option = good;
  auto d = DsrDatagram::Parse(good, wire::ChecksumMode::kVerify);
  ASSERT_TRUE(d);
  wire::DsrSourceRouteMutView::Check(
      *wire::DsrOptionMutView::Check(bad_option.MutableBytes().subspan(*d->source_route_at)))
      ->SetSegmentsLeft(3);
  EXPECT_EQ(error(bad_option), DsrDatagramError::kBadDsr);
  // The payload parse reports a cut DSR header the same way.
  Packet payload = short_dsr;
  payload.RemoveFront(wire::Ipv4Repr::kHeaderLen);
  auto p = DsrDatagram::ParsePayload(payload, ip);
  ASSERT_FALSE(p);
  EXPECT_EQ(p.error(), DsrDatagramError::kBadDsr);
  EXPECT_EQ(DsrDatagram::ParsePayload(Packet(), ip).error(), DsrDatagramError::kBadDsr);
}

}  // namespace
}  // namespace swarmnet
