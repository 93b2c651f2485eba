// Event-queue benchmarks: the classic hold model (Vaucher & Duval 1975;
// Jones 1986) and a schedule+cancel mix, for swarmnet's queue and the
// alternatives it was chosen over. Items are executed events.
//
//   hold model: N events pending; each executed event schedules one new event
//   at now + Exp(mean) (mean 1 ms), so the population stays N.
#include <benchmark/benchmark.h>

#include <functional>
#include <map>
#include <queue>
#include <vector>

#include "alloc-counter.h"
#include "radix-event-queue.h"
#include "swarmnet/core/array-calendar-event-queue.h"
#include "swarmnet/core/calendar-event-queue.h"
#include "swarmnet/core/event-queue.h"
#include "swarmnet/core/simulation.h"

namespace swarmnet {
namespace {

constexpr double kMeanNs = 1e6;
constexpr int64_t kBatch = 100000;  // events per benchmark iteration

Time Draw(RandomStream& rng) { return NanoSeconds(static_cast<int64_t>(rng.Exponential(kMeanNs))); }

void ReportAllocs(benchmark::State& state, uint64_t allocs, uint64_t events) {
  state.counters["allocs_per_event"] =
      benchmark::Counter(static_cast<double>(allocs) / static_cast<double>(events));
  state.SetItemsProcessed(static_cast<int64_t>(events));
}

// --- swarmnet: Simulation (the queue chosen by SWARMNET_EVENT_QUEUE) --------
struct HoldEvent {
  Simulation* sim;
  RandomStream* rng;
  int64_t* budget;
  void operator()() const {
    sim->Schedule(Draw(*rng), *this);
    if (--*budget == 0) sim->Stop();
  }
};

void BM_Hold_Simulation(benchmark::State& state) {
  const int64_t n = state.range(0);
  Simulation sim;
  RandomStream rng = sim.Stream("hold");
  int64_t budget = 0;
  for (int64_t i = 0; i < n; ++i) sim.Schedule(Draw(rng), HoldEvent{&sim, &rng, &budget});
  budget = n;  // warm-up: every initial event runs once
  sim.Run();
  uint64_t events = 0;
  test::AllocationScope allocs;
  for (auto _ : state) {
    budget = kBatch;
    sim.Run();
    events += kBatch;
  }
  ReportAllocs(state, allocs.Count(), events);
}
BENCHMARK(BM_Hold_Simulation)->Arg(100)->Arg(10000)->Arg(1000000)->Unit(benchmark::kMillisecond);

// --- the queue alone (no Simulation): the default 4-ary heap, the 8-ary
// heap (the same code with eight children per node), the calendar
// queue (swarmnet/core/calendar-event-queue.h, selectable behind Simulation
// with -DSWARMNET_EVENT_QUEUE=calendar), the calendar with buckets of one
// cache line (array-calendar-event-queue.h), and alternative 0: the same slots
// and callbacks over a radix heap (bench/radix-event-queue.h), measured and
// not adopted.
template <class Queue>
struct QueueHoldEvent {
  Queue* q;
  Time* now;
  RandomStream* rng;
  void operator()() const { q->Insert(*now + Draw(*rng), *this); }
};

template <class Queue>
void BM_Hold_SlotQueue(benchmark::State& state) {
  const int64_t n = state.range(0);
  Queue q;
  Time now;
  RandomStream rng(1, 1, "hold");
  auto set_now = [&now](Time t) { now = t; };
  for (int64_t i = 0; i < n; ++i) q.Insert(Draw(rng), QueueHoldEvent<Queue>{&q, &now, &rng});
  for (int64_t i = 0; i < n; ++i) q.PopAndRun(set_now);
  uint64_t events = 0;
  test::AllocationScope allocs;
  for (auto _ : state) {
    for (int64_t i = 0; i < kBatch; ++i) q.PopAndRun(set_now);
    events += kBatch;
  }
  ReportAllocs(state, allocs.Count(), events);
}
BENCHMARK_TEMPLATE(BM_Hold_SlotQueue, EventQueue)
    ->Name("BM_Hold_FourAryHeap")
    ->Arg(100)
    ->Arg(10000)
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_Hold_SlotQueue, EightAryEventQueue)
    ->Name("BM_Hold_EightAryHeap")
    ->Arg(100)
    ->Arg(10000)
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_Hold_SlotQueue, CalendarEventQueue)
    ->Name("BM_Hold_Calendar")
    ->Arg(100)
    ->Arg(10000)
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_Hold_SlotQueue, ArrayCalendarEventQueue)
    ->Name("BM_Hold_ArrayCalendar")
    ->Arg(100)
    ->Arg(10000)
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_Hold_SlotQueue, bench::RadixEventQueue)
    ->Name("BM_Hold_RadixHeap")
    ->Arg(100)
    ->Arg(10000)
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond);

