#include "swarmnet/routing/dsr/dsr-config.h"

#include <stdexcept>
#include <string>

#include "swarmnet/core/command-line.h"

namespace swarmnet {

namespace {

void RequirePositive(Time t, const char* field) {
  if (t.IsNegative() || t.IsZero()) {
    throw std::invalid_argument(std::string("DsrConfig.") + field + " must be > 0 s (got " +
                                t.ToString() + ")");
  }
}

void RequireAtLeast(uint64_t value, uint64_t min, const char* field) {
  if (value < min) {
    throw std::invalid_argument(std::string("DsrConfig.") + field + " must be >= " +
                                std::to_string(min) + " (got " + std::to_string(value) + ")");
  }
}

}  // namespace

void DsrConfig::Validate() const {
  RequireAtLeast(discovery_hop_limit, 1, "discovery_hop_limit");
  if (broadcast_jitter.IsNegative()) {
    throw std::invalid_argument("DsrConfig.broadcast_jitter must be >= 0 s (got " +
                                broadcast_jitter.ToString() + ")");
  }
  RequirePositive(route_cache_timeout, "route_cache_timeout");
  RequirePositive(send_buffer_timeout, "send_buffer_timeout");
  RequireAtLeast(request_table_size, 1, "request_table_size");
  RequireAtLeast(request_table_ids, 1, "request_table_ids");
  RequirePositive(request_period, "request_period");
  RequirePositive(max_request_period, "max_request_period");
  if (max_request_period < request_period) {
    throw std::invalid_argument("DsrConfig.max_request_period must be >= request_period (" +
                                request_period.ToString() + "), got " +
                                max_request_period.ToString());
  }
  RequirePositive(nonprop_request_timeout, "nonprop_request_timeout");
  if (grat_reply_holdoff.IsNegative()) {
    throw std::invalid_argument("DsrConfig.grat_reply_holdoff must be >= 0 s (got " +
                                grat_reply_holdoff.ToString() + ")");
  }
  if (max_salvage_count > 15) {
    throw std::invalid_argument(
        "DsrConfig.max_salvage_count must be in [0, 15] (4-bit Salvage field, RFC 4728 §6.7), "
        "got " +
        std::to_string(max_salvage_count));
  }
  if (cached_reply_unit.IsNegative()) {
    throw std::invalid_argument("DsrConfig.cached_reply_unit must be >= 0 s (got " +
                                cached_reply_unit.ToString() + ")");
  }
  RequireAtLeast(send_buffer_capacity, 1, "send_buffer_capacity");
  RequireAtLeast(route_cache_capacity, 1, "route_cache_capacity");
}

void DsrConfig::Bind(CommandLine& cmd, const std::string& prefix) {
  auto add = [&](const char* name, const char* what, auto& field) {
    cmd.Add(prefix + name, std::string("DSR (RFC 4728): ") + what, field);
  };
  add("discovery-hop-limit", "DiscoveryHopLimit, hops of a propagating Route Request",
      discovery_hop_limit);
  add("broadcast-jitter", "BroadcastJitter, max delay before rebroadcasting a Request",
      broadcast_jitter);
  add("route-cache-timeout", "MaxCacheLifeTime, unused routes are forgotten after this",
      route_cache_timeout);
  add("send-buffer-timeout", "SendBufferTimeout, a packet waits this long for a route",
      send_buffer_timeout);
  add("request-table-size", "RequestTableSize, nodes in the Route Request Table",
      request_table_size);
  add("request-table-ids", "RequestTableIds, identifications remembered per initiator",
      request_table_ids);
  add("max-request-rexmt", "MaxRequestRexmt, propagating Requests before giving up",
      max_request_rexmt);
  add("max-request-period", "MaxRequestPeriod, cap of the Request back-off", max_request_period);
  add("request-period", "RequestPeriod, first propagating Request wait", request_period);
  add("nonprop-request-timeout", "NonpropRequestTimeout, wait after the hop-limit-1 Request",
      nonprop_request_timeout);
  add("grat-reply-holdoff", "GratReplyHoldoff, per (source, last hop)", grat_reply_holdoff);
  add("max-salvage-count", "MAX_SALVAGE_COUNT, salvages of one packet", max_salvage_count);
  add("send-buffer-capacity", "packets in the send buffer", send_buffer_capacity);
  add("route-cache-capacity", "routes in the path cache", route_cache_capacity);
  add("promiscuous", "learn routes from overheard packets", promiscuous_listening);
  add("gratuitous-replies", "shorten routes with gratuitous Route Replies", gratuitous_replies);
  add("cached-reply-unit", "H of the cached-reply delay H*(h-1+r)", cached_reply_unit);
  add("gratuitous-errors", "piggyback the last Route Error on the next Request", gratuitous_errors);
}

}  // namespace swarmnet
