#include "anim/contact_solver.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "core/parallel_for.hpp"
#include "implicit/field.hpp"

namespace bs::anim {

namespace {

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// A unit direction for the pair (lo, hi), lo < hi, when their centres coincide.
glm::vec3 pair_direction(std::uint32_t lo, std::uint32_t hi) {
  std::uint64_t z = (std::uint64_t(lo) << 32 | hi) + 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  const glm::vec3 d(float(z & 0xffff) - 32767.5f, float((z >> 16) & 0xffff) - 32767.5f,
                    float((z >> 32) & 0xffff) - 32767.5f);
  const float len = glm::length(d);
  return len > 0.0f ? d / len : glm::vec3(1, 0, 0);
}

}  // namespace

glm::vec3 keep_inside(const Field& field, float iso, glm::vec3 c, float radius, int iterations) {
  if (!finite(c) || !(radius >= 0.0f) || !std::isfinite(radius)) return c;
  const float reach = radius * (1.0f + kWallSlop);
  for (int it = 0; it < iterations; ++it) {
    const FieldSample s = field.sample(c);
    const float g = glm::length(s.gradient);
    if (!(g > 0.0f) || !std::isfinite(g)) return c;
    const glm::vec3 n = s.gradient / g;
    const FieldSample sq = field.sample(c - reach * n);
    if (sq.value >= iso) return c;
    // The value's rate along n at the contact point; where the gradient there turns away
    // (a crotch), the centre's is the safer slope.
    float slope = glm::dot(sq.gradient, n);
    if (!(slope > 0.25f * g)) slope = g;
    const float step = (iso - sq.value) / slope;
    if (!std::isfinite(step)) return c;
    // A hair past the iso-value, so the next check does not sit exactly on it.
    c += n * (step * 1.001f + 1e-6f * reach);
  }
  return c;
}

void separate_pairs(std::span<const glm::vec3> in, std::span<glm::vec3> out, std::span<const float> radii,
                    std::span<const float> inverse_mass, const Neighbours& neighbours, JobPool* pool) {
  const std::size_t n = in.size();
  parallel_for(pool, n, JobControl{}, [&](std::size_t i, unsigned) {
    const float wi = inverse_mass[i];
    if (!(wi > 0.0f) || !finite(in[i])) {
      out[i] = in[i];
      return;
    }
    glm::vec3 push(0.0f);
    int contacts = 0;
    for (const std::uint32_t j : neighbours.of(i)) {
      const float target = (radii[i] + radii[j]) * (1.0f + kPairSlop);
      const glm::vec3 d = in[j] - in[i];
      const float d2 = glm::dot(d, d);
      if (!(d2 < target * target)) continue;
      const float len = std::sqrt(d2);
      glm::vec3 dir;
      if (len > 1e-6f * target) {
        dir = d / len;
      } else {
        const auto lo = std::uint32_t(std::min<std::size_t>(i, j)), hi = std::uint32_t(std::max<std::size_t>(i, j));
        dir = pair_direction(lo, hi) * (i < j ? 1.0f : -1.0f);
      }
      const float w = wi / (wi + std::max(inverse_mass[j], 0.0f));
      push -= dir * ((target - len) * w);
      ++contacts;
    }
    out[i] = contacts > 0 ? in[i] + push * std::min(1.0f, kRelaxation / float(contacts)) : in[i];
  });
}

}  // namespace bs::anim
