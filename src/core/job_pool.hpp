#pragma once
// A fixed set of worker threads that run submitted jobs in order of submission. Meshing
// and synthesis run here, off the UI thread; they poll their JobControl to stop early
// when a newer edit supersedes them.
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace bs {

class JobPool {
public:
  // threads == 0 picks hardware_concurrency - 1 (at least 1): one core stays for the UI.
  explicit JobPool(unsigned threads = 0);
  ~JobPool();
  JobPool(const JobPool&) = delete;
  JobPool& operator=(const JobPool&) = delete;

  void submit(std::function<void()> job);
  // Blocks until every job submitted so far has finished (tests and headless replay use
  // this to make asynchronous results land at a deterministic step).
  void wait_idle();
  unsigned thread_count() const { return unsigned(m_threads.size()); }

private:
  void worker();
  std::mutex m_mutex;
  std::condition_variable m_wake;
  std::condition_variable m_idle;
  std::deque<std::function<void()>> m_queue;
  std::vector<std::thread> m_threads;
  unsigned m_running = 0;
  bool m_stop = false;
};

}  // namespace bs
