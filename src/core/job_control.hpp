#pragma once
// The settings every long computation (meshing, synthesis) takes a copy of: a cancel
// flag that a newer edit raises, and a progress callback for the UI. One static entry
// point per computation returns its result, or std::nullopt when it was cancelled.
#include <atomic>
#include <functional>
#include <memory>

namespace bs {

struct JobControl {
  // Shared so that the owner of a job can cancel it after handing it to a worker.
  std::shared_ptr<std::atomic<bool>> cancel_flag;
  // Called with a fraction in [0, 1]; may be called from a worker thread.
  std::function<void(float)> progress;

  bool cancelled() const { return cancel_flag && cancel_flag->load(std::memory_order_relaxed); }
  void report(float fraction) const {
    if (progress) progress(fraction);
  }
  static JobControl make() { return JobControl{std::make_shared<std::atomic<bool>>(false), {}}; }
  void cancel() const {
    if (cancel_flag) cancel_flag->store(true, std::memory_order_relaxed);
  }
};

}  // namespace bs
