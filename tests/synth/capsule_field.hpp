#pragma once
// An analytic container for the tests: a metaball-like sum of capsule kernels
// f(p) = sum_i (1 - (d_i / R_i)^2)^3 for d_i < R_i, d_i the distance to segment i and
// R_i = 2 x its radius. With iso = (1 - 1/4)^3 a lone capsule's surface is at its radius
// from its axis (1 unless given).
#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "core/rng.hpp"
#include "synth/container_distribution.hpp"

namespace bs::synth::test {

struct Capsule {
  glm::vec3 a, b;
  float radius = 1.0f;
};

class CapsuleField {
public:
  explicit CapsuleField(std::vector<Capsule> caps) : m_caps(std::move(caps)) {}

  float value(glm::vec3 p) const {
    float f = 0;
    for (auto& c : m_caps) {
      const float x = dist(c, p) / (2.0f * c.radius);
      if (x < 1) f += (1 - x * x) * (1 - x * x) * (1 - x * x);
    }
    return f;
  }
  glm::vec3 gradient(glm::vec3 p) const {
    glm::vec3 g(0.0f);
    for (auto& c : m_caps) {
      const glm::vec3 q = closest(c, p);
      const float d = glm::length(p - q);
      const float R = 2.0f * c.radius;
      const float x = d / R;
      if (x >= 1 || d <= 1e-9f) continue;
      const float dfdd = 3 * (1 - x * x) * (1 - x * x) * (-2 * x / R);
      g += dfdd * (p - q) / d;
    }
    return g;
  }
  FieldView view(glm::vec3 lo, glm::vec3 hi) const {
    FieldView v;
    v.value = [this](glm::vec3 p) { return value(p); };
    v.gradient = [this](glm::vec3 p) { return gradient(p); };
    v.iso = 0.421875f;  // (1 - 0.25)^3
    v.bounds_min = lo;
    v.bounds_max = hi;
    v.skeleton = skeleton();
    return v;
  }
  // The capsules' axes as the container's skeleton (with their radii: where the surface
  // is), ends at the same point sharing a vertex.
  std::vector<SkeletonSegment> skeleton() const {
    std::vector<glm::vec3> vertices;
    auto vertex = [&](glm::vec3 p) {
      for (std::size_t i = 0; i < vertices.size(); ++i)
        if (vertices[i] == p) return int(i);
      vertices.push_back(p);
      return int(vertices.size() - 1);
    };
    std::vector<SkeletonSegment> out;
    for (const Capsule& c : m_caps) {
      SkeletonSegment s;
      s.a = c.a;
      s.b = c.b;
      s.ra = s.rb = c.radius;
      s.va = vertex(c.a);
      s.vb = vertex(c.b);
      out.push_back(s);
    }
    return out;
  }
  // Distance from p to the nearest axis segment, and that segment's index.
  int nearest(glm::vec3 p, float* d_out = nullptr) const {
    int best = -1;
    float bd = 1e30f;
    for (std::size_t i = 0; i < m_caps.size(); ++i) {
      const float d = dist(m_caps[i], p);
      if (d < bd) {
        bd = d;
        best = int(i);
      }
    }
    if (d_out) *d_out = bd;
    return best;
  }

private:
  static glm::vec3 closest(const Capsule& c, glm::vec3 p) {
    const glm::vec3 ab = c.b - c.a;
    const float t = std::clamp(glm::dot(p - c.a, ab) / std::max(glm::dot(ab, ab), 1e-12f), 0.0f, 1.0f);
    return c.a + t * ab;
  }
  static float dist(const Capsule& c, glm::vec3 p) { return glm::length(p - closest(c, p)); }

  std::vector<Capsule> m_caps;
};

// A few rows of cells in a small part of a horizontal tube (axis y = 0, radius 1) around
// x in [x0, x0 + 0.9]: rows at y = -0.6 .. 0.6, 4 cells each, jittered, depth within +-0.15.
inline std::vector<ContainerElement> tube_exemplar(float x0 = -2.4f, std::uint64_t seed = 21) {
  std::vector<ContainerElement> out;
  Rng r(seed);
  for (int row = -2; row <= 2; ++row)
    for (int i = 0; i < 4; ++i) {
      ContainerElement e;
      e.position = {x0 + 0.3f * float(i) + float(r.uniform(-0.02, 0.02)), 0.3f * float(row) + float(r.uniform(-0.02, 0.02)),
                    float(r.uniform(-0.15, 0.15))};
      e.radius = 0.12f;
      e.orientation = float(r.uniform(-0.2, 0.2));
      e.shape_id = (row + i) & 1;
      out.push_back(e);
    }
  return out;
}

}  // namespace bs::synth::test
