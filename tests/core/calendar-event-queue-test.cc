// The calendar queues (sim-core/include/swarmnet/core/calendar-event-queue.h,
// with linked-list buckets, and array-calendar-event-queue.h, with buckets
// of one cache line) against the default 4-ary heap (EventQueue), whose order is itself checked
// against a reference model in event-queue-test.cc: the same random script
// of inserts, cancellations, peeks and pops, with callbacks that insert and
// cancel, must give exactly the same sequence on both queues. Time
// distributions cover ties, the hold model's exponential lead times, lead
// times spread over fifteen decades (which forces the calendar to adapt its
// day length and ring again and again) and the int64 nanosecond clock's
// extremes in arbitrary order.
#include "swarmnet/core/calendar-event-queue.h"

#include <gtest/gtest.h>

#include <type_traits>

#include "swarmnet/core/array-calendar-event-queue.h"

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "alloc-counter.h"
#include "swarmnet/core/event-queue.h"
#include "swarmnet/core/random.h"

namespace swarmnet {
namespace {

enum class Times { kTies, kExponential, kDecades, kExtremes };

// One record per observable outcome: what ran and when, what NextTime said,
// what Cancel answered.
struct Record {
  char what;
  int64_t a;
  int64_t b;
  friend bool operator==(const Record&, const Record&) = default;
};

template <class Queue>
class Script {
 public:
  Script(uint64_t seed, Times times) : rng_(seed, 1, "calendar-queue-test"), times_(times) {}

  std::vector<Record> Run(int steps) {
    for (int i = 0; i < steps; ++i) {
      // Three phases: grow to a few thousand pending, churn, drain.
      const double p_insert = i < steps / 3 ? 0.6 : (i < 2 * steps / 3 ? 0.4 : 0.2);
      const double u = rng_.Uniform();
      if (u < p_insert) {
        Insert(Draw());
      } else if (u < p_insert + 0.08) {
        CancelOne();
      } else if (u < p_insert + 0.081) {
        // A burst: cancel about half of what is pending, so stale keys
        // outnumber live ones and the queue purges them.
        for (size_t k = 0; k < ids_.size(); k += 2) Cancel(k);
      } else {
        Pop();
      }
      log_.push_back({'n', static_cast<int64_t>(q_.Size()), q_.Empty() ? 1 : 0});
    }
    while (!q_.Empty()) Pop();
    return log_;
  }

 private:
  int64_t Draw() {
    switch (times_) {
      case Times::kTies:
        return now_ + rng_.Integer(0, 3);
      case Times::kExponential:
        return now_ + static_cast<int64_t>(rng_.Exponential(1e6));
      case Times::kDecades: {
        const int64_t decade = rng_.Integer(0, 15);
        int64_t scale = 1;
        for (int64_t k = 0; k < decade; ++k) scale *= 10;
        return now_ + rng_.Integer(0, scale);
      }
      case Times::kExtremes: {
        constexpr int64_t kMin = std::numeric_limits<int64_t>::min();
        constexpr int64_t kMax = std::numeric_limits<int64_t>::max();
        static constexpr int64_t kPoints[] = {kMin, kMin + 1, -1, 0, 1, kMax - 1, kMax};
        // Not relative to now: the queue accepts any time in any order.
        if (rng_.Bernoulli(0.5)) return kPoints[rng_.Integer(0, 6)];
        return rng_.Integer(kMin, kMax);
      }
    }
    return 0;
  }

  void Insert(int64_t t) {
    const int token = static_cast<int>(ids_.size());
    ids_.push_back(q_.Insert(NanoSeconds(t), [this, token] { OnRun(token); }));
  }

  void Cancel(size_t k) {
    log_.push_back({'c', static_cast<int64_t>(k), q_.Cancel(ids_[k]) ? 1 : 0});
  }
  void CancelOne() {
    if (!ids_.empty()) Cancel(static_cast<size_t>(rng_.Integer(0, ids_.size() - 1)));
  }

  void Pop() {
    if (q_.Empty()) return;
    log_.push_back({'t', q_.NextTime().NanoSeconds(), 0});
    q_.PopAndRun([this](Time t) { now_ = t.NanoSeconds(); });
  }

  void OnRun(int token) {
    log_.push_back({'r', token, now_});
    // Callbacks schedule and cancel too, as protocol code does.
    if (token % 5 == 0) Insert(times_ == Times::kExtremes ? Draw() : now_ + rng_.Integer(0, 2));
    if (token % 7 == 0) Cancel(static_cast<size_t>(token / 2));
  }

