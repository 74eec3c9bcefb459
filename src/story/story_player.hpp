#pragma once
// Plays the story: the state of every element at any story step, fast and exact.
//
// Elements are simulated independently (anim/simulation.hpp), so the state at step n is
// the same whatever state of the same story it was simulated from. state_at(n) takes, for
// each element, the latest of: the current state (when n is not before it), the nearest
// snapshot at or before n, and 0 (rest), and simulates it forward; events met on the way
// set the states they recorded. While it simulates, it keeps a snapshot of every element
// every kSnapshotSteps steps, so seeking back, or forward into a story already played, costs
// at most kSnapshotSteps steps per element. Playing is state_at(current + 1): one step.
//
// set_scene() hands it the elements and events; when their key (a digest of every input of
// the simulation, which the caller computes) changes, the snapshots are dropped.
#include <cstdint>
#include <map>
#include <vector>

#include "anim/simulation.hpp"
#include "model/story.hpp"

namespace bs {

class StoryPlayer {
public:
  static constexpr std::int64_t kSnapshotSteps = 120;    // 2 s at 60 Hz
  static constexpr std::size_t kMaxSnapshots = 1800;     // an hour of story

  explicit StoryPlayer(double dt) : m_dt(dt) {}

  // `elements` sorted by ref, unique; `events` the document's (any order).
  void set_scene(std::vector<anim::SimElement> elements, const std::vector<StoryEvent>& events, std::uint64_t key);
  std::uint64_t key() const { return m_key; }

  // The state of every element at `step` (>= 0; negative is taken as 0).
  const StoryState& state_at(std::int64_t step);
  const StoryState& current() const { return m_current; }
  const std::vector<anim::SimElement>& elements() const { return m_elements; }
  std::size_t snapshot_count() const { return m_snapshots.size(); }
  // Element steps simulated since the scene was set (for tests and the bench).
  std::uint64_t steps_simulated() const { return m_steps_simulated; }

private:
  double m_dt;
  std::uint64_t m_key = ~std::uint64_t(0);
  std::vector<anim::SimElement> m_elements;
  std::vector<StoryEvent> m_events;            // copies, sorted by step
  std::vector<const StoryEvent*> m_event_ptrs;
  StoryState m_current;                        // complete: one entry per element
  std::map<std::int64_t, StoryState> m_snapshots;  // complete states at multiples of kSnapshotSteps
  std::uint64_t m_steps_simulated = 0;
};

}  // namespace bs
