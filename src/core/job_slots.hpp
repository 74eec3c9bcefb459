#pragma once
// JobSlots<Result>: the background jobs of a service that keeps derived data in step with
// its input (a mesh per shape, the clones of a filling), one slot per key (the id of what
// the job derives). The one place where job generations, cancellation, "only the latest
// result lands", outstanding counts, progress and waiting are kept; the services hold
// none of it themselves.
//
// submit(key, work) queues a job on the pool and supersedes the key's previous one: the
// previous job's cancel flag is raised, whatever it publishes from then on is refused,
// and the slot's Result is reset to Result{} at once. Generations of a key count 1, 2, ...
// (next_generation(key) is the one the next submit gets). A job superseded before it
// starts never calls `work`. The jobs of one key run one after another (the next starts
// when the previous has returned), so `work` may keep per-key state between jobs (an
// incremental mesher) without a lock of its own.
//
// Inside a job, work(run): run.control() is the key's JobControl, the same object for
// every job of the key (so a long-lived computation may keep it): cancelled() while the
// job is superseded or the key dropped; report(f) sets the slot's progress (f in [0, 1];
// ignored from a superseded job). run.publish(f) calls f(result) under the slot's lock if
// the job is still the key's latest and returns true; otherwise it returns false and f is
// not called. take(key, f) gives the owner the same lock and result (what the latest job
// has published so far: results may stream in).
//
// busy(): some job of this set has not returned (superseded and dropped ones included);
// wait_idle() blocks until none is left; progress(): the mean progress of the keys whose
// latest job has not returned, 1 when there is none; jobs_run(): jobs that got to `work`.
// drop(key) cancels the key's job and forgets the slot (a later submit starts again at
// generation 1). The destructor drops every key and waits for every job.
//
// Threading: a job runs on a pool thread and may use only its JobRun; every other member
// is for one thread, the owner's (the UI thread). The pool must outlive this object.
#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <utility>

#include "core/job_control.hpp"
#include "core/job_pool.hpp"

namespace bs {

namespace detail {

// What the jobs of all keys share: the outstanding count.
struct JobGroup {
  std::mutex mutex;
  std::condition_variable idle;
  std::size_t outstanding = 0;  // guarded by mutex
  std::atomic<std::uint64_t> run{0};

  void enter() {
    std::lock_guard lock(mutex);
    ++outstanding;
  }
  void leave() {
    std::lock_guard lock(mutex);
    if (--outstanding == 0) idle.notify_all();
  }
};

// The part of a slot that does not depend on the result type.
struct JobSlotCore {
  static constexpr std::uint64_t kDropped = std::numeric_limits<std::uint64_t>::max();
  std::mutex run;     // held by the job that is running `work`
  std::mutex result;  // guards the typed result, and the writes of `latest`
  std::atomic<std::uint64_t> latest{0};    // the generation wanted (kDropped: none)
  std::atomic<std::uint64_t> running{0};   // the generation in `work`, or the last one that was
  std::atomic<std::uint64_t> finished{0};  // the highest generation that has returned
  std::atomic<float> progress{1.0f};
  JobControl control = JobControl::make();  // shared by every job of the key

  void finish(std::uint64_t gen) {
    std::uint64_t prev = finished.load();
    while (prev < gen && !finished.compare_exchange_weak(prev, gen)) {
    }
  }
};

}  // namespace detail

template <class Result>
class JobSlots;

template <class Result>
class JobRun {
public:
  std::uint64_t generation() const { return m_gen; }
  const JobControl& control() const { return m_slot.control; }
  template <class F>
  bool publish(F&& f) {
    std::lock_guard lock(m_slot.result);
    if (m_slot.latest.load() != m_gen) return false;
    std::forward<F>(f)(m_slot.value);
    return true;
  }

private:
  friend class JobSlots<Result>;
  struct Slot : detail::JobSlotCore {
    Result value;  // guarded by JobSlotCore::result
  };
  JobRun(Slot& slot, std::uint64_t gen) : m_slot(slot), m_gen(gen) {}
  Slot& m_slot;
  std::uint64_t m_gen;
};

template <class Result>
class JobSlots {
public:
  using Work = std::function<void(JobRun<Result>&)>;