// --- alternative 1: binary heap of std::function (std::priority_queue) ----
struct StdHeapQueue {
  struct Entry {
    int64_t t;
    uint64_t seq;
    std::function<void()> fn;
    bool operator>(const Entry& o) const { return t > o.t || (t == o.t && seq > o.seq); }
  };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> q;
  uint64_t seq = 0;
  int64_t now = 0;
  void Insert(int64_t t, std::function<void()> f) { q.push(Entry{t, ++seq, std::move(f)}); }
  void RunOne() {
    Entry e = std::move(const_cast<Entry&>(q.top()));
    q.pop();
    now = e.t;
    e.fn();
  }
};

// --- alternative 2: ordered map (ns-3's default MapScheduler design) -------
struct MapQueue {
  std::map<std::pair<int64_t, uint64_t>, std::function<void()>> q;
  uint64_t seq = 0;
  int64_t now = 0;
  void Insert(int64_t t, std::function<void()> f) {
    q.emplace(std::make_pair(t, ++seq), std::move(f));
  }
  void RunOne() {
    auto it = q.begin();
    now = it->first.first;
    auto fn = std::move(it->second);
    q.erase(it);
    fn();
  }
};

template <class Q>
void BM_Hold_Alternative(benchmark::State& state) {
  const int64_t n = state.range(0);
  Q q;
  RandomStream rng(1, 1, "hold");
  std::function<void()> ev;
  ev = [&] { q.Insert(q.now + Draw(rng).NanoSeconds(), ev); };
  for (int64_t i = 0; i < n; ++i) q.Insert(Draw(rng).NanoSeconds(), ev);
  for (int64_t i = 0; i < n; ++i) q.RunOne();
  uint64_t events = 0;
  test::AllocationScope allocs;
  for (auto _ : state) {
    for (int64_t i = 0; i < kBatch; ++i) q.RunOne();
    events += kBatch;
  }
  ReportAllocs(state, allocs.Count(), events);
}
BENCHMARK_TEMPLATE(BM_Hold_Alternative, StdHeapQueue)
    ->Arg(100)
    ->Arg(10000)
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_Hold_Alternative, MapQueue)
    ->Arg(100)
    ->Arg(10000)
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond);

// --- schedule + cancel mix --------------------------------------------------
// Like a MAC: every executed event arms a timeout and schedules the next
// event; the next event cancels the pending timeout (an ACK arrived in time).
struct MacEvent {
  Simulation* sim;
  RandomStream* rng;
  int64_t* budget;
  EventId* timeout;
  void operator()() const {
    sim->Cancel(*timeout);
    *timeout = sim->Schedule(MilliSeconds(50), [] {});
    sim->Schedule(Draw(*rng), *this);
    if (--*budget == 0) sim->Stop();
  }
};

void BM_ScheduleCancel_Simulation(benchmark::State& state) {
  const int64_t n = state.range(0);
  Simulation sim;
  RandomStream rng = sim.Stream("mix");
  int64_t budget = 0;
  std::vector<EventId> timeouts(static_cast<size_t>(n));
  for (int64_t i = 0; i < n; ++i)
    sim.Schedule(Draw(rng), MacEvent{&sim, &rng, &budget, &timeouts[static_cast<size_t>(i)]});
  budget = n;
  sim.Run();
  uint64_t events = 0;
  test::AllocationScope allocs;
  for (auto _ : state) {
    budget = kBatch;
    sim.Run();
    events += kBatch;
  }
  ReportAllocs(state, allocs.Count(), events);
}
BENCHMARK(BM_ScheduleCancel_Simulation)->Arg(100)->Arg(10000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace swarmnet
