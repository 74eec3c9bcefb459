#pragma once
// parallel_for(pool, count, job, body): body(index, lane) for every index in [0, count),
// each exactly once, the calling thread taking part.
//
// The calling thread runs iterations itself (lane 0); up to `max_helpers` helper jobs go to
// the pool (JobPool::submit_ahead) and take further indices (lanes 1, 2, ...; each lane is
// one thread at a time, so per-lane scratch needs no lock). Indices are handed out in
// increasing order to whoever asks next, so which lane runs which index depends on timing:
// a body must write its result by index (never append to a shared list) for the outcome to
// be the same on any number of threads. The call returns once every index it handed out
// has finished and no helper touches the caller's state any more: a helper that starts
// after that finds the loop closed and returns without reading it. The caller never waits
// for a helper that has not started, so a parallel_for inside a pool job (or inside
// another parallel_for) cannot deadlock, even on a pool of one thread: the caller then
// simply runs every index itself.
//
// Cancellation: before taking an index, each lane looks at job.cancelled(); once it is
// raised no new index starts (those running finish). An iteration that throws stops the
// loop the same way; parallel_for then rethrows on the calling thread (the exception of the
// lowest index that threw), and the pool's threads carry on.
//
// Returns true when every index ran, false when cancellation stopped the loop early.
// pool == nullptr (or count < 2, or max_helpers == 0): a plain loop on the calling thread.
#include <cstddef>
#include <functional>
#include <limits>

#include "core/job_control.hpp"

namespace bs {

class JobPool;

inline constexpr unsigned kAllHelpers = std::numeric_limits<unsigned>::max();

using ParallelBody = std::function<void(std::size_t index, unsigned lane)>;

// One more than the largest lane parallel_for(pool, ..., max_helpers) can pass: size
// per-lane scratch with it.
unsigned parallel_lanes(const JobPool* pool, unsigned max_helpers = kAllHelpers);

bool parallel_for(JobPool* pool, std::size_t count, const JobControl& job, const ParallelBody& body,
                  unsigned max_helpers = kAllHelpers);

}  // namespace bs
