// hold-model: a fixed amount of hold-model work for instruction counting,
//   valgrind --tool=callgrind bench/hold-model --population=10000 --events=1000000
// (Google Benchmark picks its iteration count by time, which makes callgrind
// totals incomparable; this runs exactly --events events after a warm-up.)
// --queue=simulation runs it through Simulation (whichever queue the build
// chose with SWARMNET_EVENT_QUEUE); heap and calendar drive that queue alone.
#include <cstdio>
#include <string>

#include "swarmnet/core/calendar-event-queue.h"
#include "swarmnet/core/command-line.h"
#include "swarmnet/core/event-queue.h"
#include "swarmnet/core/simulation.h"

using namespace swarmnet;

namespace {
Time Draw(RandomStream& rng) { return NanoSeconds(static_cast<int64_t>(rng.Exponential(1e6))); }

struct HoldEvent {
  Simulation* sim;
  RandomStream* rng;
  int64_t* budget;
  void operator()() const {
    sim->Schedule(Draw(*rng), *this);
    if (--*budget == 0) sim->Stop();
  }
};

void RunSimulation(int64_t population, int64_t events) {
  Simulation sim;
  RandomStream rng = sim.Stream("hold");
  int64_t budget = population;
  for (int64_t i = 0; i < population; ++i) sim.Schedule(Draw(rng), HoldEvent{&sim, &rng, &budget});
  sim.Run();  // warm-up: every initial event once
  budget = events;
  sim.Run();
  std::printf("executed %llu events, now %s\n", static_cast<unsigned long long>(sim.EventCount()),
              sim.Now().ToString().c_str());
}

template <class Queue>
struct QueueEvent {
  Queue* q;
  Time* now;
  RandomStream* rng;
  void operator()() const { q->Insert(*now + Draw(*rng), *this); }
};

template <class Queue>
void RunQueue(int64_t population, int64_t events) {
  Queue q;
  Time now;
  RandomStream rng(1, 1, "hold");
  auto set_now = [&now](Time t) { now = t; };
  for (int64_t i = 0; i < population; ++i) q.Insert(Draw(rng), QueueEvent<Queue>{&q, &now, &rng});
  for (int64_t i = 0; i < population; ++i) q.PopAndRun(set_now);  // warm-up
  for (int64_t i = 0; i < events; ++i) q.PopAndRun(set_now);
  std::printf("executed %lld events, now %s\n", static_cast<long long>(population + events),
              now.ToString().c_str());
}
}  // namespace

int main(int argc, char** argv) {
  int64_t population = 10000, events = 1000000;
  std::string queue = "simulation";
  CommandLine cmd("hold model with a fixed event count");
  cmd.Add("population", "pending events", population);
  cmd.Add("events", "events to execute after the warm-up", events);
  cmd.Add("queue", "simulation, heap or calendar", queue);
  cmd.Parse(argc, argv);
  if (queue == "simulation") {
    RunSimulation(population, events);
  } else if (queue == "heap") {
    RunQueue<EventQueue>(population, events);
  } else if (queue == "calendar") {
    RunQueue<CalendarEventQueue>(population, events);
  } else {
    std::fprintf(stderr, "hold-model: --queue is '%s'; allowed: simulation, heap, calendar\n",
                 queue.c_str());
    return 2;
  }
}
