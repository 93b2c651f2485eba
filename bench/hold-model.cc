// hold-model: a fixed amount of hold-model work for instruction counting,
//   valgrind --tool=callgrind bench/hold-model --population=10000 --events=1000000
// (Google Benchmark picks its iteration count by time, which makes callgrind
// totals incomparable; this runs exactly --events events after a warm-up.)
// --queue=simulation runs it through Simulation (whichever queue the build
// chose with SWARMNET_EVENT_QUEUE); heap, heap8 (the 8-ary heap), calendar and
// array-calendar (buckets of one cache line) drive that queue alone.
// --lead=table replaces the exponential draw by a walk through 65 536 leads
// drawn once before (the same distribution, no ziggurat per event), so that
// the difference between the two is what the draw costs. The CPU time of the
// measured events (after the warm-up) and their rate are printed to stderr.
#include <time.h>

#include <cstdio>
#include <string>
#include <vector>

#include "swarmnet/core/array-calendar-event-queue.h"
#include "swarmnet/core/calendar-event-queue.h"
#include "swarmnet/core/command-line.h"
#include "swarmnet/core/event-queue.h"
#include "swarmnet/core/simulation.h"

using namespace swarmnet;

namespace {
// The lead of the next event: an exponential draw per event, or (`table`)
// the next of 65 536 drawn before the run.
class Leads {
 public:
  Leads(RandomStream rng, bool table) : rng_(rng) {
    if (table) {
      for (size_t i = 0; i < kTable; ++i) table_.push_back(Exponential());
    }
  }
  Time Next() {
    if (table_.empty()) return Exponential();
    return table_[next_++ & (kTable - 1)];
  }

 private:
  static constexpr size_t kTable = 65536;
  Time Exponential() { return NanoSeconds(static_cast<int64_t>(rng_.Exponential(1e6))); }
  RandomStream rng_;
  std::vector<Time> table_;
  size_t next_ = 0;
};

double CpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void ReportRate(int64_t events, double cpu) {
  std::fprintf(stderr, "cpu %.3f s for %lld events: %.2f M events/s\n", cpu,
               static_cast<long long>(events), static_cast<double>(events) / cpu / 1e6);
}

struct HoldEvent {
  Simulation* sim;
  Leads* leads;
  int64_t* budget;
  void operator()() const {
    sim->Schedule(leads->Next(), *this);
    if (--*budget == 0) sim->Stop();
  }
};

void RunSimulation(int64_t population, int64_t events, bool table) {
  Simulation sim;
  Leads leads(sim.Stream("hold"), table);
  int64_t budget = population;
  for (int64_t i = 0; i < population; ++i) {
    sim.Schedule(leads.Next(), HoldEvent{&sim, &leads, &budget});
  }
  sim.Run();  // warm-up: every initial event once
  budget = events;
  const double cpu = CpuSeconds();
  sim.Run();
  ReportRate(events, CpuSeconds() - cpu);
  std::printf("executed %llu events, now %s\n", static_cast<unsigned long long>(sim.EventCount()),
              sim.Now().ToString().c_str());
}

template <class Queue>
struct QueueEvent {
  Queue* q;
  Time* now;
  Leads* leads;
  void operator()() const { q->Insert(*now + leads->Next(), *this); }
};

template <class Queue>
void RunQueue(int64_t population, int64_t events, bool table) {
  Queue q;
  Time now;
  Leads leads(RandomStream(1, 1, "hold"), table);
  auto set_now = [&now](Time t) { now = t; };
  for (int64_t i = 0; i < population; ++i) {
    q.Insert(leads.Next(), QueueEvent<Queue>{&q, &now, &leads});
  }
  for (int64_t i = 0; i < population; ++i) q.PopAndRun(set_now);  // warm-up
  const double cpu = CpuSeconds();
  for (int64_t i = 0; i < events; ++i) q.PopAndRun(set_now);
  ReportRate(events, CpuSeconds() - cpu);
  std::printf("executed %lld events, now %s\n", static_cast<long long>(population + events),
              now.ToString().c_str());
}
}  // namespace

int main(int argc, char** argv) {
  int64_t population = 10000, events = 1000000;
  std::string queue = "simulation", lead = "exponential";
  CommandLine cmd("hold model with a fixed event count");
  cmd.Add("population", "pending events", population);
  cmd.Add("events", "events to execute after the warm-up", events);
  cmd.Add("queue", "simulation, heap, heap8 (8-ary), calendar or array-calendar", queue);
  cmd.Add("lead", "exponential (a draw per event) or table (65 536 leads drawn before)", lead);
  cmd.Parse(argc, argv);
  if (lead != "exponential" && lead != "table") {
    std::fprintf(stderr, "hold-model: --lead is '%s'; allowed: exponential, table\n", lead.c_str());
    return 2;
  }
  const bool table = lead == "table";
  if (queue == "simulation") {
    RunSimulation(population, events, table);
  } else if (queue == "heap") {
    RunQueue<EventQueue>(population, events, table);
  } else if (queue == "heap8") {
    RunQueue<EightAryEventQueue>(population, events, table);
  } else if (queue == "calendar") {
    RunQueue<CalendarEventQueue>(population, events, table);
  } else if (queue == "array-calendar") {
    RunQueue<ArrayCalendarEventQueue>(population, events, table);
  } else {
    std::fprintf(stderr,
                 "hold-model: --queue is '%s'; allowed: simulation, heap, heap8, calendar, "
                 "array-calendar\n",
                 queue.c_str());
    return 2;
  }
}
