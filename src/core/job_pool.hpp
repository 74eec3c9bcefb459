#pragma once
// The one set of worker threads of the program: every background computation (meshing,
// container fillings, the helpers of parallel_for) runs here, off the UI thread; nothing
// else starts a thread. Jobs run in order of submission, except submit_ahead's, which go
// before those still queued. Long jobs poll their JobControl to stop early when a newer
// edit supersedes them; per-key bookkeeping of such jobs is core/job_slots.hpp.
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace bs {

class JobPool {
public:
  // threads == 0 picks default_threads().
  explicit JobPool(unsigned threads = 0);
  // Runs what is still queued, then joins the threads.
  ~JobPool();
  JobPool(const JobPool&) = delete;
  JobPool& operator=(const JobPool&) = delete;

  // hardware_concurrency, at least 2. Not one less for the UI thread: it mostly waits for
  // the display, and it joins in the loops it parallelises itself (parallel_for); at
  // least 2 so that a long filling never keeps meshing waiting, even on a single core.
  static unsigned default_threads();

  // A job that throws is logged; the pool carries on.
  void submit(std::function<void()> job);
  // Queued before every job not yet started: for work that joins a job already running
  // (parallel_for's helpers), so that it finishes before new work begins.
  void submit_ahead(std::function<void()> job);
  // Blocks until every job submitted so far has finished.
  void wait_idle();
  unsigned thread_count() const { return unsigned(m_threads.size()); }

private:
  void worker();
  void push(std::function<void()> job, bool ahead);
  std::mutex m_mutex;
  std::condition_variable m_wake;
  std::condition_variable m_idle;
  std::deque<std::function<void()>> m_queue;
  std::vector<std::thread> m_threads;
  unsigned m_running = 0;
  bool m_stop = false;
};

}  // namespace bs
