#pragma once
// Shared checks of geometric truths about a TriMesh, written independently of the code
// under test (src/mesh). Each returns a gtest AssertionResult whose message says what is
// wrong and where, so tests read EXPECT_TRUE(bs::test::is_watertight(mesh)).
//
//   is_watertight        every undirected edge in exactly 2 triangles and every directed
//                        edge exactly once (closed + consistently oriented)
//   is_vertex_manifold   the triangles around each vertex form one disc (a single cycle)
//   has_no_degenerate_triangles  distinct indices and area > min_area
//   is_outward           signed volume > 0
//   normals_agree        vertex normals unit length, and each one within max_angle of the
//                        area-weighted normal of its incident faces
//   closed_manifold      all of the above but normals
//   component_count, euler_characteristic, genus
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <sstream>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "mesh/tri_mesh.hpp"

namespace bs::test {

inline ::testing::AssertionResult indices_valid(const TriMesh& m) {
  if (m.indices.size() % 3 != 0) return ::testing::AssertionFailure() << "index count not a multiple of 3";
  for (std::size_t i = 0; i < m.indices.size(); ++i)
    if (m.indices[i] >= m.positions.size())
      return ::testing::AssertionFailure() << "index " << i << " out of range";
  return ::testing::AssertionSuccess();
}

inline std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) { return std::uint64_t(a) << 32 | b; }

inline ::testing::AssertionResult is_watertight(const TriMesh& m) {
  if (auto r = indices_valid(m); !r) return r;
  std::vector<std::uint64_t> directed;
  directed.reserve(m.indices.size());
  for (std::size_t t = 0; t < m.indices.size(); t += 3)
    for (int e = 0; e < 3; ++e) directed.push_back(edge_key(m.indices[t + e], m.indices[t + (e + 1) % 3]));
  std::sort(directed.begin(), directed.end());
  for (std::size_t i = 0; i + 1 < directed.size(); ++i)
    if (directed[i] == directed[i + 1])
      return ::testing::AssertionFailure() << "directed edge " << (directed[i] >> 32) << "->"
                                           << (directed[i] & 0xffffffffu) << " used twice (inconsistent orientation or non-manifold)";
  for (std::uint64_t k : directed) {
    const std::uint64_t rev = edge_key(std::uint32_t(k & 0xffffffffu), std::uint32_t(k >> 32));
    if (!std::binary_search(directed.begin(), directed.end(), rev))
      return ::testing::AssertionFailure() << "edge " << (k >> 32) << "->" << (k & 0xffffffffu)
                                           << " has no opposite (hole or flipped triangle)";
  }
  return ::testing::AssertionSuccess();
}

inline ::testing::AssertionResult is_vertex_manifold(const TriMesh& m) {
  if (auto r = indices_valid(m); !r) return r;
  // Around vertex v, each triangle (v, a, b) gives a link edge a -> b; a disc means these
  // link edges form a single cycle.
  std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> link(m.positions.size());
  for (std::size_t t = 0; t < m.indices.size(); t += 3)
    for (int e = 0; e < 3; ++e)
      link[m.indices[t + e]].push_back({m.indices[t + (e + 1) % 3], m.indices[t + (e + 2) % 3]});
  for (std::size_t v = 0; v < link.size(); ++v) {
    auto& l = link[v];
    if (l.empty()) continue;
    std::map<std::uint32_t, std::uint32_t> next;
    for (auto [a, b] : l) {
      if (!next.emplace(a, b).second)
        return ::testing::AssertionFailure() << "vertex " << v << ": link vertex " << a << " repeated";
    }
    std::size_t steps = 0;
    std::uint32_t cur = l[0].first;
    do {
      auto it = next.find(cur);
      if (it == next.end()) return ::testing::AssertionFailure() << "vertex " << v << ": open fan (boundary)";
      cur = it->second;
      ++steps;
    } while (cur != l[0].first && steps <= l.size());
    if (steps != l.size())
      return ::testing::AssertionFailure() << "vertex " << v << ": " << l.size() << " triangles form more than one fan";
  }
  return ::testing::AssertionSuccess();
}

