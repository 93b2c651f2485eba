// A simulation: one clock, one event queue, its random streams, its nodes and
// every object installed into it. Nothing is global, so several Simulations
// can run side by side (on different threads) in one process.
//
// The loop (Run) is deliberately small: take the earliest event, advance the
// clock to it, run it. Same-time events run in the order they were scheduled.
#pragma once

#include <cstdint>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "swarmnet/core/event-id.h"
#if defined(SWARMNET_EVENT_QUEUE_CALENDAR)
#include "swarmnet/core/calendar-event-queue.h"
#elif defined(SWARMNET_EVENT_QUEUE_ARRAY_CALENDAR)
#include "swarmnet/core/array-calendar-event-queue.h"
#else
#include "swarmnet/core/event-queue.h"
#endif
#include "swarmnet/core/log.h"
#include "swarmnet/core/node.h"
#include "swarmnet/core/packet.h"
#include "swarmnet/core/random.h"
#include "swarmnet/core/time.h"

namespace swarmnet {

struct SimulationConfig {
  uint64_t seed = 1;  // global seed: picks the family of random streams
  uint64_t run = 1;   // run (replication) number: an independent draw of the same scenario
};

// Anything a helper creates that must live as long as the simulation
// (channels, applications, statistics collectors).
class SimObject {
 public:
  virtual ~SimObject() = default;
};

class Simulation {
 public:
  explicit Simulation(SimulationConfig config = {});
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // --- clock and events -------------------------------------------------
  Time Now() const { return now_; }

  template <class F>
  EventId Schedule(Time delay, F&& f) {
    if (delay.IsNegative()) throw std::invalid_argument(PastError(now_ + delay));
    return queue_.Insert(now_ + delay, std::forward<F>(f));
  }
  template <class F>
  EventId ScheduleAt(Time t, F&& f) {
    if (t < now_) throw std::invalid_argument(PastError(t));
    return queue_.Insert(t, std::forward<F>(f));
  }
  template <class F>
  EventId ScheduleNow(F&& f) {
    return queue_.Insert(now_, std::forward<F>(f));
  }
  bool Cancel(EventId id) { return queue_.Cancel(id); }
  bool IsPending(EventId id) const { return queue_.IsPending(id); }

  // Runs until no events are left or Stop() is called.
  void Run();
  // Runs every event with time <= t, then leaves the clock at t (unless
  // stopped earlier). May be called repeatedly to advance in steps.
  void RunUntil(Time t);
  // Ends Run/RunUntil after the event that is executing now.
  void Stop() { stop_ = true; }
  bool IsStopped() const { return stop_; }

  uint64_t EventCount() const { return executed_; }
  size_t PendingEventCount() const { return queue_.Size(); }

  // --- randomness ---------------------------------------------------------
  const SimulationConfig& Config() const { return config_; }
  // An independent stream keyed by (seed, run, name, index); the same key
  // always gives the same sequence, whatever else the simulation draws.
  RandomStream Stream(std::string_view name, uint64_t index = 0) const {
    return RandomStream(config_.seed, config_.run, name, index);
  }

  // --- nodes and objects --------------------------------------------------
  Node& CreateNode();
  size_t NodeCount() const { return nodes_.size(); }
  Node& GetNode(size_t id) const { return *nodes_.at(id); }

  template <class T>
  T& Own(std::unique_ptr<T> object) {
    static_assert(std::is_base_of_v<SimObject, T>);
    T& ref = *object;
    objects_.push_back(std::move(object));
    return ref;
  }
  template <class T, class... Args>
  T& Make(Args&&... args) {
    return Own(std::make_unique<T>(std::forward<Args>(args)...));
  }

  // A packet with a fresh unique id.
  Packet NewPacket(size_t size) {
    Packet p(size);
    p.SetUid(++last_packet_uid_);
    return p;
  }

  Logger& Log() { return logger_; }

 private:
  std::string PastError(Time t) const;
  template <bool kBounded>
  void Loop(Time until);

  SimulationConfig config_;
  Time now_;
  uint64_t executed_ = 0;
  bool stop_ = false;
  uint64_t last_packet_uid_ = 0;
  Logger logger_;
  // Declared before what it may hold references to... and cleared explicitly
  // in the destructor, so pending callbacks release their captures while
  // nodes and objects still exist.
  // The queue type is chosen at configure time (-DSWARMNET_EVENT_QUEUE=heap,
  // calendar or array-calendar); all pop in the same order, so results do
  // not depend on it.
#if defined(SWARMNET_EVENT_QUEUE_CALENDAR)
  CalendarEventQueue queue_;
#elif defined(SWARMNET_EVENT_QUEUE_ARRAY_CALENDAR)
  ArrayCalendarEventQueue queue_;
#else
  EventQueue queue_;
#endif
  std::vector<std::unique_ptr<SimObject>> objects_;
  std::vector<std::unique_ptr<Node>> nodes_;
};

}  // namespace swarmnet
