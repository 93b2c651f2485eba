#include "dsr-source-route.h"

#include <algorithm>

namespace swarmnet {

DsrRoute FullRoute(Ipv4Address ip_src, Ipv4Address ip_dst, const wire::DsrSourceRouteRepr& sr) {
  DsrRoute r;
  r.reserve(sr.addresses.size() + 2);
  if (sr.salvage == 0) r.push_back(ip_src);
  r.insert(r.end(), sr.addresses.begin(), sr.addresses.end());
  r.push_back(ip_dst);
  return r;
}

size_t ReceiverIndex(const wire::DsrSourceRouteRepr& sr) {
  const size_t n = sr.addresses.size();
  // Parse guarantees segments_left <= n.
  return sr.salvage == 0 ? n - sr.segments_left + 1 : n - sr.segments_left;
}

wire::DsrSourceRouteRepr MakeSourceRoute(const DsrRoute& route, uint8_t salvage) {
  wire::DsrSourceRouteRepr sr;
  sr.salvage = salvage;
  if (salvage == 0) {
    sr.addresses.assign(route.begin() + 1, route.end() - 1);
    sr.segments_left = static_cast<uint8_t>(sr.addresses.size());
  } else {
    sr.addresses.assign(route.begin(), route.end() - 1);
    sr.segments_left = static_cast<uint8_t>(sr.addresses.size() - 1);
  }
  return sr;
}

std::optional<size_t> IndexOf(const DsrRoute& route, Ipv4Address node) {
  auto it = std::find(route.begin(), route.end(), node);
  if (it == route.end()) return std::nullopt;
  return static_cast<size_t>(it - route.begin());
}

DsrRoute Suffix(const DsrRoute& route, size_t from) {
  return DsrRoute(route.begin() + from, route.end());
}

DsrRoute ReversedPrefix(const DsrRoute& route, size_t to) {
  return DsrRoute(std::make_reverse_iterator(route.begin() + to + 1), route.rend());
}

}  // namespace swarmnet