inline ::testing::AssertionResult has_no_degenerate_triangles(const TriMesh& m, double min_area = 0.0) {
  if (auto r = indices_valid(m); !r) return r;
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const auto i = m.indices[t], j = m.indices[t + 1], k = m.indices[t + 2];
    if (i == j || j == k || i == k) return ::testing::AssertionFailure() << "triangle " << t / 3 << " repeats an index";
    const glm::dvec3 a(m.positions[i]), b(m.positions[j]), c(m.positions[k]);
    const double area = 0.5 * glm::length(glm::cross(b - a, c - a));
    if (!(area > min_area))
      return ::testing::AssertionFailure() << "triangle " << t / 3 << " has area " << area;
  }
  return ::testing::AssertionSuccess();
}

inline double signed_volume(const TriMesh& m) {
  double v = 0.0;
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const glm::dvec3 a(m.positions[m.indices[t]]), b(m.positions[m.indices[t + 1]]), c(m.positions[m.indices[t + 2]]);
    v += glm::dot(a, glm::cross(b, c));
  }
  return v / 6.0;
}

inline ::testing::AssertionResult is_outward(const TriMesh& m) {
  const double v = signed_volume(m);
  if (v > 0.0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "signed volume " << v << " <= 0 (inward orientation)";
}

inline ::testing::AssertionResult normals_agree(const TriMesh& m, double max_angle_deg = 60.0) {
  if (auto r = indices_valid(m); !r) return r;
  if (m.normals.size() != m.positions.size())
    return ::testing::AssertionFailure() << m.normals.size() << " normals for " << m.positions.size() << " vertices";
  std::vector<glm::dvec3> face_sum(m.positions.size(), glm::dvec3(0.0));
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const glm::dvec3 a(m.positions[m.indices[t]]), b(m.positions[m.indices[t + 1]]), c(m.positions[m.indices[t + 2]]);
    const glm::dvec3 n = glm::cross(b - a, c - a);  // area-weighted
    for (int e = 0; e < 3; ++e) face_sum[m.indices[t + e]] += n;
  }
  const double min_cos = std::cos(max_angle_deg * 3.14159265358979 / 180.0);
  for (std::size_t v = 0; v < m.normals.size(); ++v) {
    const glm::dvec3 n(m.normals[v]);
    if (std::abs(glm::length(n) - 1.0) > 1e-4)
      return ::testing::AssertionFailure() << "normal " << v << " has length " << glm::length(n);
    const double len = glm::length(face_sum[v]);
    if (len == 0.0) continue;
    if (glm::dot(n, face_sum[v]) / len < min_cos)
      return ::testing::AssertionFailure() << "normal " << v << " is more than " << max_angle_deg
                                           << " degrees from its faces' normal";
  }
  return ::testing::AssertionSuccess();
}

inline std::size_t component_count(const TriMesh& m) {
  std::vector<std::uint32_t> parent(m.positions.size());
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3)
    for (int e = 1; e < 3; ++e) parent[find(m.indices[t + e])] = find(m.indices[t]);
  std::vector<bool> root(m.positions.size(), false);
  std::size_t count = 0;
  for (std::uint32_t i : m.indices) {
    const auto r = find(i);
    if (!root[r]) {
      root[r] = true;
      ++count;
    }
  }
  return count;
}

inline long euler_characteristic(const TriMesh& m) {
  std::vector<bool> used(m.positions.size(), false);
  long v = 0;
  for (std::uint32_t i : m.indices) v += used[i] ? 0 : (used[i] = true, 1);
  std::vector<std::uint64_t> edges;
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3)
    for (int e = 0; e < 3; ++e) {
      auto a = m.indices[t + e], b = m.indices[t + (e + 1) % 3];
      edges.push_back(edge_key(std::min(a, b), std::max(a, b)));
    }
  std::sort(edges.begin(), edges.end());
  const long e = long(std::unique(edges.begin(), edges.end()) - edges.begin());
  return v - e + long(m.indices.size() / 3);
}

// Total genus of a closed orientable mesh: sum over components of (2 - chi_c) / 2.
inline long genus(const TriMesh& m) {
  return (2 * long(test::component_count(m)) - test::euler_characteristic(m)) / 2;
}

inline ::testing::AssertionResult closed_manifold(const TriMesh& m) {
  if (auto r = is_watertight(m); !r) return r;
  if (auto r = is_vertex_manifold(m); !r) return r;
  if (auto r = has_no_degenerate_triangles(m); !r) return r;
  return is_outward(m);
}

}  // namespace bs::test
