// The binary form of a RunRecord that the sweep's worker pool sends from a
// worker to the coordinator (run-record.h). Every struct is walked through a
// structured binding of all its members, so a member added to RunRecord or
// to one of its row types without a line here is a compile error (the
// binding's count no longer matches), not a field silently dropped.
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "swarmnet/experiment/results/run-record.h"

namespace swarmnet::results {
namespace {

// "SWRR" and a format number: bytes from anything else are refused.
constexpr char kMagic[4] = {'S', 'W', 'R', 'R'};
constexpr uint32_t kFormat = 1;

// Each Visit hands every member of one struct, in declaration order, to fn.
// Row is the struct or the const struct, so one function serves both ends.
template <class Row, class F>
void VisitFlow(Row& x, F&& fn) {
  auto& [a, b, c, d, e, f, g] = x;
  fn(a, b, c, d, e, f, g);
}
template <class Row, class F>
void VisitFlowSnapshot(Row& x, F&& fn) {
  auto& [a, b, c, d, e, f] = x;
  fn(a, b, c, d, e, f);
}
template <class Row, class F>
void VisitTrajectoryPoint(Row& x, F&& fn) {
  auto& [a, b, c, d, e, f] = x;
  fn(a, b, c, d, e, f);
}
template <class Row, class F>
void VisitVehicleEvent(Row& x, F&& fn) {
  auto& [a, b, c] = x;
  fn(a, b, c);
}
template <class Row, class F>
void VisitNodeStat(Row& x, F&& fn) {
  auto& [a, b, c, d] = x;
  fn(a, b, c, d);
}
template <class Row, class F>
void VisitWorldItem(Row& x, F&& fn) {
  auto& [a, b, c, d, e, f] = x;
  fn(a, b, c, d, e, f);
}
template <class Row, class F>
void VisitFault(Row& x, F&& fn) {
  auto& [a, b, c, d, e, f, g, h, i, j, k, l, m, n, o, p, q] = x;
  fn(a, b, c, d, e, f, g, h, i, j, k, l, m, n, o, p, q);
}
template <class Row, class F>
void VisitKnowledgeSnapshot(Row& x, F&& fn) {
  auto& [a, b, c, d, e] = x;
  fn(a, b, c, d, e);
}
template <class Row, class F>
void VisitThreatPoint(Row& x, F&& fn) {
  auto& [a, b, c, d, e] = x;
  fn(a, b, c, d, e);
}
template <class Row, class F>
void VisitRelayEvent(Row& x, F&& fn) {
  auto& [a, b, c, d, e] = x;
  fn(a, b, c, d, e);
}
template <class Row, class F>
void VisitRelayNode(Row& x, F&& fn) {
  auto& [a, b, c, d, e] = x;
  fn(a, b, c, d, e);
}
template <class Row, class F>
void VisitLinkSnapshot(Row& x, F&& fn) {
  auto& [a, b, c, d, e, f, g, h, i, j, k] = x;
  fn(a, b, c, d, e, f, g, h, i, j, k);
}
template <class Row, class F>
void VisitConnectivity(Row& x, F&& fn) {
  auto& [a, b, c, d, e, f, g, h, i, j] = x;
  fn(a, b, c, d, e, f, g, h, i, j);
}
template <class Row, class F>
void VisitArticulationPoint(Row& x, F&& fn) {
  auto& [a, b] = x;
  fn(a, b);
}
template <class Row, class F>
void VisitRouteSnapshot(Row& x, F&& fn) {
  auto& [a, b, c, d] = x;
  fn(a, b, c, d);
}
template <class Row, class F>
void VisitRecord(Row& x, F&& fn) {
  auto& [scenario, algorithm, status, error, seed, run, sim_time_s, wall_time_s, events, started_at,
         swarmnet_version, params, flows, flow_snapshots, trajectories, vehicle_events, node_stats,
         world, faults, link_snapshots, connectivity, articulation_points, route_snapshots,
         knowledge_snapshots, threat_snapshots, relay_events, relay_nodes] = x;
  fn(scenario, algorithm, status, error, seed, run, sim_time_s, wall_time_s, events, started_at,
     swarmnet_version, params, flows, flow_snapshots, trajectories, vehicle_events, node_stats,
     world, faults, link_snapshots, connectivity, articulation_points, route_snapshots,
     knowledge_snapshots, threat_snapshots, relay_events, relay_nodes);
}

// The Visit for a row type (const or not).
template <class Row, class F>
void Visit(Row& x, F&& fn) {
  using T = std::remove_const_t<Row>;
  if constexpr (std::is_same_v<T, RunRecord>)
    VisitRecord(x, fn);
  else if constexpr (std::is_same_v<T, RunRecord::Flow>)
    VisitFlow(x, fn);
  else if constexpr (std::is_same_v<T, RunRecord::FlowSnapshot>)
    VisitFlowSnapshot(x, fn);
  else if constexpr (std::is_same_v<T, RunRecord::TrajectoryPoint>)
    VisitTrajectoryPoint(x, fn);
  else if constexpr (std::is_same_v<T, RunRecord::VehicleEvent>)
    VisitVehicleEvent(x, fn);
  else if constexpr (std::is_same_v<T, RunRecord::NodeStat>)
    VisitNodeStat(x, fn);
  else if constexpr (std::is_same_v<T, RunRecord::WorldItem>)
    VisitWorldItem(x, fn);
  else if constexpr (std::is_same_v<T, RunRecord::Fault>)
    VisitFault(x, fn);
  else if constexpr (std::is_same_v<T, RunRecord::KnowledgeSnapshot>)
    VisitKnowledgeSnapshot(x, fn);
  else if constexpr (std::is_same_v<T, RunRecord::ThreatPoint>)
    VisitThreatPoint(x, fn);
  else if constexpr (std::is_same_v<T, RunRecord::RelayEvent>)
    VisitRelayEvent(x, fn);
  else if constexpr (std::is_same_v<T, RunRecord::RelayNode>)
    VisitRelayNode(x, fn);
  else if constexpr (std::is_same_v<T, LinkSnapshotRow>)
    VisitLinkSnapshot(x, fn);
  else if constexpr (std::is_same_v<T, ConnectivityRow>)
    VisitConnectivity(x, fn);
  else if constexpr (std::is_same_v<T, ArticulationPointRow>)
    VisitArticulationPoint(x, fn);
  else if constexpr (std::is_same_v<T, RouteSnapshotRow>)
    VisitRouteSnapshot(x, fn);
  else
    static_assert(sizeof(T) == 0, "a RunRecord row type without a Visit function");
}

template <class T>
constexpr bool kScalar = std::is_same_v<T, int> || std::is_same_v<T, uint64_t> ||
                         std::is_same_v<T, double> || std::is_same_v<T, bool>;

class Writer {
 public:
  std::string Take() { return std::move(out_); }

