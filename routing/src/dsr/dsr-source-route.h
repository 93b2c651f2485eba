// Reading and writing the hop list of a source-routed DSR packet
// (RFC 4728 §6.7, §8.1.3-§8.1.4).
//
// The IP header keeps the originator and the final destination; the Source
// Route option lists the hops in between, Address[1..n]. Segments Left counts
// the listed hops not yet reached at the moment of transmission, so the
// originator sends with Segments Left = n and each relay decrements it (the
// convention of ns-3's dsr module; RFC 4728 §8.1.4 phrases the same walk as
// "decrement, then Address[n - Segments Left]" from the relay's side).
//
// A salvaged packet (Salvage > 0, §8.3.4) no longer starts at its IP source:
// the salvaging node writes a fresh route from itself, listing itself as
// Address[1] (already visited, so Segments Left = n - 1). The full route of a
// packet is therefore [IP source, Address[1..n], IP destination] when
// Salvage = 0 and [Address[1..n], IP destination] otherwise.
#pragma once

#include <cstddef>
#include <optional>

#include "swarmnet/core/ipv4-address.h"
#include "swarmnet/routing/dsr/dsr-route-cache.h"
#include "swarmnet/routing/wire/dsr-options.h"

namespace swarmnet {

// The whole route the packet follows, both ends included.
DsrRoute FullRoute(Ipv4Address ip_src, Ipv4Address ip_dst, const wire::DsrSourceRouteRepr& sr);

// Index in FullRoute of the node the packet is being transmitted to.
size_t ReceiverIndex(const wire::DsrSourceRouteRepr& sr);

// The option for sending along `route` from route[0] (route has >= 3 nodes:
// a 2-node route needs no Source Route option). `salvage` > 0 marks a salvaged
// packet whose IP source is not route[0].
wire::DsrSourceRouteRepr MakeSourceRoute(const DsrRoute& route, uint8_t salvage = 0);

// Position of `node` in `route`, if present.
std::optional<size_t> IndexOf(const DsrRoute& route, Ipv4Address node);

// route[from..] and reversed route[..to] as new routes.
DsrRoute Suffix(const DsrRoute& route, size_t from);
DsrRoute ReversedPrefix(const DsrRoute& route, size_t to);

}  // namespace swarmnet
