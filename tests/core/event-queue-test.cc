// The pending-event set (sim-core/include/swarmnet/core/event-queue.h) on its
// cancel-heavy path: when cancelled keys outnumber live ones (and exceed
// 1024) Cancel purges them and rebuilds the heap (PurgeStale, SiftDown).
// Checked against a reference model, a std::map keyed by (time, insertion
// number): the order the queue promises (earliest first, equal times FIFO),
// with cancelled events removed.
#include "swarmnet/core/event-queue.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <map>
#include <utility>
#include <vector>

#include "swarmnet/core/random.h"

namespace swarmnet {
namespace {

TEST(EventQueue, PurgeTriggersWhenStaleKeysOutnumberLiveOnes) {
  // 3000 events at one time (a FIFO tie) and every third one kept: 2000
  // cancellations. Cancel k leaves k stale keys and 3000 - k live events;
  // the purge rule (stale > 1024 and stale > live) first holds at k = 1501.
  EventQueue q;
  std::vector<EventId> ids;
  std::vector<int> ran;
  for (int i = 0; i < 3000; ++i) {
    ids.push_back(q.Insert(NanoSeconds(5), [&ran, i] { ran.push_back(i); }));
  }
  size_t cancelled = 0;
  for (int i = 0; i < 3000; ++i) {
    if (i % 3 == 0) continue;
    ASSERT_TRUE(q.Cancel(ids[i]));
    ++cancelled;
    if (cancelled <= 1500) {
      EXPECT_EQ(q.HeapSizeForTesting(), 3000u) << "no purge before cancel 1501";
    } else if (cancelled == 1501) {
      // Purged: only live keys are left in the heap.
      EXPECT_EQ(q.HeapSizeForTesting(), q.Size());
      EXPECT_EQ(q.Size(), 1499u);
    }
  }
  // 499 cancellations after the purge stay in the heap as stale keys.
  EXPECT_EQ(q.Size(), 1000u);
  EXPECT_EQ(q.HeapSizeForTesting(), 1499u);
  for (int i = 0; i < 3000; ++i) {
    EXPECT_EQ(q.IsPending(ids[i]), i % 3 == 0) << i;  // the purge kept exactly the survivors
    if (i % 3 != 0) {
      EXPECT_FALSE(q.Cancel(ids[i])) << i;
    }
  }
  while (!q.Empty()) q.PopAndRun([](Time t) { EXPECT_EQ(t, NanoSeconds(5)); });
  // Survivors run once each, in insertion order.
  ASSERT_EQ(ran.size(), 1000u);
  for (size_t k = 0; k < ran.size(); ++k) EXPECT_EQ(ran[k], static_cast<int>(3 * k));
}

TEST(EventQueue, PurgeRebuildsTheHeapInTimeThenInsertionOrder) {
  // Times in descending blocks so that the compacted array is far from a
  // heap: the rebuild (SiftDown from the last parent) must restore it.
  EventQueue q;
  std::vector<EventId> ids;
  std::vector<std::pair<int64_t, int>> ran;
  for (int i = 0; i < 4000; ++i) {
    const int64_t t = 1000 - (i / 8);  // blocks of 8 equal times, later blocks earlier
    ids.push_back(q.Insert(NanoSeconds(t), [&ran, t, i] { ran.emplace_back(t, i); }));
  }
  for (int i = 0; i < 4000; ++i) {
    if (i % 4 != 1) q.Cancel(ids[i]);
  }
  EXPECT_LT(q.HeapSizeForTesting(), 4000u);  // a purge happened
  std::vector<int64_t> popped_at;
  while (!q.Empty()) q.PopAndRun([&](Time t) { popped_at.push_back(t.NanoSeconds()); });
  ASSERT_EQ(ran.size(), 1000u);
  for (size_t k = 0; k < ran.size(); ++k) {
    EXPECT_EQ(popped_at[k], ran[k].first);
    EXPECT_EQ(ran[k].second % 4, 1);
    if (k > 0) {
      EXPECT_TRUE(ran[k - 1].first < ran[k].first ||
                  (ran[k - 1].first == ran[k].first && ran[k - 1].second < ran[k].second))
          << k;
    }
  }
}

// Random schedules against the reference model: inserts with many equal
// times, cancellations in bursts (so purges happen again and again), pops,
// and callbacks that themselves insert and cancel.
class Driver {
 public:
  explicit Driver(uint64_t seed) : rng_(seed, 1, "event-queue-test") {}

  void Insert(int64_t t) {
    const int token = static_cast<int>(events_.size());
    const EventId id = q_.Insert(NanoSeconds(t), [this, token] { OnRun(token); });
    const Key key{t, next_order_++};
    events_.push_back({id, key, State::kPending});
    model_.emplace(key, token);
    pos_.push_back(pending_.size());
    pending_.push_back(token);
  }

