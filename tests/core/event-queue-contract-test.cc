// What every pending-event set behind Simulation promises (issue #16), run
// over each of them: equal times pop in insertion order (FIFO), also for
// events inserted at the current time from inside a callback; a cancelled
// event never runs and the others keep their order; a rescheduled event
// (cancel, insert again) takes its place by its new insertion; handles of
// events that ran or were cancelled never name the later event that reuses
// their slot; and the hold model runs without allocating once warm.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "alloc-counter.h"
#include "swarmnet/core/array-calendar-event-queue.h"
#include "swarmnet/core/calendar-event-queue.h"
#include "swarmnet/core/event-queue.h"
#include "swarmnet/core/random.h"

namespace swarmnet {
namespace {

template <class Queue>
class EventQueueContract : public ::testing::Test {
 protected:
  // Pops everything; returns the tokens in the order they ran and checks
  // that the times handed to before_run never go back.
  std::vector<int> Drain() {
    int64_t last = INT64_MIN;
    while (!queue_.Empty()) {
      queue_.PopAndRun([&](Time t) {
        EXPECT_GE(t.NanoSeconds(), last);
        last = t.NanoSeconds();
        now_ = t;
      });
    }
    return std::exchange(ran_, {});
  }
  EventId Add(Time t, int token) {
    return queue_.Insert(t, [this, token] { ran_.push_back(token); });
  }

  Queue queue_;
  Time now_;
  std::vector<int> ran_;
};

using Queues =
    ::testing::Types<EventQueue, EightAryEventQueue, CalendarEventQueue, ArrayCalendarEventQueue>;
struct QueueName {
  template <class Queue>
  static std::string GetName(int) {
    if constexpr (std::is_same_v<Queue, EventQueue>) return "Heap";
    if constexpr (std::is_same_v<Queue, EightAryEventQueue>) return "EightAryHeap";
    if constexpr (std::is_same_v<Queue, ArrayCalendarEventQueue>) return "ArrayCalendar";
    return "Calendar";
  }
};
TYPED_TEST_SUITE(EventQueueContract, Queues, QueueName);

TYPED_TEST(EventQueueContract, EqualTimesPopInInsertionOrder) {
  // Interleaved times, so each time's events are not inserted back to back.
  for (int i = 0; i < 3000; ++i) this->Add(NanoSeconds(100 * (i % 3)), i);
  const std::vector<int> got = this->Drain();
  ASSERT_EQ(got.size(), 3000u);
  for (size_t k = 0; k < got.size(); ++k) {
    const int want = static_cast<int>(3 * (k % 1000) + k / 1000);  // time 0's, then 100's, ...
    ASSERT_EQ(got[k], want) << k;
  }
}

TYPED_TEST(EventQueueContract, AnEventAtTheCurrentTimeRunsAfterThoseQueuedForIt) {
  // Event 0 at t = 5 inserts event 99 at t = 5: it runs after 1..9, which
  // were queued for t = 5 before it.
  auto& q = this->queue_;
  q.Insert(NanoSeconds(5), [this] {
    this->ran_.push_back(0);
    this->Add(NanoSeconds(5), 99);
  });
  for (int i = 1; i < 10; ++i) this->Add(NanoSeconds(5), i);
  this->Add(NanoSeconds(6), 100);
  EXPECT_EQ(this->Drain(), (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 99, 100}));
}

TYPED_TEST(EventQueueContract, CancelledEventsNeverRunAndTheOthersKeepTheirOrder) {
  auto& q = this->queue_;
  std::vector<EventId> ids;
  for (int i = 0; i < 20; ++i) ids.push_back(this->Add(NanoSeconds(i < 10 ? 7 : 3), i));
  for (int i : {0, 4, 9, 10, 19}) {
    EXPECT_TRUE(q.IsPending(ids[i]));
    EXPECT_TRUE(q.Cancel(ids[i])) << i;
    EXPECT_FALSE(q.IsPending(ids[i]));
    EXPECT_FALSE(q.Cancel(ids[i])) << "cancelled twice: " << i;
  }
  EXPECT_EQ(q.Size(), 15u);
  EXPECT_EQ(q.NextTime(), NanoSeconds(3));
  EXPECT_EQ(this->Drain(), (std::vector<int>{11, 12, 13, 14, 15, 16, 17, 18, 1, 2, 3, 5, 6, 7, 8}));
  for (const EventId& id : ids) EXPECT_FALSE(q.Cancel(id));
}

TYPED_TEST(EventQueueContract, ARescheduledEventTakesItsPlaceByItsNewInsertion) {
  // Rescheduling is cancel + insert (as a MAC restarts a timer): at the same
  // time it goes behind the events already queued there; earlier, it runs
  // first.
  auto& q = this->queue_;
  EventId a = this->Add(NanoSeconds(10), 1);
  this->Add(NanoSeconds(10), 2);
  EventId c = this->Add(NanoSeconds(10), 3);
  ASSERT_TRUE(q.Cancel(a));
  a = this->Add(NanoSeconds(10), 1);
  ASSERT_TRUE(q.Cancel(c));
  c = this->Add(NanoSeconds(9), 3);
  EXPECT_EQ(this->Drain(), (std::vector<int>{3, 2, 1}));
  EXPECT_FALSE(q.IsPending(a));
  EXPECT_FALSE(q.IsPending(c));
}

TYPED_TEST(EventQueueContract, OldHandlesNeverNameTheEventThatReusesTheirSlot) {
  auto& q = this->queue_;
  const EventId ran_id = this->Add(NanoSeconds(1), 1);
  this->Drain();
  const EventId cancelled = this->Add(NanoSeconds(2), 2);
  ASSERT_TRUE(q.Cancel(cancelled));
  // Slots are reused last in, first out: the next insertions take the same slots.
  const EventId next = this->Add(NanoSeconds(3), 3);
  const EventId after = this->Add(NanoSeconds(3), 4);
  EXPECT_TRUE(next.slot == cancelled.slot || after.slot == cancelled.slot);
  EXPECT_TRUE(next.slot == ran_id.slot || after.slot == ran_id.slot);
  EXPECT_FALSE(q.IsPending(ran_id));
  EXPECT_FALSE(q.IsPending(cancelled));
  EXPECT_FALSE(q.Cancel(ran_id));
  EXPECT_FALSE(q.Cancel(cancelled));
  EXPECT_TRUE(q.IsPending(next));
  EXPECT_TRUE(q.IsPending(after));
  EXPECT_EQ(this->Drain(), (std::vector<int>{3, 4}));
}

template <class Queue>
struct ContractHold {
  Queue* q;
  Time* now;
  RandomStream* rng;
  void operator()() const {
    q->Insert(*now + NanoSeconds(static_cast<int64_t>(rng->Exponential(1e6))), *this);
  }
};

TYPED_TEST(EventQueueContract, TheHoldModelDoesNotAllocateOnceWarm) {
  auto& q = this->queue_;
  RandomStream rng(1, 1, "hold");
  Time now;
  auto set_now = [&now](Time t) { now = t; };
  for (int i = 0; i < 1000; ++i) {
    q.Insert(NanoSeconds(static_cast<int64_t>(rng.Exponential(1e6))),
             ContractHold<TypeParam>{&q, &now, &rng});
  }
  for (int i = 0; i < 100000; ++i) q.PopAndRun(set_now);  // warm-up, adaptations
  test::AllocationScope allocs;
  for (int i = 0; i < 200000; ++i) q.PopAndRun(set_now);
  EXPECT_EQ(allocs.Count(), 0u);
  EXPECT_EQ(q.Size(), 1000u);
}

}  // namespace
}  // namespace swarmnet
