#include "core/parallel_for.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>

#include "core/job_pool.hpp"

namespace bs {

namespace {

// Shared by the caller and its helpers. `body` and `job` point into the caller's frame:
// they may be read only by a lane that registered in `active` before the loop closed.
struct Loop {
  const ParallelBody* body = nullptr;
  const JobControl* job = nullptr;
  std::size_t count = 0;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::condition_variable idle;
  unsigned active = 0;  // helpers inside run(); guarded by mutex
  bool closed = false;  // guarded by mutex: the caller has left (or is leaving) the loop
  std::size_t error_index = std::numeric_limits<std::size_t>::max();  // guarded by mutex
  std::exception_ptr error;                                             // guarded by mutex

  void run(unsigned lane) {
    while (!stop.load(std::memory_order_relaxed)) {
      if (job->cancelled()) {
        stop = true;
        return;
      }
      const std::size_t i = next.fetch_add(1);
      if (i >= count) return;
      try {
        (*body)(i, lane);
      } catch (...) {
        std::lock_guard lock(mutex);
        if (i < error_index) {
          error_index = i;
          error = std::current_exception();
        }
        stop = true;
      }
    }
  }
};

}  // namespace

unsigned parallel_lanes(const JobPool* pool, unsigned max_helpers) {
  return 1 + (pool ? std::min(pool->thread_count(), max_helpers) : 0u);
}

bool parallel_for(JobPool* pool, std::size_t count, const JobControl& job, const ParallelBody& body,
                  unsigned max_helpers) {
  const std::size_t helpers = std::min<std::size_t>(parallel_lanes(pool, max_helpers) - 1, count > 0 ? count - 1 : 0);
  if (helpers == 0) {
    for (std::size_t i = 0; i < count; ++i) {
      if (job.cancelled()) return false;
      body(i, 0);
    }
    return true;
  }
  auto loop = std::make_shared<Loop>();
  loop->body = &body;
  loop->job = &job;
  loop->count = count;
  for (std::size_t h = 1; h <= helpers; ++h) {
    pool->submit_ahead([loop, lane = unsigned(h)] {
      {
        std::lock_guard lock(loop->mutex);
        if (loop->closed) return;  // started too late: the caller has done everything
        ++loop->active;
      }
      loop->run(lane);
      std::lock_guard lock(loop->mutex);
      if (--loop->active == 0) loop->idle.notify_all();
    });
  }
  loop->run(0);
  {
    // Every index is taken (or the loop stopped): close it to helpers not yet in, and wait
    // for those that are to finish the indices they hold.
    std::unique_lock lock(loop->mutex);
    loop->closed = true;
    loop->idle.wait(lock, [&] { return loop->active == 0; });
    if (loop->error) std::rethrow_exception(loop->error);
  }
  // Every index handed out has run (a lane that saw the cancel took none), so the loop is
  // complete iff all were handed out, even when the cancel came after the last one.
  return loop->next.load() >= count;
}

}  // namespace bs
