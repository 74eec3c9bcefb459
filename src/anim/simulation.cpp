#include "anim/simulation.hpp"

#include <cmath>

#include <glm/geometric.hpp>

#include "anim/random_walk.hpp"
#include "anim/trajectory.hpp"
#include "implicit/field.hpp"

namespace bs::anim {

glm::vec3 trajectory_offset(const SimElement& e, std::int64_t step, double dt) {
  glm::vec3 d(0.0f);
  for (const SimElement::Motion& m : e.trajectories)
    if (step > m.start) d += trajectory_displacement(*m.trajectory, double(step - m.start) * dt);
  return d;
}

void step_element(const SimElement& e, ElementState& s, std::int64_t k, double dt) {
  if (!e.motion) return;
  WalkBounds bounds;
  bounds.centre = e.rest_centre + trajectory_offset(e, k + 1, dt);
  if (e.container) {
    const Field* f = e.container;
    const float iso = e.container_iso;
    const float r = e.radius;
    bounds.inward = [f](const glm::vec3& p) {
      const glm::vec3 g = f->gradient(p);
      const float len = glm::length(g);
      return len > 0.0f && std::isfinite(len) ? g / len : glm::vec3(0.0f);
    };
    // The bounding sphere is inside when its point nearest the wall (one radius against
    // the field's gradient) still has the field above the iso-value.
    bounds.inside = [f, iso, r](const glm::vec3& p) {
      const FieldSample fs = f->sample(p);
      if (!(fs.value > iso)) return false;
      const float len = glm::length(fs.gradient);
      if (!(len > 0.0f) || !std::isfinite(len)) return true;
      return f->value(p - fs.gradient * (r / len)) > iso;
    };
  }
  random_walk_step(s, *e.motion, e.ref, k, dt, bounds);
}

ElementState simulate(const SimElement& e, ElementState state, std::int64_t from, std::int64_t to,
                      EventRecords events, double dt) {
  return simulate(e, state, from, to, events, dt, [](std::int64_t, const ElementState&) {});
}

}  // namespace bs::anim