  Queue q_;
  RandomStream rng_;
  Times times_;
  int64_t now_ = 0;
  std::vector<EventId> ids_;
  std::vector<Record> log_;
};

template <class Calendar>
void ExpectSameOrder(Times times, uint64_t seeds, int steps) {
  for (uint64_t seed = 1; seed <= seeds; ++seed) {
    const auto want = Script<EventQueue>(seed, times).Run(steps);
    const auto got = Script<Calendar>(seed, times).Run(steps);
    ASSERT_EQ(got.size(), want.size()) << "seed " << seed;
    for (size_t i = 0; i < want.size(); ++i) {
      ASSERT_EQ(got[i], want[i]) << "seed " << seed << ", record " << i << ": '" << got[i].what
                                 << "' " << got[i].a << " " << got[i].b << " instead of '"
                                 << want[i].what << "' " << want[i].a << " " << want[i].b;
    }
  }
}

template <class Calendar>
class CalendarQueues : public ::testing::Test {};
using Calendars = ::testing::Types<CalendarEventQueue, ArrayCalendarEventQueue>;
struct CalendarName {
  template <class Calendar>
  static std::string GetName(int) {
    return std::is_same_v<Calendar, CalendarEventQueue> ? "Lists" : "Arrays";
  }
};
TYPED_TEST_SUITE(CalendarQueues, Calendars, CalendarName);

TYPED_TEST(CalendarQueues, SameOrderAsTheHeapWithTies) {
  ExpectSameOrder<TypeParam>(Times::kTies, 3, 40000);
}
TYPED_TEST(CalendarQueues, SameOrderAsTheHeapWithExponentialLeads) {
  ExpectSameOrder<TypeParam>(Times::kExponential, 3, 40000);
}
TYPED_TEST(CalendarQueues, SameOrderAsTheHeapWithLeadsOverFifteenDecades) {
  ExpectSameOrder<TypeParam>(Times::kDecades, 3, 40000);
}
TYPED_TEST(CalendarQueues, SameOrderAsTheHeapAtTheClocksExtremes) {
  ExpectSameOrder<TypeParam>(Times::kExtremes, 3, 40000);
}

TYPED_TEST(CalendarQueues, EqualTimesPopInInsertionOrder) {
  TypeParam q;
  std::vector<int> ran;
  for (int i = 0; i < 10000; ++i) q.Insert(NanoSeconds(7), [&ran, i] { ran.push_back(i); });
  while (!q.Empty()) q.PopAndRun([](Time t) { EXPECT_EQ(t, NanoSeconds(7)); });
  ASSERT_EQ(ran.size(), 10000u);
  for (int i = 0; i < 10000; ++i) EXPECT_EQ(ran[static_cast<size_t>(i)], i);
}

// The hold model: the queue adapts its day to the mean gap between events
// (1 ms / 10 000 = 100 ns) and its ring to two buckets per pending event,
// and then runs without allocating.
template <class Calendar>
struct Hold {
  Calendar* q;
  int64_t* now;
  RandomStream* rng;
  void operator()() const {
    q->Insert(NanoSeconds(*now + static_cast<int64_t>(rng->Exponential(1e6))), *this);
  }
};

TYPED_TEST(CalendarQueues, HoldModelAdaptsAndDoesNotAllocate) {
  TypeParam q;
  RandomStream rng(1, 1, "hold");
  int64_t now = 0;
  auto set_now = [&now](Time t) { now = t.NanoSeconds(); };
  for (int i = 0; i < 10000; ++i) {
    q.Insert(NanoSeconds(static_cast<int64_t>(rng.Exponential(1e6))),
             Hold<TypeParam>{&q, &now, &rng});
  }
  for (int i = 0; i < 200000; ++i) q.PopAndRun(set_now);
  EXPECT_EQ(q.BucketCountForTesting(), 32768u);
  // 2^6..2^9 ns: 0.64 to 5 mean gaps per day.
  EXPECT_GE(q.DayShiftForTesting(), 6u);
  EXPECT_LE(q.DayShiftForTesting(), 9u);
  test::AllocationScope allocs;
  for (int i = 0; i < 1000000; ++i) q.PopAndRun(set_now);
  EXPECT_EQ(allocs.Count(), 0u);
  EXPECT_EQ(q.Size(), 10000u);
}

TYPED_TEST(CalendarQueues, ClearReleasesCaptures) {
  auto token = std::make_shared<int>(1);
  {
    TypeParam q;
    for (int i = 0; i < 100; ++i) q.Insert(MicroSeconds(i * 37 % 11), [token] {});
    EXPECT_EQ(token.use_count(), 101);
    q.Clear();
    EXPECT_EQ(token.use_count(), 1);
    EXPECT_TRUE(q.Empty());
    q.Insert(MicroSeconds(1), [token] {});
    EXPECT_EQ(q.NextTime(), MicroSeconds(1));
  }
  EXPECT_EQ(token.use_count(), 1);  // the destructor released the last one
}

}  // namespace
}  // namespace swarmnet
