#include "core/job_slots.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <future>
#include <thread>
#include <vector>

#include "core/job_pool.hpp"

namespace bs {
namespace {

struct Value {
  std::vector<int> items;
  bool done = false;
};

// Holds a pool thread until released.
struct Gate {
  std::promise<void> release;
  std::shared_future<void> open = release.get_future().share();
  void hold(JobPool& pool) {
    pool.submit([f = open] { f.wait(); });
  }
};

// Spins until `flag` is set (with a generous bound, so a bug fails instead of hanging).
bool wait_for(const std::atomic<bool>& flag) {
  for (int i = 0; i < 200000 && !flag.load(); ++i) std::this_thread::sleep_for(std::chrono::microseconds(50));
  return flag.load();
}

TEST(JobSlots, OnlyTheLatestQueuedJobRunsAndLands) {
  JobPool pool(1);
  JobSlots<Value> slots(pool);
  Gate gate;
  gate.hold(pool);
  EXPECT_EQ(slots.next_generation(7), 1u);
  std::atomic<int> ran{0};
  for (int v : {1, 2, 3}) {
    const std::uint64_t gen = slots.submit(7, [&, v](JobRun<Value>& run) {
      ran.fetch_add(1);
      EXPECT_EQ(run.generation(), 3u);
      EXPECT_TRUE(run.publish([&](Value& r) { r.items.push_back(v); }));
    });
    EXPECT_EQ(gen, std::uint64_t(v));
  }
  EXPECT_EQ(slots.next_generation(7), 4u);
  EXPECT_TRUE(slots.busy());
  EXPECT_FLOAT_EQ(slots.progress(), 0.0f);
  gate.release.set_value();
  slots.wait_idle();
  EXPECT_FALSE(slots.busy());
  EXPECT_FLOAT_EQ(slots.progress(), 1.0f);
  EXPECT_EQ(ran.load(), 1);
  EXPECT_EQ(slots.jobs_run(), 1u);
  std::vector<int> got;
  EXPECT_TRUE(slots.take(7, [&](Value& r) { got = r.items; }));
  EXPECT_EQ(got, std::vector<int>{3});
  EXPECT_FALSE(slots.take(8, [&](Value&) { ADD_FAILURE(); }));
}

TEST(JobSlots, ARunningJobSupersededIsCancelledAndItsResultNeverLands) {
  JobPool pool(2);
  JobSlots<Value> slots(pool);
  std::atomic<bool> started{false}, saw_cancel{false}, second_ran{false};
  std::atomic<int> inside{0}, most_inside{0};
  auto enter = [&] {
    const int now = inside.fetch_add(1) + 1;
    int seen = most_inside.load();
    while (now > seen && !most_inside.compare_exchange_weak(seen, now)) {
    }
  };
  slots.submit(1, [&](JobRun<Value>& run) {
    enter();
    EXPECT_TRUE(run.publish([](Value& r) { r.items.push_back(1); }));  // streams in
    started = true;
    while (!run.control().cancelled()) std::this_thread::yield();
    saw_cancel = true;
    // Too late: a newer job owns the slot.
    EXPECT_FALSE(run.publish([](Value& r) { r.items.push_back(-1); }));
    inside.fetch_sub(1);
  });
  ASSERT_TRUE(wait_for(started));
  std::vector<int> streamed;
  slots.take(1, [&](Value& r) { streamed = r.items; });
  EXPECT_EQ(streamed, std::vector<int>{1});
  slots.submit(1, [&](JobRun<Value>& run) {
    enter();
    EXPECT_FALSE(run.control().cancelled());  // the flag was lowered for this job
    second_ran = true;
    run.publish([](Value& r) {
      r.items.push_back(2);
      r.done = true;
    });
    inside.fetch_sub(1);
  });
  // The first job's streamed item went with the supersede (the second job may have
  // published already).
  slots.take(1, [&](Value& r) { EXPECT_TRUE(r.items.empty() || r.items == std::vector<int>{2}); });
  slots.wait_idle();
  EXPECT_TRUE(saw_cancel.load());
  EXPECT_TRUE(second_ran.load());
  EXPECT_EQ(most_inside.load(), 1);  // a key's jobs never overlap, even on two threads
  Value got;
  slots.take(1, [&](Value& r) { got = r; });
  EXPECT_EQ(got.items, std::vector<int>{2});
  EXPECT_TRUE(got.done);
  EXPECT_EQ(slots.jobs_run(), 2u);
}

TEST(JobSlots, CountsOutstandingJobsAndAveragesProgress) {
  JobPool pool(2);
  JobSlots<Value> slots(pool);
  std::promise<void> go;
  std::shared_future<void> released = go.get_future().share();
  std::atomic<bool> reported{false};
  slots.submit(1, [&](JobRun<Value>& run) {
    run.control().report(0.5f);
    reported = true;
    released.wait();
  });
  ASSERT_TRUE(wait_for(reported));
  EXPECT_TRUE(slots.busy());
  EXPECT_FLOAT_EQ(slots.progress(), 0.5f);
  // A second key, held behind a gate: its progress is 0 until it runs.
  Gate gate;
  gate.hold(pool);
  slots.submit(2, [](JobRun<Value>& run) { run.control().report(7.0f); });  // clamped
  EXPECT_FLOAT_EQ(slots.progress(), 0.25f);
  go.set_value();
  gate.release.set_value();
  slots.wait_idle();
  EXPECT_FALSE(slots.busy());
  EXPECT_FLOAT_EQ(slots.progress(), 1.0f);
  // Many jobs over many keys: all counted, all waited for.
  std::atomic<int> ran{0};
  for (std::uint32_t k = 0; k < 200; ++k) slots.submit(k, [&](JobRun<Value>&) { ran.fetch_add(1); });
  slots.wait_idle();
  EXPECT_EQ(ran.load(), 200);
  EXPECT_FALSE(slots.busy());
}

TEST(JobSlots, TheControlIsTheKeysAndSurvivesItsJobs) {
  // A long-lived computation keeps the control of its first job (an incremental mesher):
  // it must see later jobs' cancels too.
  JobPool pool(1);
  JobSlots<Value> slots(pool);
  JobControl kept;
  slots.submit(3, [&](JobRun<Value>& run) { kept = run.control(); });
  slots.wait_idle();
  EXPECT_FALSE(kept.cancelled());
  Gate gate;
  gate.hold(pool);
  slots.submit(3, [&](JobRun<Value>& run) { EXPECT_EQ(run.control().cancel_flag, kept.cancel_flag); });
  EXPECT_TRUE(kept.cancelled());  // raised by the submit, for whatever job is running
  gate.release.set_value();
  slots.wait_idle();
  EXPECT_FALSE(kept.cancelled());  // lowered when the new job started
}

TEST(JobSlots, DropCancelsAndForgets) {
  JobPool pool(1);
  JobSlots<Value> slots(pool);
  Gate gate;
  gate.hold(pool);
  std::atomic<int> ran{0};
  slots.submit(5, [&](JobRun<Value>&) { ran.fetch_add(1); });
  slots.drop(5);
  EXPECT_FALSE(slots.take(5, [](Value&) { ADD_FAILURE(); }));
  EXPECT_FLOAT_EQ(slots.progress(), 1.0f);
  EXPECT_TRUE(slots.busy());  // the dropped job still has to leave the queue
  EXPECT_EQ(slots.next_generation(5), 1u);
  gate.release.set_value();
  slots.wait_idle();
  EXPECT_EQ(ran.load(), 0);
  EXPECT_EQ(slots.jobs_run(), 0u);
}

TEST(JobSlots, DestructorCancelsAndWaits) {
  JobPool pool(2);
  std::atomic<bool> started{false}, returned{false};
  {
    JobSlots<Value> slots(pool);
    slots.submit(1, [&](JobRun<Value>& run) {
      started = true;
      while (!run.control().cancelled()) std::this_thread::yield();
      std::this_thread::sleep_for(std::chrono::milliseconds(20));  // winding down takes a while
      returned = true;
    });
    slots.submit(2, [&](JobRun<Value>&) {});  // another key: waited for as well
    ASSERT_TRUE(wait_for(started));
  }
  EXPECT_TRUE(returned.load());
}

}  // namespace
}  // namespace bs
