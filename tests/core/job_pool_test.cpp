#include "core/job_control.hpp"
#include "core/job_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <future>
#include <stdexcept>
#include <vector>

namespace bs {

TEST(JobPool, RunsEveryJobAndWaitsIdle) {
  JobPool pool(2);
  std::atomic<int> count{0};
  for (int i = 0; i < 100; ++i) pool.submit([&] { count.fetch_add(1); });
  pool.wait_idle();
  EXPECT_EQ(count.load(), 100);
}

TEST(JobPool, ThrowingJobDoesNotKillThePool) {
  JobPool pool(1);
  std::atomic<int> count{0};
  pool.submit([] { throw std::runtime_error("boom"); });
  pool.submit([&] { count = 1; });
  pool.wait_idle();
  EXPECT_EQ(count.load(), 1);
}

TEST(JobPool, SubmitAheadGoesBeforeQueuedJobs) {
  JobPool pool(1);
  std::promise<void> release;
  std::shared_future<void> gate = release.get_future().share();
  pool.submit([gate] { gate.wait(); });
  std::vector<int> order;  // only the pool's one thread writes it
  pool.submit([&] { order.push_back(1); });
  pool.submit([&] { order.push_back(2); });
  pool.submit_ahead([&] { order.push_back(0); });
  release.set_value();
  pool.wait_idle();
  EXPECT_EQ(order, (std::vector<int>{0, 1, 2}));
}

TEST(JobPool, DefaultSizeIsAtLeastTwo) {
  EXPECT_GE(JobPool::default_threads(), 2u);
  JobPool pool;
  EXPECT_EQ(pool.thread_count(), JobPool::default_threads());
}

TEST(JobControl, CancelIsSeenByACopy) {
  JobControl c = JobControl::make();
  JobControl copy = c;
  EXPECT_FALSE(copy.cancelled());
  c.cancel();
  EXPECT_TRUE(copy.cancelled());
  JobControl none;
  EXPECT_FALSE(none.cancelled());
}

}  // namespace bs
