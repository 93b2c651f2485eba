// Packet buffer benchmarks: create, push / pop headers, copy (COW share),
// and a broadcast fan-out to many receivers.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <span>
#include <vector>

#include "alloc-counter.h"
#include "swarmnet/core/packet.h"

namespace swarmnet {
namespace {

// An IPv4-sized header, pushed and popped the way every protocol does it:
// written into Prepend(n) (a repr's Emit), read from Bytes() and removed with
// RemoveFront(n) (a view's Check, then the strip).
constexpr size_t kHeaderLen = 20;
void PushHeader20(Packet& p) {
  const std::span<uint8_t> out = p.Prepend(kHeaderLen);
  std::fill(out.begin(), out.end(), uint8_t{0x45});
}
bool PopHeader20(Packet& p) {
  if (p.Size() < kHeaderLen) return false;  // the length check a view makes
  p.RemoveFront(kHeaderLen);
  return true;
}

void BM_PacketCreate(benchmark::State& state) {
  for (auto _ : state) {
    Packet p(static_cast<size_t>(state.range(0)));
    benchmark::DoNotOptimize(p.Bytes().data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PacketCreate)->Arg(64)->Arg(1500);

void BM_PacketPushPopHeader(benchmark::State& state) {
  Packet p(1500);
  for (auto _ : state) {
    PushHeader20(p);
    bool popped = PopHeader20(p);
    benchmark::DoNotOptimize(popped);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PacketPushPopHeader);

void BM_PacketCopy(benchmark::State& state) {
  Packet p(1500);
  for (auto _ : state) {
    Packet q = p;
    benchmark::DoNotOptimize(q.Bytes().data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PacketCopy);

// One 1500-byte frame handed to N receivers, each stripping a header.
void BM_PacketBroadcastFanout(benchmark::State& state) {
  const auto n = static_cast<size_t>(state.range(0));
  std::vector<Packet> rx(n);
  test::AllocationScope allocs;
  uint64_t deliveries = 0;
  for (auto _ : state) {
    Packet p(1500);
    PushHeader20(p);
    for (size_t i = 0; i < n; ++i) {
      rx[i] = p;
      bool popped = PopHeader20(rx[i]);
      benchmark::DoNotOptimize(popped);
    }
    deliveries += n;
  }
  state.counters["allocs_per_delivery"] =
      benchmark::Counter(static_cast<double>(allocs.Count()) / static_cast<double>(deliveries));
  state.SetItemsProcessed(static_cast<int64_t>(deliveries));
}
BENCHMARK(BM_PacketBroadcastFanout)->Arg(50);

}  // namespace
}  // namespace swarmnet
