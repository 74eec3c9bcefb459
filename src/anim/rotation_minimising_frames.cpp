#include "anim/rotation_minimising_frames.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

namespace bs::anim {

namespace {

glm::vec3 orthonormal_to(const glm::vec3& t, const glm::vec3& v) {
  const glm::vec3 o = v - glm::dot(v, t) * t;
  const float len = glm::length(o);
  return len > 1e-6f && std::isfinite(len) ? o / len : any_normal(t);
}

// Frames along branch b from its end `at_start` (else from its last vertex), seeded with
// `normal` there.
std::vector<Frame> branch_frames(const BranchGraph& g, std::uint32_t b, bool at_start, const glm::vec3& normal) {
  const Branch& br = g.branches()[b];
  const std::size_t n = br.vertices.size();
  std::vector<glm::vec3> points(n), tangents(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = at_start ? i : n - 1 - i;
    points[i] = g.vertex_point(b, std::uint32_t(k));
    tangents[i] = at_start ? g.vertex_tangent(b, std::uint32_t(k)) : -g.vertex_tangent(b, std::uint32_t(k));
  }
  std::vector<Frame> f = double_reflection(points, tangents, normal);
  if (!at_start) {
    std::reverse(f.begin(), f.end());
    for (Frame& fr : f) fr.tangent = -fr.tangent;
  }
  return f;
}

}  // namespace

glm::vec3 any_normal(const glm::vec3& t) {
  const glm::vec3 a = std::abs(t.x) <= std::abs(t.y) && std::abs(t.x) <= std::abs(t.z) ? glm::vec3(1, 0, 0)
                      : std::abs(t.y) <= std::abs(t.z)                                   ? glm::vec3(0, 1, 0)
                                                                                         : glm::vec3(0, 0, 1);
  const glm::vec3 o = a - glm::dot(a, t) * t;
  const float len = glm::length(o);
  return len > 0.0f ? o / len : glm::vec3(0, 1, 0);
}

glm::vec3 rotate_between(const glm::vec3& from, const glm::vec3& to, const glm::vec3& v) {
  const float c = glm::dot(from, to);
  const glm::vec3 axis = glm::cross(from, to);
  const float s = glm::length(axis);
  if (s < 1e-6f) {
    if (c > 0.0f) return v;
    // Opposite: a half turn about a fixed axis orthogonal to `from`.
    const glm::vec3 k = any_normal(from);
    return 2.0f * glm::dot(v, k) * k - v;
  }
  const glm::vec3 k = axis / s;
  // Rodrigues: v cos + (k x v) sin + k (k.v)(1 - cos).
  return v * c + glm::cross(k, v) * s + k * (glm::dot(k, v) * (1.0f - c));
}

std::vector<Frame> double_reflection(std::span<const glm::vec3> points, std::span<const glm::vec3> tangents,
                                     const glm::vec3& first_normal) {
  const std::size_t n = std::min(points.size(), tangents.size());
  std::vector<Frame> f(n);
  if (n == 0) return f;
  f[0].tangent = tangents[0];
  f[0].normal = orthonormal_to(tangents[0], first_normal);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const glm::vec3 v1 = points[i + 1] - points[i];
    const float c1 = glm::dot(v1, v1);
    glm::vec3 r_l = f[i].normal, t_l = f[i].tangent;
    if (c1 > 0.0f) {
      r_l = r_l - (2.0f / c1) * glm::dot(v1, r_l) * v1;
      t_l = t_l - (2.0f / c1) * glm::dot(v1, t_l) * v1;
    }
    const glm::vec3 v2 = tangents[i + 1] - t_l;
    const float c2 = glm::dot(v2, v2);
    glm::vec3 r = c2 > 0.0f ? r_l - (2.0f / c2) * glm::dot(v2, r_l) * v2 : r_l;
    f[i + 1].tangent = tangents[i + 1];
    f[i + 1].normal = orthonormal_to(tangents[i + 1], r);
  }
  return f;
}

GraphFrames graph_frames(const BranchGraph& g) {
  const auto& branches = g.branches();
  GraphFrames out;
  out.branch.resize(branches.size());
  out.parent.assign(branches.size(), kNoIndex);
  std::vector<bool> framed(branches.size(), false);
  for (std::uint32_t root = 0; root < branches.size(); ++root) {
    if (framed[root]) continue;
    out.branch[root] = branch_frames(g, root, true, any_normal(g.vertex_tangent(root, 0)));
    framed[root] = true;
    out.order.push_back(root);
    std::deque<std::uint32_t> queue{root};
    while (!queue.empty()) {
      const std::uint32_t b = queue.front();
      queue.pop_front();
      const Branch& br = branches[b];
      for (const bool at_start : {true, false}) {
        const std::uint32_t node = at_start ? br.start_node : br.end_node;
        if (node == kNoIndex) continue;
        const Frame& pf = at_start ? out.branch[b].front() : out.branch[b].back();
        // The parent's direction of travel into the node.
        const glm::vec3 through = at_start ? -pf.tangent : pf.tangent;
        for (const BranchEnd& e : g.nodes()[node].ends) {
          if (framed[e.branch]) continue;
          const glm::vec3 normal = rotate_between(through, g.outward(e), pf.normal);
          out.branch[e.branch] = branch_frames(g, e.branch, e.at_start, normal);
          out.parent[e.branch] = b;
          framed[e.branch] = true;
          out.order.push_back(e.branch);
          queue.push_back(e.branch);
        }
      }
    }
  }
  return out;
}

}  // namespace bs::anim
