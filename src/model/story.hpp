#pragma once
// The story in the document (paper 5): the motions a person attached to elements and the
// events placed on the timeline, as plain values. The simulation that plays them is in
// src/anim, the timeline logic (snapshots, seeking) in src/story.
//
// Time. Story time is counted in fixed simulation steps (core/sim_clock.hpp: kSimStep =
// 1/60 s) so that it never accumulates rounding: step n is at n * kSimStep seconds.
//
// Elements. What moves is an element: a shape (painted or imported), or one clone of a
// container filling (clones are derived, but each has a stable place: the filling's id and
// its index among that filling's clones, which the same document always gives the same).
//
// Element state: a rigid motion about the element's rest centre (where it was made), a
// scale, an opacity and visibility, plus the state a behaviour carries from step to step
// (the random walk's own offset and velocity). The offset a trajectory gives is a
// function of time and is not part of the carried state.
#include <compare>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

namespace bs {

struct ElementRef {
  std::uint32_t shape = 0;  // the shape, or the clone's source shape
  std::uint32_t fill = 0;   // 0: the shape itself; else the filling the clone belongs to
  std::uint32_t clone = 0;  // the clone's index in its filling (fill != 0 only)
  auto operator<=>(const ElementRef&) const = default;
  bool is_clone() const { return fill != 0; }
};

struct ElementState {
  glm::vec3 offset{0.0f};                     // world translation from the rest position
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  // about the rest centre
  float scale = 1.0f;
  float opacity = 1.0f;  // multiplies the material's opacity
  bool visible = true;
  // Carried by the random walk (see anim/random_walk.hpp): its own displacement and
  // velocity; offset = trajectories' displacement + wander.
  glm::vec3 wander{0.0f};
  glm::vec3 velocity{0.0f};
  bool operator==(const ElementState&) const = default;
};

// The state of every element at one story step, sorted by element (elements at rest may
// be absent: their state is the default).
struct StoryState {
  std::int64_t step = 0;
  std::vector<std::pair<ElementRef, ElementState>> elements;
  bool operator==(const StoryState&) const = default;
  // The element's state, or null when it is at rest (absent).
  const ElementState* find(const ElementRef& e) const;
};

// A trajectory drawn with the arrow tool (paper 5.1): the element follows the stroke at the
// speed it was drawn. Samples are (seconds since the stroke's first sample, displacement
// in world units from where the element was when the motion starts); the first is
// (0, 0); times strictly increase. Between samples the displacement is interpolated
// linearly; after the last it stays there.
struct TrajectorySample {
  double t = 0.0;
  glm::vec3 d{0.0f};
  bool operator==(const TrajectorySample&) const = default;
};

struct Trajectory {
  std::uint32_t id = 0;
  ElementRef element;
  // The motion starts at story step `start` - counted from the time of event `event` when
  // that is not 0 (a motion attached to an event moves with it), else from 0.
  std::uint32_t event = 0;
  std::int64_t start = 0;
  std::vector<TrajectorySample> samples;
  // Where the element's centre was, in world units, when the arrow was drawn: the arrow is
  // shown from there (the motion itself is relative and needs no origin).
  glm::vec3 origin{0.0f};
  std::uint64_t revision = 0;
  bool operator==(const Trajectory&) const = default;
  double duration() const { return samples.empty() ? 0.0 : samples.back().t; }
};

// Random motion (bacteria wander, paper 5.3): a seeded, bounded random walk of mean speed
// `speed` (world units per second), kept inside the element's container when it has one
// and within `range` of its rest position otherwise. On a shape it applies to the shape
// and to every clone of it. Periodic: it runs from story time 0.
struct RandomMotion {
  std::uint32_t id = 0;
  std::uint32_t shape = 0;
  float speed = 4.0f;
  float range = 30.0f;
  std::uint64_t seed = 1;
  std::uint64_t revision = 0;
  bool operator==(const RandomMotion&) const = default;
};

// An event on the timeline (paper 5.3): its time and the state of every element then,
// recorded when the event was placed or moved. Playing or seeking past an event starts
// again from that recorded state, so returning to an event shows exactly what was
// recorded, and what follows it does not change when motions before it are edited.
struct StoryEvent {
  std::uint32_t id = 0;
  std::int64_t step = 0;
  std::string label;
  StoryState recorded;
  std::uint64_t revision = 0;
  bool operator==(const StoryEvent&) const = default;
};

}  // namespace bs
