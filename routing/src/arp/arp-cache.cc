#include "swarmnet/routing/arp/arp-cache.h"

namespace swarmnet {

namespace {
bool Expired(const ArpCache::Entry& e, Time now) {
  return e.state != ArpState::kWaitReply && now >= e.expires;
}
}  // namespace

const ArpCache::Entry* ArpCache::Find(Ipv4Address ip, Time now) const {
  auto it = entries_.find(ip);
  if (it == entries_.end() || Expired(it->second, now)) return nullptr;
  return &it->second;
}

std::optional<Mac48Address> ArpCache::LookupAlive(Ipv4Address ip, Time now) const {
  const Entry* e = Find(ip, now);
  if (e == nullptr || e->state != ArpState::kAlive) return std::nullopt;
  return e->mac;
}

ArpCache::Queued ArpCache::Enqueue(Ipv4Address ip, Packet datagram, Time now) {
  auto it = entries_.find(ip);
  if (it != entries_.end() && Expired(it->second, now)) {
    entries_.erase(it);
    it = entries_.end();
  }
  if (it == entries_.end()) {
    Entry e;
    e.state = ArpState::kWaitReply;
    e.expires = now + config_.wait_reply_timeout;
    e.pending.push_back(std::move(datagram));
    entries_.emplace(ip, std::move(e));
    return Queued::kNewRequest;
  }
  Entry& e = it->second;
  if (e.state == ArpState::kDead) return Queued::kDead;
  // (kAlive entries are the caller's fast path; treat one as waiting anyway.)
  // RFC 1122 §2.3.2.2: "SHOULD save (at least one) packet"; ns-3 keeps up to
  // PendingQueueSize and drops the newest beyond that.
  if (e.pending.size() >= config_.pending_queue_size) return Queued::kQueueFull;
  e.pending.push_back(std::move(datagram));
  return Queued::kWaiting;
}

std::vector<Packet> ArpCache::Learn(Ipv4Address ip, Mac48Address mac, Time now) {
  Entry& e = entries_[ip];
  std::vector<Packet> released = std::move(e.pending);
  e.pending = {};  // (moved from: make it empty, holding nothing)
  e.state = ArpState::kAlive;
  e.mac = mac;
  e.retries = 0;
  e.expires = now + config_.alive_timeout;
  return released;
}

bool ArpCache::Update(Ipv4Address ip, Mac48Address mac, Time now, std::vector<Packet>* released) {
  auto it = entries_.find(ip);
  if (it == entries_.end()) return false;
  std::vector<Packet> r = Learn(ip, mac, now);
  if (released != nullptr) *released = std::move(r);
  return true;
}

ArpCache::Timeout ArpCache::OnWaitReplyTimeout(Ipv4Address ip, Time now,
                                               std::vector<Packet>* dropped) {
  auto it = entries_.find(ip);
  if (it == entries_.end()) return Timeout::kNone;
  Entry& e = it->second;
  if (e.state != ArpState::kWaitReply || now < e.expires) return Timeout::kNone;
  if (e.retries < config_.max_retries) {
    ++e.retries;
    e.expires = now + config_.wait_reply_timeout;
    return Timeout::kRetry;
  }
  if (dropped != nullptr) *dropped = std::move(e.pending);
  e.pending = {};
  e.state = ArpState::kDead;
  e.expires = now + config_.dead_timeout;
  return Timeout::kGiveUp;
}

}  // namespace swarmnet
