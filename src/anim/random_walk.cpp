#include "anim/random_walk.hpp"

#include <cmath>

#include <glm/geometric.hpp>

namespace bs::anim {

namespace {

std::uint64_t mix(std::uint64_t z) {
  // splitmix64's finaliser: a bijection that spreads every input bit over the output.
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

double unit(std::uint64_t bits) { return double(bits >> 11) * 0x1.0p-53; }

}  // namespace

glm::vec3 walk_noise(std::uint64_t seed, const ElementRef& e, std::int64_t step) {
  std::uint64_t key = mix(seed ^ 0x243f6a8885a308d3ULL);
  key = mix(key ^ e.shape);
  key = mix(key ^ (std::uint64_t(e.fill) << 32 | e.clone));
  key = mix(key ^ std::uint64_t(step));
  glm::vec3 out;
  for (int axis = 0; axis < 3; ++axis) {
    double sum = 0.0;
    for (int k = 0; k < 4; ++k) sum += unit(mix(key + std::uint64_t(4 * axis + k + 1) * 0x9e3779b97f4a7c15ULL));
    out[axis] = float((sum - 2.0) * 1.7320508075688772);  // variance 4/12 -> 1
  }
  return out;
}

glm::vec3 ou_velocity_step(const glm::vec3& v, const RandomMotion& m, const ElementRef& e, std::int64_t step,
                           double dt) {
  if (!(m.speed > 0.0f) || !std::isfinite(m.speed) || !(dt > 0.0)) return v;
  const double a = 1.0 - dt / kPersistence;
  const double sigma = double(m.speed) / 1.5957691216057308;  // sqrt(8 / pi)
  const double kick = sigma * std::sqrt(1.0 - a * a);
  const glm::vec3 xi = walk_noise(m.seed, e, step);
  return v * float(a) + xi * float(kick);
}

void random_walk_step(ElementState& s, const RandomMotion& m, const ElementRef& e, std::int64_t step, double dt,
                      const WalkBounds& bounds) {
  if (!(m.speed > 0.0f) || !std::isfinite(m.speed) || !(dt > 0.0)) return;
  glm::vec3 v = ou_velocity_step(s.velocity, m, e, step, dt);
  glm::vec3 w = s.wander + v * float(dt);

  if (bounds.inside) {
    const bool was_inside = bounds.inside(bounds.centre + s.wander);
    if (was_inside && !bounds.inside(bounds.centre + w)) {
      // Off the wall: stay, and turn the velocity back inward.
      const glm::vec3 n = bounds.inward ? bounds.inward(bounds.centre + s.wander) : glm::vec3(0.0f);
      const float vn = glm::dot(v, n);
      v = vn < 0.0f ? v - 2.0f * vn * n : -v;
      w = s.wander;
    }
  } else if (m.range > 0.0f && std::isfinite(m.range)) {
    const float r = glm::length(w);
    if (r > m.range) {
      const glm::vec3 n = w / r;  // outward
      const float vn = glm::dot(v, n);
      if (vn > 0.0f) v -= 2.0f * vn * n;
      w = s.wander;
    }
  }
  if (!std::isfinite(w.x) || !std::isfinite(w.y) || !std::isfinite(w.z) || !std::isfinite(v.x) ||
      !std::isfinite(v.y) || !std::isfinite(v.z))
    return;  // never let a bad container field poison the story
  s.velocity = v;
  s.wander = w;
}

}  // namespace bs::anim
