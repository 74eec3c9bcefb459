#include "story/story_player.hpp"

#include <algorithm>


namespace bs {

void StoryPlayer::set_scene(std::vector<anim::SimElement> elements, const std::vector<StoryEvent>& events,
                            std::uint64_t key) {
  m_elements = std::move(elements);
  m_events = events;
  std::stable_sort(m_events.begin(), m_events.end(),
                   [](const StoryEvent& a, const StoryEvent& b) { return a.step < b.step; });
  m_event_ptrs.clear();
  for (const StoryEvent& e : m_events) m_event_ptrs.push_back(&e);
  if (key != m_key) {
    m_key = key;
    m_snapshots.clear();
    m_steps_simulated = 0;
  }
  // The current state stays valid only if it was simulated from the same inputs and lists
  // the same elements; otherwise start again from rest.
  bool same = m_current.elements.size() == m_elements.size() && !m_snapshots.empty();
  for (std::size_t i = 0; same && i < m_elements.size(); ++i) same = m_current.elements[i].first == m_elements[i].ref;
  if (!same) {
    m_current.step = 0;
    m_current.elements.clear();
    for (const anim::SimElement& e : m_elements) m_current.elements.push_back({e.ref, ElementState{}});
    // Step 0 is a snapshot: rest, except what an event at step 0 recorded.
    for (std::size_t i = 0; i < m_elements.size(); ++i)
      for (const StoryEvent* ev : m_event_ptrs)
        if (ev->step == 0)
          if (const ElementState* r = ev->recorded.find(m_elements[i].ref)) m_current.elements[i].second = *r;
    m_snapshots[0] = m_current;
  }
}

const StoryState& StoryPlayer::state_at(std::int64_t step) {
  step = std::max<std::int64_t>(step, 0);
  if (step == m_current.step) return m_current;
  // The latest complete state at or before `step`: the current one or a snapshot.
  const StoryState* from = nullptr;
  if (m_current.step <= step) from = &m_current;
  if (auto it = m_snapshots.upper_bound(step); it != m_snapshots.begin()) {
    --it;
    if (!from || it->first > from->step) from = &it->second;
  }
  StoryState rest;  // no snapshot yet (no scene was ever set): everything at rest at step 0
  if (!from) {
    for (const anim::SimElement& e : m_elements) rest.elements.push_back({e.ref, ElementState{}});
    from = &rest;
  }
  const std::int64_t start = from->step;
  const std::int64_t first_snap = (start / kSnapshotSteps + 1) * kSnapshotSteps;
  const std::int64_t snaps = step >= first_snap ? (step - first_snap) / kSnapshotSteps + 1 : 0;
  std::vector<std::vector<ElementState>> at_snaps(std::size_t(snaps), std::vector<ElementState>(m_elements.size()));
  std::vector<ElementState> out(m_elements.size());
  const StoryState& origin = *from;
  auto run = [&](std::size_t i) {
    const anim::SimElement& e = m_elements[i];
    out[i] = anim::simulate(e, origin.elements[i].second, start, step, m_event_ptrs, m_dt,
                            [&](std::int64_t k, const ElementState& s) {
                              if (k >= first_snap && (k - first_snap) % kSnapshotSteps == 0)
                                at_snaps[std::size_t((k - first_snap) / kSnapshotSteps)][i] = s;
                            });
  };
  for (std::size_t i = 0; i < m_elements.size(); ++i) run(i);
  m_steps_simulated += std::uint64_t(step - start) * m_elements.size();

  for (std::int64_t s = 0; s < snaps && m_snapshots.size() < kMaxSnapshots; ++s) {
    StoryState snap;
    snap.step = first_snap + s * kSnapshotSteps;
    for (std::size_t i = 0; i < m_elements.size(); ++i) snap.elements.push_back({m_elements[i].ref, at_snaps[s][i]});
    m_snapshots.emplace(snap.step, std::move(snap));
  }
  StoryState next;
  next.step = step;
  for (std::size_t i = 0; i < m_elements.size(); ++i) next.elements.push_back({m_elements[i].ref, out[i]});
  m_current = std::move(next);
  return m_current;
}

}  // namespace bs
