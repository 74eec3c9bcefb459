#include "anim/branch_graph.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <glm/geometric.hpp>

namespace bs::anim {

BranchGraph::BranchGraph(FlowSkeleton skeleton) : m_skeleton(std::move(skeleton)) {
  const FlowSkeleton& s = m_skeleton;
  const std::size_t n = s.points.size();
  std::vector<std::vector<std::uint32_t>> incident(n);
  for (std::uint32_t k = 0; k < s.segments.size(); ++k) {
    incident[s.segments[k][0]].push_back(k);
    incident[s.segments[k][1]].push_back(k);
  }
  std::vector<std::uint32_t> node_of(n, kNoIndex);
  for (std::uint32_t p = 0; p < n; ++p)
    if (!incident[p].empty() && incident[p].size() != 2) {
      node_of[p] = std::uint32_t(m_nodes.size());
      m_nodes.push_back({p, {}});
    }

  std::vector<bool> used(s.segments.size(), false);
  m_places.assign(s.segments.size(), {});
  auto walk = [&](std::uint32_t start, std::uint32_t first_segment) {
    Branch br;
    br.vertices.push_back(start);
    std::uint32_t cur = start, seg = first_segment;
    for (;;) {
      used[seg] = true;
      m_places[seg] = {std::uint32_t(m_branches.size()), std::uint32_t(br.vertices.size() - 1)};
      cur = s.segments[seg][0] == cur ? s.segments[seg][1] : s.segments[seg][0];
      br.vertices.push_back(cur);
      if (node_of[cur] != kNoIndex || cur == start) break;
      std::uint32_t next = kNoIndex;
      for (std::uint32_t k : incident[cur])
        if (!used[k]) {
          next = k;
          break;
        }
      if (next == kNoIndex) break;  // unreachable for a sanitised skeleton
      seg = next;
    }
    return br;
  };

  for (std::uint32_t nd = 0; nd < m_nodes.size(); ++nd) {
    const std::uint32_t p = m_nodes[nd].vertex;
    for (std::uint32_t k : incident[p]) {
      if (used[k]) continue;
      Branch br = walk(p, k);
      br.start_node = nd;
      br.end_node = node_of[br.vertices.back()];
      const auto b = std::uint32_t(m_branches.size());
      m_nodes[nd].ends.push_back({b, true});
      if (br.end_node != kNoIndex) m_nodes[br.end_node].ends.push_back({b, false});
      m_branches.push_back(std::move(br));
    }
  }
  for (std::uint32_t p = 0; p < n; ++p) {
    if (incident[p].size() != 2 || used[incident[p][0]]) continue;
    Branch br = walk(p, incident[p][0]);
    br.closed = true;
    m_branches.push_back(std::move(br));
  }

  // Components: branches joined through their nodes.
  std::vector<std::uint32_t> parent(m_branches.size());
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const BranchNode& nd : m_nodes)
    for (const BranchEnd& e : nd.ends) {
      const std::uint32_t a = find(nd.ends.front().branch), b = find(e.branch);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  std::vector<std::uint32_t> id(m_branches.size(), kNoIndex);
  for (std::uint32_t b = 0; b < m_branches.size(); ++b) {
    const std::uint32_t root = find(b);
    if (id[root] == kNoIndex) id[root] = std::uint32_t(m_components++);
    m_branches[b].component = id[root];
  }

  for (Branch& br : m_branches) {
    br.arc.assign(br.vertices.size(), 0.0f);
    for (std::size_t i = 1; i < br.vertices.size(); ++i)
      br.arc[i] = br.arc[i - 1] + glm::length(s.points[br.vertices[i]] - s.points[br.vertices[i - 1]]);
  }

  m_tangents.resize(m_branches.size());
  for (std::uint32_t b = 0; b < m_branches.size(); ++b) {
    const Branch& br = m_branches[b];
    auto& tangents = m_tangents[b];
    tangents.resize(br.vertices.size());
    for (std::uint32_t i = 0; i < br.vertices.size(); ++i) {
      const float h = s.radii[br.vertices[i]];
      glm::vec3 chord = point_at(b, br.arc[i] + h) - point_at(b, br.arc[i] - h);
      if (!br.closed && !(glm::length(chord) > 1e-6f * h)) {
        // A branch much shorter than its radius: its own direction.
        chord = s.points[br.vertices.back()] - s.points[br.vertices.front()];
      }
      const float len = glm::length(chord);
      tangents[i] = len > 0.0f ? chord / len : glm::vec3(1, 0, 0);
    }
    // A ring's last vertex is its first.
    if (br.closed) tangents.back() = tangents.front();
  }
}

std::pair<std::uint32_t, float> BranchGraph::arc_place(std::uint32_t b, float s) const {
  const Branch& br = m_branches[b];
  const float len = br.length();
  if (br.closed && len > 0.0f) {
    s = std::fmod(s, len);
    if (s < 0.0f) s += len;
  }
  s = std::clamp(s, 0.0f, len);
  // The segment [arc[i], arc[i + 1]] holding s.
  auto it = std::upper_bound(br.arc.begin() + 1, br.arc.end() - 1, s);
  const auto i = std::uint32_t(it - br.arc.begin() - 1);
  const float piece = br.arc[i + 1] - br.arc[i];
  const float t = piece > 0.0f ? std::clamp((s - br.arc[i]) / piece, 0.0f, 1.0f) : 0.0f;
  return {i, t};
}

glm::vec3 BranchGraph::point_at(std::uint32_t b, float s) const {
  if (m_branches[b].vertices.size() < 2) return vertex_point(b, 0);
  const auto [i, t] = arc_place(b, s);
  return vertex_point(b, i) + t * (vertex_point(b, i + 1) - vertex_point(b, i));
}

float BranchGraph::radius_at(std::uint32_t b, float s) const {
  if (m_branches[b].vertices.size() < 2) return vertex_radius(b, 0);
  const auto [i, t] = arc_place(b, s);
  return vertex_radius(b, i) + t * (vertex_radius(b, i + 1) - vertex_radius(b, i));
}

glm::vec3 BranchGraph::outward(const BranchEnd& e) const {
  return e.at_start ? m_tangents[e.branch].front() : -m_tangents[e.branch].back();
}

float BranchGraph::end_radius(const BranchEnd& e) const {
  const Branch& br = m_branches[e.branch];
  const float r_node = e.at_start ? vertex_radius(e.branch, 0) : vertex_radius(e.branch, std::uint32_t(br.vertices.size() - 1));
  return radius_at(e.branch, e.at_start ? r_node : br.length() - r_node);
}

}  // namespace bs::anim
