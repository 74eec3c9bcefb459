#include "core/job_pool.hpp"

#include "core/log.hpp"

#include <exception>

namespace bs {

JobPool::JobPool(unsigned threads) {
  if (threads == 0) {
    const unsigned hw = std::thread::hardware_concurrency();
    threads = hw > 1 ? hw - 1 : 1;
  }
  for (unsigned i = 0; i < threads; ++i) m_threads.emplace_back([this] { worker(); });
}

JobPool::~JobPool() {
  {
    std::lock_guard lock(m_mutex);
    m_stop = true;
  }
  m_wake.notify_all();
  for (auto& t : m_threads) t.join();
}

void JobPool::submit(std::function<void()> job) {
  {
    std::lock_guard lock(m_mutex);
    m_queue.push_back(std::move(job));
  }
  m_wake.notify_one();
}

void JobPool::wait_idle() {
  std::unique_lock lock(m_mutex);
  m_idle.wait(lock, [this] { return m_queue.empty() && m_running == 0; });
}

void JobPool::worker() {
  for (;;) {
    std::function<void()> job;
    {
      std::unique_lock lock(m_mutex);
      m_wake.wait(lock, [this] { return m_stop || !m_queue.empty(); });
      if (m_stop && m_queue.empty()) return;
      job = std::move(m_queue.front());
      m_queue.pop_front();
      ++m_running;
    }
    // A job that throws must not take the kiosk down with it.
    try {
      job();
    } catch (const std::exception& e) {
      log::error(std::string("background job failed: ") + e.what());
    } catch (...) {
      log::error("background job failed with an unknown exception");
    }
    {
      std::lock_guard lock(m_mutex);
      --m_running;
    }
    m_idle.notify_all();
  }
}

}  // namespace bs
