#include "core/job_pool.hpp"

#include "core/log.hpp"

#include <algorithm>
#include <exception>

namespace bs {

unsigned JobPool::default_threads() { return std::max(2u, std::thread::hardware_concurrency()); }

JobPool::JobPool(unsigned threads) {
  if (threads == 0) threads = default_threads();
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

void JobPool::submit(std::function<void()> job) { push(std::move(job), false); }

void JobPool::submit_ahead(std::function<void()> job) { push(std::move(job), true); }

void JobPool::push(std::function<void()> job, bool ahead) {
  {
    std::lock_guard lock(m_mutex);
    if (ahead)
      m_queue.push_front(std::move(job));
    else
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
