#pragma once
// Containers for the flow tests, each a SCALIS field of segment primitives (capped free
// ends) built from polyline skeletons, one field contribution per piece as a shape's parts
// add up (derive/shape_geometry.hpp):
//   - straight: one tube along x;
//   - u_turn: a U in the plane z = 0 (out along +x, half a turn, back along -x);
//   - s_two_views: an S in 3D made of two pieces painted in two planes: a U in z = 0, then,
//     overlapping its last stretch, a U in the plane y = 40 that turns up into +z and back;
//   - y_junction: a trunk along x splitting into two thinner children at +-30 degrees.
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "anim/flow_skeleton.hpp"
#include "implicit/field.hpp"

namespace bs::test {

struct TestVessel {
  std::vector<anim::FlowSkeleton> pieces;
  Field field;
  anim::FlowSkeleton skeleton;  // the pieces joined
  glm::vec3 sketch_point{0.0f};
  glm::vec3 sketch_direction{1, 0, 0};
  float radius = 5.0f;  // the (largest) tube radius
};

// Appends a polyline (consecutive points joined) to a piece, radius r throughout.
inline void add_polyline(anim::FlowSkeleton& s, const std::vector<glm::vec3>& pts, float r) {
  const auto base = std::uint32_t(s.points.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    s.points.push_back(pts[i]);
    s.radii.push_back(r);
    if (i > 0) s.segments.push_back({base + std::uint32_t(i) - 1, base + std::uint32_t(i)});
  }
}

// Points every `step` along a line (both ends included).
inline std::vector<glm::vec3> line_points(glm::vec3 a, glm::vec3 b, float step) {
  const int n = std::max(1, int(std::ceil(glm::length(b - a) / step)));
  std::vector<glm::vec3> out;
  for (int k = 0; k <= n; ++k) out.push_back(a + (b - a) * (float(k) / float(n)));
  return out;
}

// An arc about `centre` from angle a0 to a1 in the plane spanned by unit u, v.
inline std::vector<glm::vec3> arc_points(glm::vec3 centre, glm::vec3 u, glm::vec3 v, float radius, float a0, float a1,
                                         int n) {
  std::vector<glm::vec3> out;
  for (int k = 0; k <= n; ++k) {
    const float a = a0 + (a1 - a0) * float(k) / float(n);
    out.push_back(centre + radius * (std::cos(a) * u + std::sin(a) * v));
  }
  return out;
}

inline void append(std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
  a.insert(a.end(), b.begin() + (a.empty() ? 0 : 1), b.end());
}

inline void finish(TestVessel& v) {
  for (const anim::FlowSkeleton& piece : v.pieces) {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> segs;
    for (const auto& s : piece.segments) segs.push_back({s[0], s[1]});
    v.field.add_skeleton(piece.points, piece.radii, segs, 1.0f, true);
  }
  v.skeleton = anim::join_pieces(v.pieces);
}

inline TestVessel straight_vessel(float length = 120.0f, float r = 5.0f) {
  TestVessel v;
  v.radius = r;
  v.pieces.resize(1);
  add_polyline(v.pieces[0], line_points({0, 0, 0}, {length, 0, 0}, 12.0f), r);
  v.sketch_point = {length * 0.5f, 0, 0};
  v.sketch_direction = {1, 0, 0};
  finish(v);
  return v;
}

inline TestVessel u_vessel(float r = 5.0f) {
  TestVessel v;
  v.radius = r;
  v.pieces.resize(1);
  std::vector<glm::vec3> pts;
  append(pts, line_points({0, 0, 0}, {60, 0, 0}, 6.0f));
  append(pts, arc_points({60, 20, 0}, {0, -1, 0}, {1, 0, 0}, 20.0f, 0.0f, 3.14159265f, 20));
  append(pts, line_points({60, 40, 0}, {0, 40, 0}, 6.0f));
  add_polyline(v.pieces[0], pts, r);
  v.sketch_point = {30, 0, 0};
  v.sketch_direction = {1, 0, 0};
  finish(v);
  return v;
}

inline TestVessel s_two_view_vessel(float r = 5.0f) {
  TestVessel v;
  v.radius = r;
  v.pieces.resize(2);
  // Painted facing z: out along +x, round, back along -x to x = 15.
  std::vector<glm::vec3> a;
  append(a, line_points({0, 0, 0}, {50, 0, 0}, 6.0f));
  append(a, arc_points({50, 20, 0}, {0, -1, 0}, {1, 0, 0}, 20.0f, 0.0f, 3.14159265f, 20));
  append(a, line_points({50, 40, 0}, {15, 40, 0}, 6.0f));
  add_polyline(v.pieces[0], a, r);
  // Painted facing y, in the plane y = 40, starting inside the first piece's last stretch
  // (at x = 25): on along -x, round into +z, back along +x at z = 40.
  std::vector<glm::vec3> b;
  append(b, line_points({25, 40, 0}, {0, 40, 0}, 6.0f));
  append(b, arc_points({0, 40, 20}, {0, 0, -1}, {-1, 0, 0}, 20.0f, 0.0f, 3.14159265f, 20));
  append(b, line_points({0, 40, 40}, {50, 40, 40}, 6.0f));
  add_polyline(v.pieces[1], b, r);
  v.sketch_point = {25, 0, 0};
  v.sketch_direction = {1, 0, 0};
  finish(v);
  return v;
}

inline TestVessel y_vessel(float r_trunk = 5.0f, float r_child = 4.0f) {
  TestVessel v;
  v.radius = r_trunk;
  v.pieces.resize(1);
  anim::FlowSkeleton& s = v.pieces[0];
  add_polyline(s, line_points({0, 0, 0}, {50, 0, 0}, 10.0f), r_trunk);
  const auto junction = std::uint32_t(s.points.size() - 1);
  for (const float side : {1.0f, -1.0f}) {
    const glm::vec3 d(std::cos(0.5235988f), side * std::sin(0.5235988f), 0.0f);
    const std::vector<glm::vec3> pts = line_points({50, 0, 0}, glm::vec3(50, 0, 0) + 60.0f * d, 10.0f);
    const auto base = std::uint32_t(s.points.size());
    for (std::size_t i = 1; i < pts.size(); ++i) {
      s.points.push_back(pts[i]);
      // From the trunk's radius at the junction to the child's over the first stretch.
      s.radii.push_back(i == 1 ? 0.5f * (r_trunk + r_child) : r_child);
      s.segments.push_back({i == 1 ? junction : base + std::uint32_t(i) - 2, base + std::uint32_t(i) - 1});
    }
  }
  v.sketch_point = {25, 0, 0};
  v.sketch_direction = {1, 0, 0};
  finish(v);
  return v;
}

// Points on a sphere, nearly uniform (a Fibonacci lattice of n points).
inline std::vector<glm::vec3> sphere_directions(int n) {
  std::vector<glm::vec3> out;
  const float golden = 2.39996323f;
  for (int k = 0; k < n; ++k) {
    const float z = 1.0f - 2.0f * (float(k) + 0.5f) / float(n);
    const float rho = std::sqrt(std::max(0.0f, 1.0f - z * z));
    out.push_back({rho * std::cos(golden * float(k)), rho * std::sin(golden * float(k)), z});
  }
  return out;
}

}  // namespace bs::test
