#include "core/job_control.hpp"
#include "core/job_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>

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
