#include "swarmnet/core/simulation.h"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "support/alloc-counter.h"

namespace swarmnet {
namespace {

TEST(Simulation, RunsEventsInTimeOrder) {
  Simulation sim;
  std::vector<int> order;
  sim.Schedule(MicroSeconds(30), [&] { order.push_back(3); });
  sim.Schedule(MicroSeconds(10), [&] { order.push_back(1); });
  sim.Schedule(MicroSeconds(20), [&] { order.push_back(2); });
  sim.Run();
  EXPECT_EQ(order, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(sim.Now(), MicroSeconds(30));
  EXPECT_EQ(sim.EventCount(), 3u);
}

TEST(Simulation, EqualTimesRunInSchedulingOrder) {
  Simulation sim;
  std::vector<int> order;
  for (int i = 0; i < 100; ++i) sim.Schedule(MicroSeconds(5), [&order, i] { order.push_back(i); });
  // Same-time events scheduled from inside an event run after those already queued.
  sim.Schedule(MicroSeconds(5), [&] { sim.ScheduleNow([&] { order.push_back(1000); }); });
  sim.Schedule(MicroSeconds(5), [&] { order.push_back(100); });
  sim.Run();
  ASSERT_EQ(order.size(), 102u);
  for (int i = 0; i < 101; ++i) EXPECT_EQ(order[i], i);
  EXPECT_EQ(order[101], 1000);
}

TEST(Simulation, ClockAdvancesDuringEvents) {
  Simulation sim;
  std::vector<Time> seen;
  sim.Schedule(MilliSeconds(1), [&] {
    seen.push_back(sim.Now());
    sim.Schedule(MilliSeconds(2), [&] { seen.push_back(sim.Now()); });
  });
  sim.Run();
  EXPECT_EQ(seen, (std::vector<Time>{MilliSeconds(1), MilliSeconds(3)}));
}

TEST(Simulation, CancelPreventsExecution) {
  Simulation sim;
  int ran = 0;
  EventId a = sim.Schedule(Seconds(1), [&] { ran += 1; });
  EventId b = sim.Schedule(Seconds(2), [&] { ran += 10; });
  EXPECT_TRUE(sim.IsPending(a));
  EXPECT_TRUE(sim.Cancel(a));
  EXPECT_FALSE(sim.IsPending(a));
  EXPECT_FALSE(sim.Cancel(a));  // second cancel is a no-op
  EXPECT_TRUE(sim.IsPending(b));
  sim.Run();
  EXPECT_EQ(ran, 10);
  EXPECT_FALSE(sim.IsPending(b));  // executed events are no longer pending
  EXPECT_FALSE(sim.Cancel(b));
  EXPECT_FALSE(sim.IsPending(EventId{}));
}

TEST(Simulation, CancelledSlotReuseDoesNotAliasOldId) {
  Simulation sim;
  EventId a = sim.Schedule(Seconds(1), [] {});
  sim.Cancel(a);
  EventId b = sim.Schedule(Seconds(1), [] {});
  EXPECT_EQ(a.slot, b.slot);       // the slot is reused...
  EXPECT_FALSE(sim.IsPending(a));  // ...but the old handle stays dead
  EXPECT_FALSE(sim.Cancel(a));
  EXPECT_TRUE(sim.IsPending(b));
}

TEST(Simulation, EventCanCancelAnotherAndItselfIsNotPending) {
  Simulation sim;
  bool later_ran = false;
  EventId later = sim.Schedule(Seconds(2), [&] { later_ran = true; });
  EventId self;
  self = sim.Schedule(Seconds(1), [&] {
    EXPECT_FALSE(sim.IsPending(self));
    EXPECT_TRUE(sim.Cancel(later));
  });
  sim.Run();
  EXPECT_FALSE(later_ran);
  EXPECT_EQ(sim.EventCount(), 1u);
}

TEST(Simulation, ManyCancellationsArePurged) {
  // Three of every four cancelled: stale keys come to outnumber live events,
  // so the queue purges them on the way (tests/core/event-queue-test.cc
  // checks the purge itself).
  Simulation sim;
  std::vector<EventId> ids;
  std::vector<int> ran;
  for (int i = 0; i < 10000; ++i) {
    ids.push_back(sim.Schedule(MicroSeconds(i + 1), [&ran, i] { ran.push_back(i); }));
  }
  for (int i = 0; i < 10000; ++i) {
    if (i % 4 != 0) sim.Cancel(ids[i]);
  }
  EXPECT_EQ(sim.PendingEventCount(), 2500u);
  sim.Run();
  EXPECT_EQ(sim.EventCount(), 2500u);
  ASSERT_EQ(ran.size(), 2500u);
  for (size_t k = 0; k < ran.size(); ++k) EXPECT_EQ(ran[k], static_cast<int>(4 * k));
}

TEST(Simulation, RunUntilAndStop) {
  Simulation sim;
  std::vector<int> ran;
  sim.Schedule(Seconds(1), [&] { ran.push_back(1); });
  sim.Schedule(Seconds(2), [&] { ran.push_back(2); });
  sim.Schedule(Seconds(3), [&] { ran.push_back(3); });
  sim.RunUntil(Seconds(2));  // events at exactly t run
  EXPECT_EQ(ran, (std::vector<int>{1, 2}));
  EXPECT_EQ(sim.Now(), Seconds(2));
  sim.RunUntil(Seconds(2) + MilliSeconds(500));
  EXPECT_EQ(sim.Now(), MilliSeconds(2500));
  EXPECT_EQ(ran.size(), 2u);
  EXPECT_THROW(sim.RunUntil(Seconds(1)), std::invalid_argument);
  sim.Run();
  EXPECT_EQ(ran, (std::vector<int>{1, 2, 3}));

  Simulation s2;
  int count = 0;
  for (int i = 1; i <= 10; ++i)
    s2.Schedule(Seconds(i), [&] {
      if (++count == 4) s2.Stop();
    });
  s2.Run();
  EXPECT_EQ(count, 4);
  EXPECT_EQ(s2.Now(), Seconds(4));
  s2.Run();  // resumes
  EXPECT_EQ(count, 10);
}

TEST(Simulation, SchedulingIntoThePastIsAnError) {
  Simulation sim;
  sim.Schedule(Seconds(5), [&] {
    EXPECT_THROW(sim.ScheduleAt(Seconds(4), [] {}), std::invalid_argument);
    EXPECT_THROW(sim.Schedule(-NanoSeconds(1), [] {}), std::invalid_argument);
    EXPECT_NO_THROW(sim.ScheduleAt(Seconds(5), [] {}));
  });
  sim.Run();
  EXPECT_EQ(sim.EventCount(), 2u);
  try {
    sim.ScheduleAt(Seconds(1), [] {});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("before the current time 5s"), std::string::npos);
  }
}

TEST(Simulation, SmallCapturesDoNotAllocate) {
  Simulation sim;
  // Warm up: the slot pool and heap grow once.
  for (int i = 0; i < 2000; ++i) sim.Schedule(MicroSeconds(i), [] {});
  sim.Run();
  int64_t sum = 0;
  int64_t* psum = &sum;
  test::AllocationScope scope;
  for (int i = 0; i < 1000; ++i) {
    double a = i, b = 2.0 * i;
    int64_t k = i;
    sim.Schedule(MicroSeconds(i + 1), [psum, a, b, k, &sim] {
      *psum += k + static_cast<int64_t>(a + b) + sim.Now().NanoSeconds() * 0;
    });
  }
  sim.Run();
  EXPECT_EQ(scope.Count(), 0u);
  EXPECT_EQ(sum, 3 * (999 * 1000 / 2) + 999 * 1000 / 2);
}

TEST(Simulation, LargeCapturesStillWork) {
  Simulation sim;
  std::array<int64_t, 32> big{};
  big[31] = 7;
  int64_t got = 0;
  sim.Schedule(Seconds(1), [big, &got] { got = big[31]; });
  sim.Run();
  EXPECT_EQ(got, 7);
}

TEST(Simulation, PendingCallbacksAreReleasedOnDestruction) {
  auto shared = std::make_shared<int>(1);
  {
    Simulation sim;
    sim.Schedule(Seconds(1), [shared] {});
    EXPECT_EQ(shared.use_count(), 2);
  }
  EXPECT_EQ(shared.use_count(), 1);
}

// The same scenario in two simulations on two threads gives identical results.
TEST(Simulation, IndependentInstancesOnThreads) {
  auto run = [](uint64_t seed, std::vector<double>* out) {
    Simulation sim({.seed = seed, .run = 3});
    RandomStream rng = sim.Stream("arrivals");
    std::function<void()> arrive = [&] {
      out->push_back(sim.Now().Seconds());
      if (out->size() < 1000) sim.Schedule(Seconds(rng.Exponential(0.1)), arrive);
    };
    sim.ScheduleNow(arrive);
    sim.Run();
  };
  std::vector<double> a, b, c;
  std::thread t1(run, 7, &a), t2(run, 7, &b);
  t1.join();
  t2.join();
  run(8, &c);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(Simulation, NodesHaveSequentialIds) {
  Simulation sim;
  Node& a = sim.CreateNode();
  Node& b = sim.CreateNode();
  EXPECT_EQ(a.Id(), 0u);
  EXPECT_EQ(b.Id(), 1u);
  EXPECT_EQ(&sim.GetNode(1), &b);
  EXPECT_EQ(&a.Sim(), &sim);
}

TEST(Simulation, NewPacketsGetUniqueIds) {
  Simulation sim;
  Packet p = sim.NewPacket(10);
  Packet q = sim.NewPacket(10);
  EXPECT_NE(p.Uid(), q.Uid());
  Packet copy = p;
  EXPECT_EQ(copy.Uid(), p.Uid());
}

}  // namespace
}  // namespace swarmnet
