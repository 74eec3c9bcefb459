#include "core/parallel_for.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <future>
#include <memory>
#include <stdexcept>
#include <thread>
#include <vector>

#include "core/job_pool.hpp"
#include "core/rng.hpp"

namespace bs {
namespace {

TEST(ParallelFor, RunsEveryIndexExactlyOnce) {
  for (unsigned threads : {1u, 2u, 4u, 8u}) {
    JobPool pool(threads);
    for (std::size_t n : {0u, 1u, 2u, 3u, 17u, 1000u}) {
      std::vector<std::atomic<int>> hits(n);
      std::atomic<unsigned> max_lane{0};
      const bool complete = parallel_for(&pool, n, JobControl{}, [&](std::size_t i, unsigned lane) {
        hits[i].fetch_add(1);
        unsigned seen = max_lane.load();
        while (lane > seen && !max_lane.compare_exchange_weak(seen, lane)) {
        }
      });
      EXPECT_TRUE(complete);
      for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(hits[i].load(), 1) << "threads " << threads << " n " << n << " i " << i;
      EXPECT_LT(max_lane.load(), parallel_lanes(&pool));
    }
  }
  // No pool: the calling thread alone, lane 0.
  std::vector<int> hits(50, 0);
  EXPECT_TRUE(parallel_for(nullptr, hits.size(), JobControl{}, [&](std::size_t i, unsigned lane) {
    EXPECT_EQ(lane, 0u);
    ++hits[i];
  }));
  for (int h : hits) EXPECT_EQ(h, 1);
  EXPECT_EQ(parallel_lanes(nullptr), 1u);
}

// Results stored by index, with per-lane scratch: the same on every pool size. The work
// per index varies (seeded), so lanes really do interleave differently.
std::vector<double> seeded_work(JobPool* pool) {
  const std::size_t n = 600;
  std::vector<double> out(n, 0.0);
  std::vector<std::vector<double>> scratch(parallel_lanes(pool));
  EXPECT_TRUE(parallel_for(pool, n, JobControl{}, [&](std::size_t i, unsigned lane) {
    Rng rng(1234 + i);
    std::vector<double>& s = scratch[lane];
    s.clear();
    const int steps = 50 + int(rng.below(2000));
    double acc = 0.0;
    for (int k = 0; k < steps; ++k) {
      s.push_back(rng.uniform());
      acc += std::sin(s.back() * double(k + 1));
    }
    out[i] = acc;
  }));
  return out;
}

TEST(ParallelFor, SameResultsOnAnyNumberOfThreads) {
  const std::vector<double> reference = seeded_work(nullptr);
  for (unsigned threads : {1u, 2u, 4u, 8u}) {
    JobPool pool(threads);
    for (int rep = 0; rep < 3; ++rep) EXPECT_TRUE(seeded_work(&pool) == reference) << "threads " << threads;
  }
}

TEST(ParallelFor, NestedInsideAPoolJobOnOneThreadCompletes) {
  JobPool pool(1);
  std::promise<std::size_t> done;
  auto result = done.get_future();
  pool.submit([&] {
    // The pool's only thread is this job: its helpers can only start after it returns.
    std::vector<int> outer(8, 0);
    parallel_for(&pool, outer.size(), JobControl{}, [&](std::size_t i, unsigned) {
      std::vector<int> inner(16, 0);
      parallel_for(&pool, inner.size(), JobControl{}, [&](std::size_t k, unsigned) { inner[k] = 1; });
      for (int v : inner) outer[i] += v;
    });
    std::size_t sum = 0;
    for (int v : outer) sum += std::size_t(v);
    done.set_value(sum);
  });
  ASSERT_EQ(result.wait_for(std::chrono::seconds(30)), std::future_status::ready);
  EXPECT_EQ(result.get(), 8u * 16u);
  pool.wait_idle();  // the late helpers find nothing to do, and touch nothing freed
}

TEST(ParallelFor, LateHelpersDoNotTouchTheCallersState) {
  // Hold the pool's only thread, so every helper starts after its parallel_for returned
  // and its body (on the caller's stack) is gone.
  JobPool pool(1);
  std::promise<void> release;
  std::shared_future<void> gate = release.get_future().share();
  pool.submit([gate] { gate.wait(); });
  std::atomic<int> calls{0};
  for (int rep = 0; rep < 20; ++rep) {
    auto counted = std::make_unique<std::vector<int>>(10, 0);
    EXPECT_TRUE(parallel_for(&pool, counted->size(), JobControl{}, [&](std::size_t i, unsigned lane) {
      EXPECT_EQ(lane, 0u);
      ++(*counted)[i];
      calls.fetch_add(1);
    }));
    for (int c : *counted) EXPECT_EQ(c, 1);
  }
  release.set_value();
  pool.wait_idle();
  EXPECT_EQ(calls.load(), 200);
}

TEST(ParallelFor, CancellationStopsEarly) {
  for (unsigned threads : {1u, 4u}) {
    JobPool pool(threads);
    JobControl job = JobControl::make();
    std::atomic<std::size_t> ran{0};
    const std::size_t n = 100000;
    const bool complete = parallel_for(&pool, n, job, [&](std::size_t i, unsigned) {
      ran.fetch_add(1);
      if (i == 10) job.cancel();
      // Indices are handed out in order, so 10 is taken before any of these: each lane
      // holds at most one of them when the flag goes up.
      while (i > 10 && !job.cancelled()) std::this_thread::yield();
    });
    EXPECT_FALSE(complete);
    // Each lane finishes the index it holds, and takes none after seeing the flag.
    EXPECT_GE(ran.load(), 11u);
    EXPECT_LE(ran.load(), 11u + parallel_lanes(&pool) - 1);
    // Already cancelled: nothing runs.
    ran = 0;
    EXPECT_FALSE(parallel_for(&pool, 10, job, [&](std::size_t, unsigned) { ran.fetch_add(1); }));
    EXPECT_EQ(ran.load(), 0u);
    EXPECT_FALSE(parallel_for(nullptr, 10, job, [&](std::size_t, unsigned) { ran.fetch_add(1); }));
    EXPECT_EQ(ran.load(), 0u);
  }
}

TEST(ParallelFor, ExceptionIsRethrownToTheCallerAndThePoolCarriesOn) {
  for (unsigned threads : {1u, 4u}) {
    JobPool pool(threads);
    try {
      parallel_for(&pool, 1000, JobControl{}, [&](std::size_t i, unsigned) {
        if (i == 5 || i == 6) throw std::runtime_error("index " + std::to_string(i));
      });
      ADD_FAILURE() << "no exception";
    } catch (const std::runtime_error& e) {
      // The lowest index that threw (6 may never have started).
      EXPECT_STREQ(e.what(), "index 5");
    }
    // The pool still works, and so does the next loop.
    std::atomic<int> after{0};
    pool.submit([&] { after = 1; });
    pool.wait_idle();
    EXPECT_EQ(after.load(), 1);
    std::vector<int> hits(100, 0);
    EXPECT_TRUE(parallel_for(&pool, hits.size(), JobControl{}, [&](std::size_t i, unsigned) { hits[i] = 1; }));
    for (int h : hits) EXPECT_EQ(h, 1);
  }
  EXPECT_THROW(parallel_for(nullptr, 3, JobControl{}, [](std::size_t, unsigned) { throw std::logic_error("x"); }),
               std::logic_error);
}

TEST(ParallelFor, MaxHelpersLimitsTheLanes) {
  JobPool pool(4);
  EXPECT_EQ(parallel_lanes(&pool), 5u);
  EXPECT_EQ(parallel_lanes(&pool, 1), 2u);
  EXPECT_EQ(parallel_lanes(&pool, 0), 1u);
  std::atomic<unsigned> max_lane{0};
  parallel_for(&pool, 500, JobControl{}, [&](std::size_t, unsigned lane) {
    unsigned seen = max_lane.load();
    while (lane > seen && !max_lane.compare_exchange_weak(seen, lane)) {
    }
  }, 1);
  EXPECT_LE(max_lane.load(), 1u);
}

}  // namespace
}  // namespace bs