  explicit JobSlots(JobPool& pool) : m_pool(pool), m_group(std::make_shared<detail::JobGroup>()) {}
  ~JobSlots() {
    while (!m_slots.empty()) drop(m_slots.begin()->first);
    wait_idle();
  }
  JobSlots(const JobSlots&) = delete;
  JobSlots& operator=(const JobSlots&) = delete;

  std::uint64_t next_generation(std::uint32_t key) const {
    auto it = m_slots.find(key);
    return it == m_slots.end() ? 1 : it->second->latest.load() + 1;
  }

  // Returns the job's generation.
  std::uint64_t submit(std::uint32_t key, Work work) {
    auto& slot = m_slots[key];
    if (!slot) {
      slot = std::make_shared<Slot>();
      slot->control.progress = [weak = std::weak_ptr<Slot>(slot)](float f) {
        if (!(f >= 0.0f)) f = 0.0f;  // NaN too
        if (auto s = weak.lock(); s && s->running.load() == s->latest.load()) s->progress.store(std::min(f, 1.0f));
      };
    }
    const std::uint64_t gen = slot->latest.load() + 1;
    {
      std::lock_guard lock(slot->result);
      slot->latest.store(gen);
      slot->value = Result{};
    }
    // After `latest` (see the job's start, below).
    slot->control.cancel();
    slot->progress.store(0.0f);
    m_group->enter();
    auto job = [group = m_group, slot, gen, work = std::move(work)] {
      struct Done {
        detail::JobGroup& group;
        Slot& slot;
        std::uint64_t gen;
        ~Done() {
          slot.finish(gen);
          group.leave();
        }
      } done{*group, *slot, gen};
      if (slot->latest.load() != gen) return;
      std::lock_guard run_lock(slot->run);
      slot->running.store(gen);
      // Lower the key's flag for this job, then look again: a submit since raised the flag
      // after moving `latest`, so either this check or the job's own polling sees it.
      slot->control.cancel_flag->store(false);
      if (slot->latest.load() != gen) return;  // superseded while waiting for the previous job
      group->run.fetch_add(1);
      JobRun<Result> r(*slot, gen);
      work(r);
    };
    try {
      m_pool.submit(std::move(job));
    } catch (...) {
      m_group->leave();  // never queued: nothing will count it out
      throw;
    }
    return gen;
  }

  // f(result) under the slot's lock; false (f not called) when the key has no slot.
  template <class F>
  bool take(std::uint32_t key, F&& f) {
    auto it = m_slots.find(key);
    if (it == m_slots.end()) return false;
    std::lock_guard lock(it->second->result);
    std::forward<F>(f)(it->second->value);
    return true;
  }

  void drop(std::uint32_t key) {
    auto it = m_slots.find(key);
    if (it == m_slots.end()) return;
    {
      std::lock_guard lock(it->second->result);
      it->second->latest.store(detail::JobSlotCore::kDropped);
    }
    it->second->control.cancel();
    m_slots.erase(it);
  }

  bool busy() const {
    std::lock_guard lock(m_group->mutex);
    return m_group->outstanding > 0;
  }
  void wait_idle() {
    std::unique_lock lock(m_group->mutex);
    m_group->idle.wait(lock, [this] { return m_group->outstanding == 0; });
  }
  float progress() const {
    float sum = 0.0f;
    std::size_t n = 0;
    for (const auto& [key, slot] : m_slots) {
      if (slot->finished.load() >= slot->latest.load()) continue;
      sum += slot->progress.load();
      ++n;
    }
    return n == 0 ? 1.0f : sum / float(n);
  }
  std::uint64_t jobs_run() const { return m_group->run.load(); }

private:
  using Slot = typename JobRun<Result>::Slot;
  JobPool& m_pool;
  std::shared_ptr<detail::JobGroup> m_group;
  std::map<std::uint32_t, std::shared_ptr<Slot>> m_slots;
};

}  // namespace bs
