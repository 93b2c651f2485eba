// Relaying source-routed DSR packets (RFC 4728 §8.1.4) and what a node
// learns from the packets it relays or receives (§3.4.1, §8.1.4, §8.2.5).
#include "swarmnet/core/node.h"
#include "swarmnet/core/simulation.h"
#include "swarmnet/routing/dsr/dsr-routing.h"
#include "swarmnet/routing/dsr/dsr-source-route.h"
#include "swarmnet/routing/ipv4/ipv4.h"

namespace swarmnet {

bool DsrRouting::Forward(Packet datagram, const wire::Ipv4Repr& ip) {
  auto ipv = wire::Ipv4View::Check(datagram.Bytes());
  if (!ipv) return false;
  const size_t ip_len = ipv->HeaderLen();
  auto view = wire::DsrHeaderView::Check(datagram.Bytes().subspan(ip_len));
  if (!view) {
    Drop(datagram, DsrDropReason::kMalformed);
    return false;
  }
  auto header = wire::DsrHeaderRepr::Parse(*view);
  if (!header) {
    Drop(datagram, DsrDropReason::kMalformed);
    return false;
  }
  // Where the Source Route option sits in the datagram, to rewrite it there.
  size_t sr_offset = ip_len + wire::DsrHeaderView::kFixedLen;
  bool found = false;
  for (const wire::DsrOptionView o : view->Options()) {
    if (o.Type() == wire::dsr_option_type::kSourceRoute) {
      found = true;
      break;
    }
    sr_offset += o.Size();
  }
  const wire::DsrSourceRouteRepr* sr = header->Find<wire::DsrSourceRouteRepr>();
  if (!found || sr == nullptr || sr->segments_left == 0) {
    Drop(datagram, DsrDropReason::kNotOnRoute);
    return false;
  }
  const DsrRoute r = FullRoute(ip.src, ip.dst, *sr);
  const size_t at = ReceiverIndex(*sr);
  if (r[at] != self_) {
    Drop(datagram, DsrDropReason::kNotOnRoute);
    return false;
  }
  LearnAlong(r, at);
  ProcessControlOptions(*header, ip, /*final_destination=*/false);
  if (ip.ttl <= 1) {
    Drop(datagram, DsrDropReason::kTtlExpired);
    return false;
  }
  // §8.1.4: one more listed hop visited, rewritten in place (the option was
  // checked and parsed above, so its views check again without failing).
  auto option = wire::DsrOptionMutView::Check(datagram.MutableBytes().subspan(sr_offset));
  wire::DsrSourceRouteMutView::Check(*option)->DecrementSegmentsLeft();
  const bool control = header->next_header == wire::kDsrNoNextHeader;
  if (control) {
    ++counters_.control_packets_tx;
    counters_.control_bytes_tx += datagram.Size();
  } else {
    ++counters_.data_forwarded;
    counters_.data_header_bytes_tx += view->HeaderLen();
  }
  if (!ipv4_->Forward(std::move(datagram), r[at + 1], 0)) {
    ++counters_.drops[static_cast<size_t>(DsrDropReason::kTransmitFailed)];
    return false;
  }
  FlushSendBuffer();
  return true;
}

void DsrRouting::LearnAlong(const DsrRoute& r, size_t at) {
  // §8.1.4 / §3.4.1: the rest of the route leads to the destination, and
  // (bidirectional links) the part already travelled, reversed, leads back
  // to the source.
  if (at + 1 < r.size()) Learn(Suffix(r, at));
  if (at > 0) Learn(ReversedPrefix(r, at));
}

void DsrRouting::ProcessControlOptions(const wire::DsrHeaderRepr& header, const wire::Ipv4Repr& ip,
                                       bool final_destination) {
  for (const wire::DsrOptionRepr& o : header.options) {
    if (const auto* rerr = std::get_if<wire::DsrRouteErrorRepr>(&o)) {
      OnRouteError(*rerr, ip);
    } else if (const auto* rrep = std::get_if<wire::DsrRouteReplyRepr>(&o)) {
      if (final_destination && ip.dst == self_) {
        OnRouteReply(*rrep, ip);
      } else {
        // A relay of the Reply learns the returned route from itself on.
        DsrRoute returned;
        returned.push_back(ip.dst);
        returned.insert(returned.end(), rrep->addresses.begin(), rrep->addresses.end());
        if (auto j = IndexOf(returned, self_)) Learn(Suffix(returned, *j));
      }
    }
  }
}

}  // namespace swarmnet
