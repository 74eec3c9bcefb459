#pragma once
// Skeletons shared by the mesh tests and the timing tool.
#include <cmath>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "implicit/field.hpp"

namespace bs::test {

struct Skeleton {
  std::vector<glm::vec3> points;
  std::vector<float> radii;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> segments;
  void add_to(Field& f, float weight = 1.0f) const { f.add_skeleton(points, radii, segments, weight); }
};

// A branching vessel in the z = 0 plane, ~10 x 3 extent: a wavy trunk of 8 segments
// (radius rt -> 0.8 rt) and three side branches of 4 segments (radius 0.6 rt -> 0.4 rt):
// 20 segments.
inline Skeleton vessel(float rt) {
  Skeleton s;
  auto add = [&](glm::vec3 p, float r) {
    s.points.push_back(p);
    s.radii.push_back(r);
    return std::uint32_t(s.points.size() - 1);
  };
  std::vector<std::uint32_t> trunk;
  for (int i = 0; i <= 8; ++i) {
    const float x = -5.0f + 10.0f * i / 8.0f;
    trunk.push_back(add({x, 0.3f * std::sin(0.7f * x), 0.0f}, rt * (1.0f - 0.2f * i / 8.0f)));
    if (i > 0) s.segments.push_back({trunk[i - 1], trunk[i]});
  }
  const int roots[3] = {2, 4, 6};
  for (int b = 0; b < 3; ++b) {
    std::uint32_t prev = trunk[roots[b]];
    const glm::vec3 base = s.points[prev];
    const float side = b % 2 == 0 ? 1.0f : -1.0f;
    for (int k = 1; k <= 4; ++k) {
      const glm::vec3 p = base + glm::vec3(0.35f * k, side * (0.4f * k - 0.03f * k * k), 0.05f * k);
      const std::uint32_t id = add(p, rt * (0.6f - 0.05f * k));
      s.segments.push_back({prev, id});
      prev = id;
    }
  }
  return s;
}

// An elongated cell: 3 segments along x, thick in the middle.
inline Skeleton cell() {
  Skeleton s;
  s.points = {{-1.0f, 0, 0}, {-0.4f, 0.05f, 0}, {0.4f, 0.05f, 0}, {1.0f, 0, 0}};
  s.radii = {0.3f, 0.6f, 0.6f, 0.3f};
  s.segments = {{0, 1}, {1, 2}, {2, 3}};
  return s;
}

// A closed ring (a torus-like loop) of n segments.
inline Skeleton ring(float big_r, float r, int n) {
  Skeleton s;
  for (int i = 0; i < n; ++i) {
    const float a = 6.2831853f * i / n;
    s.points.push_back({big_r * std::cos(a), big_r * std::sin(a), 0.0f});
    s.radii.push_back(r);
    s.segments.push_back({std::uint32_t(i), std::uint32_t((i + 1) % n)});
  }
  return s;
}

}  // namespace bs::test
