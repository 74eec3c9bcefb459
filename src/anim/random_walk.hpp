#pragma once
// The random motion of bacteria (paper 5.3, "random motion of bacteria"): a bounded random
// walk whose velocity is an Ornstein-Uhlenbeck process, so the path is smooth and wanders
// with a persistence time kPersistence instead of jittering in place.
//
//   v[n+1] = a v[n] + sigma sqrt(1 - a^2) xi[n],   a = 1 - dt / kPersistence
//   w[n+1] = w[n] + v[n+1] dt
//
// sigma = speed / sqrt(8 / pi) per axis, so the mean speed |v| is `speed` (a 3D Gaussian
// velocity of per-axis deviation sigma has mean norm sigma sqrt(8 / pi)). xi[n] is a
// 3-vector of approximately standard normal numbers drawn from a counter-based generator
// keyed by (seed, element, step): the same element at the same step always gets the same
// numbers, whatever the order elements are updated in and on any number of threads. Only
// +, *, / and sqrt are used (no libm transcendental), so the walk is the same bit for bit
// wherever IEEE arithmetic is.
//
// Bounds: `inside(p)` (optional) says whether the element's bounding sphere at centre p
// lies in its container, and `inward(p)` gives the container's inward direction there
// (the field gradient); a step that would leave the container is not taken and the
// velocity is reflected off the wall. Without a container the walk stays within `range`
// of the rest position the same way (reflected off that sphere). An element that starts
// outside its container may move freely until it is inside.
#include <cstdint>
#include <functional>

#include <glm/vec3.hpp>

#include "model/story.hpp"

namespace bs::anim {

inline constexpr double kPersistence = 1.0;  // seconds

struct WalkBounds {
  std::function<bool(const glm::vec3&)> inside;       // null: no container
  std::function<glm::vec3(const glm::vec3&)> inward;  // unit or zero
  glm::vec3 centre{0.0f};  // where the walk's displacement is measured from (rest + trajectory)
};

// The walk's velocity one step on: v[n+1] above, for the noise of (motion.seed, element,
// step). Unchanged for a motion of no speed or a step of no length. The flow
// (anim/flow_system.hpp) uses it alone, as an element's swimming velocity relative to the
// medium.
glm::vec3 ou_velocity_step(const glm::vec3& v, const RandomMotion& motion, const ElementRef& element,
                           std::int64_t step, double dt);

// Advances `state.wander` and `state.velocity` by one step of `dt` seconds (the step's
// index is `step`, counted from story time 0).
void random_walk_step(ElementState& state, const RandomMotion& motion, const ElementRef& element,
                      std::int64_t step, double dt, const WalkBounds& bounds);

// Approximately standard normal numbers keyed by (seed, element, step, axis): the sum of
// four uniforms, centred and scaled to unit variance (Irwin-Hall; tails end at +-3.46).
glm::vec3 walk_noise(std::uint64_t seed, const ElementRef& element, std::int64_t step);

}  // namespace bs::anim