  void CancelRandom() {
    if (pending_.empty()) return;
    const int token = pending_[Pick(pending_.size())];
    const size_t heap_before = q_.HeapSizeForTesting();
    ASSERT_TRUE(q_.Cancel(events_[token].id)) << token;
    if (q_.HeapSizeForTesting() < heap_before) {
      ++purges_;
      EXPECT_EQ(q_.HeapSizeForTesting(), q_.Size());  // a purge leaves no stale key
    }
    EXPECT_FALSE(q_.IsPending(events_[token].id));
    EXPECT_FALSE(q_.Cancel(events_[token].id));
    events_[token].state = State::kCancelled;
    model_.erase(events_[token].key);
    RemovePending(token);
  }

  // An event that already ran or was cancelled: Cancel must say no.
  void CancelGone() {
    if (gone_.empty()) return;
    const int token = gone_[Pick(gone_.size())];
    EXPECT_FALSE(q_.IsPending(events_[token].id));
    EXPECT_FALSE(q_.Cancel(events_[token].id));
  }

  void Pop() {
    if (model_.empty()) {
      EXPECT_TRUE(q_.Empty());
      return;
    }
    const auto first = model_.begin();
    ASSERT_EQ(q_.NextTime(), NanoSeconds(first->first.time));
    expected_ = first->second;
    model_.erase(first);
    RemovePending(expected_);
    bool ran = false;
    q_.PopAndRun([&](Time t) {
      EXPECT_EQ(t, NanoSeconds(events_[expected_].key.time));
      now_ = t.NanoSeconds();
      ran = true;
    });
    EXPECT_TRUE(ran);
  }

  void Step(double p_insert, double p_cancel) {
    const double u = rng_.Uniform();
    if (u < p_insert) {
      Insert(now_ + rng_.Integer(0, 12));  // 13 distinct times: ties all the time
    } else if (u < p_insert + p_cancel) {
      CancelRandom();
    } else if (u < p_insert + p_cancel + 0.02) {
      CancelGone();
    } else {
      Pop();
    }
    ASSERT_EQ(q_.Size(), model_.size());
    ASSERT_EQ(q_.Empty(), model_.empty());
    ASSERT_GE(q_.HeapSizeForTesting(), q_.Size());
  }

  void Drain() {
    while (!model_.empty()) Pop();
    EXPECT_TRUE(q_.Empty());
  }

  void CheckEveryEventAccountedFor() const {
    for (size_t token = 0; token < events_.size(); ++token) {
      EXPECT_NE(events_[token].state, State::kPending) << token;
    }
  }

  size_t Purges() const { return purges_; }
  size_t Events() const { return events_.size(); }
  size_t Pending() const { return model_.size(); }

 private:
  struct Key {
    int64_t time;
    uint64_t order;
    friend auto operator<=>(const Key&, const Key&) = default;
  };
  enum class State { kPending, kRan, kCancelled };
  struct Event {
    EventId id;
    Key key;
    State state;
  };

  size_t Pick(size_t n) {
    return static_cast<size_t>(rng_.Integer(0, static_cast<int64_t>(n) - 1));
  }

  void RemovePending(int token) {
    const size_t i = pos_[token];
    const int last = pending_.back();
    pending_[i] = last;
    pos_[last] = i;
    pending_.pop_back();
    pos_[token] = std::numeric_limits<size_t>::max();
    gone_.push_back(token);
  }

  void OnRun(int token) {
    EXPECT_EQ(token, expected_) << "ran out of order";
    EXPECT_EQ(events_[token].state, State::kPending) << "a cancelled or finished event ran";
    EXPECT_FALSE(q_.IsPending(events_[token].id));  // not pending while it runs
    events_[token].state = State::kRan;
    // Callbacks schedule and cancel too (a MAC timeout cancelled by the
    // frame that answers it); the model follows.
    const double u = rng_.Uniform();
    if (u < 0.3) {
      Insert(now_ + rng_.Integer(0, 12));
    } else if (u < 0.5) {
      CancelRandom();
    }
  }

  RandomStream rng_;
  EventQueue q_;
  std::map<Key, int> model_;  // the reference: what must run, in order
  std::vector<Event> events_;
  std::vector<int> pending_, gone_;
  std::vector<size_t> pos_;
  uint64_t next_order_ = 0;
  int64_t now_ = 0;
  int expected_ = -1;
  size_t purges_ = 0;
};

TEST(EventQueue, RandomSchedulesMatchTheReferenceModel) {
  size_t purges = 0;
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    Driver d(seed);
    // Rounds of: fill the queue, then cancel most of it (the MAC pattern of
    // timeouts cancelled far more often than they fire), with pops mixed in.
    for (int round = 0; round < 4; ++round) {
      while (d.Pending() < 2500) {
        d.Step(0.8, 0.1);
        if (::testing::Test::HasFatalFailure()) return;
      }
      while (d.Pending() > 100) {
        d.Step(0.05, 0.85);
        if (::testing::Test::HasFatalFailure()) return;
      }
    }
    for (int k = 0; k < 3000; ++k) {
      d.Step(0.34, 0.33);
      if (::testing::Test::HasFatalFailure()) return;
    }
    d.Drain();
    d.CheckEveryEventAccountedFor();
    EXPECT_GT(d.Purges(), 0u) << "seed " << seed;
    purges += d.Purges();
  }
  // The schedules do drive the purge path, many times over.
  EXPECT_GE(purges, 12u * 4);
}

}  // namespace
}  // namespace swarmnet
