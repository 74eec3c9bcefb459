#include "anim/flow_system.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "anim/contact_solver.hpp"
#include "anim/random_walk.hpp"
#include "anim/sphere_neighbours.hpp"
#include "core/log.hpp"
#include "core/parallel_for.hpp"
#include "implicit/field.hpp"

namespace bs::anim {

namespace {

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// The margin within which neighbours are gathered: what the collision rounds may still move
// an element by, so a pair that comes into contact during them is already listed.
constexpr float kNeighbourMargin = 0.5f;  // of the largest radius

// The wall check is skipped for an element whose sphere is certainly inside: its distance
// from the wall of its nearest segment's own tube, radius - distance to the axis, less this
// share of the radius, still exceeds its radius after all it has moved since. The SCALIS
// sum is never below one of its (positive) primitives, so the container holds at least
// that tube; the margin covers how far a chain of segments' surface falls inside the
// capsules on the convex side of a bend (4/7 k r^2, derive/part_skeleton.hpp, at most 0.19 r
// at the tightest bend the skeleton fitting allows) and tapers.
constexpr float kClearanceMargin = 0.25f;

}  // namespace

FlowElement flow_element(const SimElement& e) {
  FlowElement f;
  f.ref = e.ref;
  f.radius = e.radius;
  f.motion = e.motion;
  f.kinematic = !e.trajectories.empty();
  return f;
}

FlowSystem::FlowSystem(std::shared_ptr<const VesselCoordinates> vessel, const FlowSketch& sketch, FlowSettings settings)
    : m_vessel(vessel ? std::move(vessel) : std::make_shared<const VesselCoordinates>()),
      m_field(std::make_unique<FlowField>(*m_vessel, sketch)),
      m_wrap(*m_field),
      m_settings(settings) {
  if (!std::isfinite(m_settings.drag) || m_settings.drag < 0.0f) {
    log::warn("flow: the drag is negative or not finite; using 0 (elements coast)");
    m_settings.drag = 0.0f;
  }
  m_settings.iterations = std::clamp(m_settings.iterations, 1, 64);
}

FlowBody FlowSystem::body_at(const glm::vec3& centre, float radius) const {
  FlowBody b;
  b.position = centre;
  const Field* f = m_vessel->field();
  b.contained = finite(centre) && (!f || f->value(centre) > m_vessel->iso());
  b.opacity = m_wrap.opacity(centre, m_vessel->locate(centre), radius);
  return b;
}

void FlowSystem::write_state(const FlowBody& body, const glm::vec3& rest_centre, ElementState& state) {
  state.offset = body.position - rest_centre;
  state.velocity = body.velocity;
  state.opacity = body.opacity;
}

FlowBody FlowSystem::body_from_state(const ElementState& state, const glm::vec3& rest_centre, float radius) const {
  FlowBody b = body_at(rest_centre + state.offset, radius);
  if (finite(state.velocity)) b.velocity = state.velocity;
  return b;
}

void FlowSystem::step(std::span<const FlowElement> elements, std::span<FlowBody> bodies, std::int64_t k, double dt,
                      JobPool* pool) const {
  const std::size_t n = std::min(elements.size(), bodies.size());
  if (n == 0 || !(dt > 0.0) || !std::isfinite(dt)) return;
  const VesselCoordinates& vessel = *m_vessel;
  const Field* field = vessel.field();
  const float iso = vessel.iso();
  const float fdt = float(dt);
  const float damp = 1.0f + m_settings.drag * fdt;

  std::vector<glm::vec3> predicted(n), velocity(n), anchor(n);
  // How far each element is certainly inside at `anchor` (see kClearanceMargin); -1: unknown.
  std::vector<float> clearance(n, -1.0f);
  std::vector<float> radii(n), inverse_mass(n);
  std::vector<FlowBody> next(bodies.begin(), bodies.begin() + std::ptrdiff_t(n));
  float max_radius = 0.0f;
  for (std::size_t i = 0; i < n; ++i) {
    const float r = elements[i].radius;
    radii[i] = std::isfinite(r) && r > 0.0f ? r : 0.0f;
    inverse_mass[i] = elements[i].kinematic || !(radii[i] > 0.0f) ? 0.0f : 1.0f / (radii[i] * radii[i] * radii[i]);
    max_radius = std::max(max_radius, radii[i]);
  }

  // 1 and 2: friction toward the medium, then the wrap.
  parallel_for(pool, n, JobControl{}, [&](std::size_t i, unsigned) {
    FlowBody& b = next[i];
    const FlowElement& e = elements[i];
    if (e.kinematic || !finite(b.position)) {
      predicted[i] = b.position;
      velocity[i] = b.velocity;
      return;
    }
    glm::vec3 u(0.0f);
    anchor[i] = b.position;
    if (b.contained) {
      const VesselPoint at = vessel.locate(b.position);
      u = m_field->velocity(at, vessel.depth(b.position, at));
      if (at.valid) clearance[i] = (1.0f - kClearanceMargin) * at.radius - at.distance;
    }
    if (e.motion) b.swim = ou_velocity_step(b.swim, *e.motion, e.ref, k, dt);
    glm::vec3 v = (b.velocity + (m_settings.drag * fdt) * (u + b.swim)) / damp;
    if (!finite(v)) v = glm::vec3(0.0f);
    glm::vec3 x = b.position + fdt * v;
    if (b.contained) {
      const WrapResult w = m_wrap.wrap(x, vessel.locate(x), v, m_settings.seed, e.ref, k, &b.swim);
      if (w.wrapped) {
        x = w.position;
        v = w.velocity;
        ++b.wraps;
        clearance[i] = -1.0f;  // it jumped: check it
      }
    }
    predicted[i] = x;
    velocity[i] = v;
  });

  // 3: collisions.
  const Neighbours neighbours = sphere_neighbours(predicted, radii, kNeighbourMargin * max_radius);
  std::vector<glm::vec3> current = predicted, moved(n);
  std::vector<char> check(n, 1);
  for (int round = 0; round < m_settings.iterations; ++round) {
    separate_pairs(current, moved, radii, inverse_mass, neighbours, pool);
    parallel_for(pool, n, JobControl{}, [&](std::size_t i, unsigned) {
      if (round > 0) check[i] = moved[i] != current[i];
      if (!field || !check[i] || !next[i].contained || !(inverse_mass[i] > 0.0f)) return;
      if (clearance[i] - glm::length(moved[i] - anchor[i]) > radii[i] * (1.0f + kWallSlop)) return;
      moved[i] = keep_inside(*field, iso, moved[i], radii[i]);
    });
    std::swap(current, moved);
  }

  // 4 and 5.
  parallel_for(pool, n, JobControl{}, [&](std::size_t i, unsigned) {
    FlowBody& b = next[i];
    if (!elements[i].kinematic) {
      glm::vec3 v = velocity[i] + (current[i] - predicted[i]) / fdt;
      b.velocity = finite(v) ? v : glm::vec3(0.0f);
      b.position = finite(current[i]) ? current[i] : b.position;
    }
    b.opacity = b.contained ? m_wrap.opacity(b.position, vessel.locate(b.position), radii[i]) : 1.0f;
  });
  std::copy(next.begin(), next.end(), bodies.begin());
}

}  // namespace bs::anim
