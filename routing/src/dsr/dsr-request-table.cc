#include "swarmnet/routing/dsr/dsr-request-table.h"

#include <algorithm>

namespace swarmnet {

DsrRequestTable::DsrRequestTable(const DsrConfig& config, uint16_t first_identification)
    : config_(config), next_id_(first_identification) {
  config_.Validate();
}

Time DsrRequestTable::TimeoutAfter(uint32_t sent_before) const {
  // sent_before == 0: the request about to go is the non-propagating one.
  if (sent_before == 0) return config_.nonprop_request_timeout;
  // k-th propagating request (k = sent_before, from 1): RequestPeriod *
  // 2^(k-1), capped. Doubling stops at the cap, so no overflow.
  Time t = config_.request_period;
  for (uint32_t k = 1; k < sent_before && t < config_.max_request_period; ++k) t = t * 2;
  return std::min(t, config_.max_request_period);
}

uint8_t DsrRequestTable::NextHopLimit(Ipv4Address target) const {
  return RequestsSent(target) == 0 ? uint8_t{1} : config_.discovery_hop_limit;
}

Time DsrRequestTable::NextTimeout(Ipv4Address target) const {
  return TimeoutAfter(RequestsSent(target));
}

Time DsrRequestTable::OnRequestSent(Ipv4Address target, Time now) {
  auto it = discoveries_.find(target);
  if (it == discoveries_.end()) {
    // Bound the table (RequestTableSize nodes, §4.3): forget the discovery
    // idle the longest.
    if (discoveries_.size() >= config_.request_table_size) {
      auto oldest = std::min_element(
          discoveries_.begin(), discoveries_.end(),
          [](const auto& x, const auto& y) { return x.second.last_sent < y.second.last_sent; });
      discoveries_.erase(oldest);
    }
    it = discoveries_.emplace(target, Discovery{}).first;
  }
  Discovery& d = it->second;
  d.timeout = TimeoutAfter(d.sent);
  d.last_sent = now;
  ++d.sent;
  return d.timeout;
}

std::optional<Time> DsrRequestTable::RetryAt(Ipv4Address target) const {
  auto it = discoveries_.find(target);
  if (it == discoveries_.end()) return std::nullopt;
  return it->second.last_sent + it->second.timeout;
}

uint32_t DsrRequestTable::RequestsSent(Ipv4Address target) const {
  auto it = discoveries_.find(target);
  return it == discoveries_.end() ? 0 : it->second.sent;
}

bool DsrRequestTable::ShouldGiveUp(Ipv4Address target) const {
  // 1 initial (non-propagating) request + max_request_rexmt retransmissions.
  return RequestsSent(target) >= uint64_t{config_.max_request_rexmt} + 1;
}

void DsrRequestTable::Reset(Ipv4Address target) { discoveries_.erase(target); }

bool DsrRequestTable::SeenBefore(Ipv4Address initiator, uint16_t identification,
                                 Ipv4Address target) {
  auto it = initiators_.find(initiator);
  if (it == initiators_.end()) {
    if (initiators_.size() >= config_.request_table_size) {
      initiators_.erase(lru_.back());
      lru_.pop_back();
    }
    lru_.push_front(initiator);
    it = initiators_.emplace(initiator, Initiator{{}, 0, lru_.begin()}).first;
  } else {
    lru_.splice(lru_.begin(), lru_, it->second.lru);
  }
  Initiator& in = it->second;
  const std::pair<uint16_t, Ipv4Address> key{identification, target};
  if (std::find(in.seen.begin(), in.seen.end(), key) != in.seen.end()) return true;
  if (in.seen.size() < config_.request_table_ids) {
    in.seen.push_back(key);
  } else {  // full: the oldest pair is the one at `next`
    in.seen[in.next] = key;
    in.next = (in.next + 1) % in.seen.size();
  }
  return false;
}

}  // namespace swarmnet
