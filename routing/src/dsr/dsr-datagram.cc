#include "dsr-datagram.h"

namespace swarmnet {
namespace {

// The DSR part, `bytes` from the DSR header on; `at` is where those bytes
// start in the packet the caller parsed.
Result<DsrDatagram, DsrDatagramError> ParseDsr(std::span<const uint8_t> bytes, size_t at,
                                               const wire::Ipv4Repr& ip) {
  auto view = wire::DsrHeaderView::Check(bytes);
  if (!view) return Unexpected{DsrDatagramError::kBadDsr};
  auto header = wire::DsrHeaderRepr::Parse(*view);
  if (!header) return Unexpected{DsrDatagramError::kBadDsr};
  DsrDatagram d;
  d.ip = ip;
  d.header = std::move(*header);
  d.ip_header_len = at;
  d.dsr_header_len = view->HeaderLen();
  size_t offset = at + wire::DsrHeaderView::kFixedLen;
  for (const wire::DsrOptionView o : view->Options()) {
    if (o.Type() == wire::dsr_option_type::kSourceRoute) {
      d.source_route_at = offset;
      break;
    }
    offset += o.Size();
  }
  return d;
}

}  // namespace

Result<DsrDatagram, DsrDatagramError> DsrDatagram::Parse(const Packet& datagram,
                                                         wire::ChecksumMode mode) {
  auto view = wire::Ipv4View::Check(datagram.Bytes());
  if (!view) return Unexpected{DsrDatagramError::kBadIpv4};
  // Before the checksum: a listener skips the packets that are not DSR cheaply.
  if (view->Protocol() != wire::ip_protocol::kDsr) return Unexpected{DsrDatagramError::kNotDsr};
  auto ip = wire::Ipv4Repr::Parse(*view, mode);
  if (!ip) return Unexpected{DsrDatagramError::kBadIpv4};
  return ParseDsr(datagram.Bytes().subspan(view->HeaderLen()), view->HeaderLen(), *ip);
}

Result<DsrDatagram, DsrDatagramError> DsrDatagram::ParsePayload(const Packet& payload,
                                                                const wire::Ipv4Repr& ip) {
  return ParseDsr(payload.Bytes(), 0, ip);
}

}  // namespace swarmnet