  void Raw(const void* data, size_t size) { out_.append(static_cast<const char*>(data), size); }

  template <class T>
  void Put(const T& v) {
    if constexpr (kScalar<T>) {
      Raw(&v, sizeof v);  // native order: both ends are the same program
    } else if constexpr (std::is_same_v<T, std::string>) {
      Count(v.size());
      Raw(v.data(), v.size());
    } else if constexpr (std::is_same_v<T, std::pair<std::string, std::string>>) {
      Put(v.first);
      Put(v.second);
    } else if constexpr (requires { typename T::value_type; }) {  // a vector of rows
      Count(v.size());
      for (const auto& row : v) Put(row);
    } else {
      Visit(v, [this](const auto&... m) { (Put(m), ...); });
    }
  }

 private:
  void Count(size_t n) {
    const uint64_t c = n;
    Raw(&c, sizeof c);
  }
  std::string out_;
};

class Reader {
 public:
  explicit Reader(std::string_view in) : in_(in) {}

  void Raw(void* data, size_t size) {
    if (in_.size() - pos_ < size) Truncated();
    std::memcpy(data, in_.data() + pos_, size);
    pos_ += size;
  }
  bool AtEnd() const { return pos_ == in_.size(); }

  template <class T>
  void Get(T& v) {
    if constexpr (std::is_same_v<T, bool>) {
      unsigned char b = 0;
      Raw(&b, 1);
      if (b > 1) throw std::runtime_error("binary run record: a boolean is neither 0 nor 1");
      v = b == 1;
    } else if constexpr (kScalar<T>) {
      Raw(&v, sizeof v);
    } else if constexpr (std::is_same_v<T, std::string>) {
      const size_t n = Count(1);
      v.assign(in_.data() + pos_, n);
      pos_ += n;
    } else if constexpr (std::is_same_v<T, std::pair<std::string, std::string>>) {
      Get(v.first);
      Get(v.second);
    } else if constexpr (requires { typename T::value_type; }) {
      // Every row takes at least one byte, so a count beyond the bytes left
      // is damage, refused before it allocates.
      v.resize(Count(1));
      for (auto& row : v) Get(row);
    } else {
      Visit(v, [this](auto&... m) { (Get(m), ...); });
    }
  }

 private:
  // A count of items of at least `min_bytes` each that the rest can hold.
  size_t Count(size_t min_bytes) {
    uint64_t c = 0;
    Raw(&c, sizeof c);
    if (c > (in_.size() - pos_) / min_bytes) Truncated();
    return static_cast<size_t>(c);
  }
  [[noreturn]] static void Truncated() {
    throw std::runtime_error("binary run record: truncated or damaged");
  }
  std::string_view in_;
  size_t pos_ = 0;
};

}  // namespace

std::string EncodeRunRecord(const RunRecord& record) {
  Writer w;
  w.Raw(kMagic, sizeof kMagic);
  w.Put(static_cast<uint64_t>(kFormat));
  w.Put(record);
  return w.Take();
}

RunRecord DecodeRunRecord(std::string_view bytes) {
  Reader r(bytes);
  char magic[sizeof kMagic];
  r.Raw(magic, sizeof magic);
  uint64_t format = 0;
  r.Get(format);
  if (std::memcmp(magic, kMagic, sizeof kMagic) != 0 || format != kFormat)
    throw std::runtime_error("binary run record: not a record of this format");
  RunRecord record;
  r.Get(record);
  if (!r.AtEnd()) throw std::runtime_error("binary run record: bytes after the record");
  return record;
}

}  // namespace swarmnet::results
