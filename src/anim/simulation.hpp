#pragma once
// One element's motion over the story: where it is at a story step, from its behaviours
// (model/story.hpp: trajectories drawn with the arrow tool, random motion) and the
// events' recorded states. Elements move independently of each other, so each one's state
// at a step is a pure function of (the element, its behaviours, the events, the step):
// simulating it from any earlier state of the same story gives the same bits, which is
// what makes seeking exact (story/story_player.hpp) and the result independent of the
// order and the threads elements are simulated on.
//
// Per step k -> k + 1: an event at k + 1 that recorded this element sets its state;
// otherwise its random motion (if any) takes one step (anim/random_walk.hpp), bounded by
// its container. Then offset = the trajectories' displacement at k + 1 + the walk's.
// Trajectories of one element add up (a second arrow continues from where the first
// left the element); each starts at its resolved start step.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "model/story.hpp"

namespace bs {
class Field;
}

namespace bs::anim {

struct SimElement {
  ElementRef ref;
  glm::vec3 rest_centre{0.0f};  // world, where it was made
  float radius = 0.0f;          // bounding sphere of its surface
  // The field it is kept inside (its filling's container, or the shape it was painted
  // in), with that field's iso-value; null: none.
  const Field* container = nullptr;
  float container_iso = 1.0f;
  const RandomMotion* motion = nullptr;  // null: no random motion
  struct Motion {
    const Trajectory* trajectory = nullptr;
    std::int64_t start = 0;  // absolute story step
  };
  std::vector<Motion> trajectories;  // in start order
};

// The events' recorded states, sorted by step.
using EventRecords = std::span<const StoryEvent* const>;

// The displacement the element's trajectories give at `step`.
glm::vec3 trajectory_offset(const SimElement& e, std::int64_t step, double dt);

// The element's state at step `to`, simulated from `state` at step `from` (from <= to).
// `on_step(k, state)`, when given, sees the state after every step k in (from, to].
template <class OnStep>
ElementState simulate(const SimElement& e, ElementState state, std::int64_t from, std::int64_t to,
                      EventRecords events, double dt, OnStep&& on_step);
ElementState simulate(const SimElement& e, ElementState state, std::int64_t from, std::int64_t to,
                      EventRecords events, double dt);

// One step of the element: from `state` at k to k + 1 (not counting events).
void step_element(const SimElement& e, ElementState& state, std::int64_t k, double dt);

template <class OnStep>
ElementState simulate(const SimElement& e, ElementState s, std::int64_t from, std::int64_t to, EventRecords events,
                      double dt, OnStep&& on_step) {
  // The first event after `from`.
  std::size_t next = 0;
  while (next < events.size() && events[next]->step <= from) ++next;
  for (std::int64_t k = from; k < to; ++k) {
    bool recorded = false;
    while (next < events.size() && events[next]->step == k + 1) {
      if (const ElementState* r = events[next]->recorded.find(e.ref)) {
        s = *r;
        recorded = true;
      }
      ++next;
    }
    if (!recorded) step_element(e, s, k, dt);
    s.offset = trajectory_offset(e, k + 1, dt) + s.wander;
    on_step(k + 1, s);
  }
  return s;
}

}  // namespace bs::anim
