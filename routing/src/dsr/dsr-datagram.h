// One parse of a DSR packet (RFC 4728 §6.1: the DSR Options header follows
// the IPv4 header as protocol 48), shared by the four places that receive
// one: forwarding (dsr-forwarding.cc), route maintenance on a link failure
// (dsr-maintenance.cc), promiscuous listening (dsr-overhearing.cc) and local
// delivery (dsr-routing.cc). Internal to the routing module.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>

#include "swarmnet/core/packet.h"
#include "swarmnet/core/result.h"
#include "swarmnet/routing/wire/dsr-header.h"
#include "swarmnet/routing/wire/ipv4.h"

namespace swarmnet {

// Why a packet is not a DSR datagram the protocol can use. Callers decide
// which of these is a drop to count (a malformed DSR header is; a packet that
// was never DSR is not).
enum class DsrDatagramError : uint8_t {
  kBadIpv4,  // the IPv4 header fails its check or its parse
  kNotDsr,   // the IP protocol is not 48
  kBadDsr,   // the DSR Options header, or one of its options, fails
};

struct DsrDatagram {
  wire::Ipv4Repr ip;
  wire::DsrHeaderRepr header;
  size_t ip_header_len = 0;   // octets of IPv4 header parsed (0 for ParsePayload)
  size_t dsr_header_len = 0;  // the DSR Options header: fixed portion and options
  // Where the first Source Route option starts, counted from the first octet
  // parsed; set exactly when header has a Source Route. A relay rewrites its
  // Segments Left there (§8.1.4).
  std::optional<size_t> source_route_at;

  // The first Source Route option, or nullptr.
  const wire::DsrSourceRouteRepr* SourceRoute() const {
    return header.Find<wire::DsrSourceRouteRepr>();
  }
  // True for a packet with options only (Next Header 59: requests, replies,
  // errors), false for one that carries a transport payload.
  bool IsControl() const { return header.next_header == wire::kDsrNoNextHeader; }
  // Octets in front of what the DSR header carries.
  size_t PayloadOffset() const { return ip_header_len + dsr_header_len; }

  // `datagram` starts with the IPv4 header. Its checksum is verified only
  // with ChecksumMode::kVerify. Errors, in the order they are found:
  // kBadIpv4 (IPv4 check), kNotDsr, kBadIpv4 (IPv4 parse), kBadDsr.
  static Result<DsrDatagram, DsrDatagramError> Parse(const Packet& datagram,
                                                     wire::ChecksumMode mode);
  // `payload` starts with the DSR header: the IPv4 layer has parsed the IP
  // header (`ip`) and removed it, as for local delivery. Fails only with
  // kBadDsr.
  static Result<DsrDatagram, DsrDatagramError> ParsePayload(const Packet& payload,
                                                            const wire::Ipv4Repr& ip);
};

}  // namespace swarmnet
