#include "implicit/field.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include <glm/geometric.hpp>

#include "core/log.hpp"

namespace bs {
namespace {

constexpr std::uint32_t kLeafSize = 4;

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool valid_radius(float r) { return std::isfinite(r) && r > 0.0f; }
bool valid_weight(float w) { return std::isfinite(w) && w != 0.0f; }

}  // namespace

bool Field::add_point(const glm::vec3& centre, float radius, float weight) {
  if (!finite(centre) || !valid_radius(radius) || !valid_weight(weight)) {
    log::warn("Field::add_point: invalid point primitive skipped");
    return false;
  }
  m_prims.push_back(Primitive::make_point(centre, radius, weight));
  rebuild();
  return true;
}

bool Field::add_segment(const glm::vec3& a, const glm::vec3& b, float ra, float rb, float weight) {
  if (!finite(a) || !finite(b) || !valid_radius(ra) || !valid_radius(rb) || !valid_weight(weight)) {
    log::warn("Field::add_segment: invalid segment primitive skipped");
    return false;
  }
  m_prims.push_back(Primitive::make_segment(a, b, ra, rb, weight));
  rebuild();
  return true;
}

bool Field::add_cap(const glm::vec3& end, const glm::vec3& outward, float radius, float weight) {
  const float len = glm::length(outward);
  if (!finite(end) || !finite(outward) || !(len > 0.0f) || !std::isfinite(len) || !valid_radius(radius) ||
      !valid_weight(weight)) {
    log::warn("Field::add_cap: invalid cap primitive skipped");
    return false;
  }
  m_prims.push_back(Primitive::make_cap(end, outward / len, radius, weight));
  rebuild();
  return true;
}

std::size_t Field::add_skeleton(std::span<const glm::vec3> points, std::span<const float> radii,
                                std::span<const std::pair<std::uint32_t, std::uint32_t>> segments,
                                float weight, bool cap_free_ends) {
  if (!valid_weight(weight)) {
    log::warn("Field::add_skeleton: invalid weight, nothing added");
    return 0;
  }
  if (radii.size() != points.size()) {
    log::warn("Field::add_skeleton: radii count differs from point count; extra points ignored");
  }
  const std::size_t n = std::min(points.size(), radii.size());
  std::size_t added = 0, skipped = 0;
  std::vector<bool> used(n, false);
  std::vector<int> degree(n, 0);
  std::vector<std::uint32_t> other(n, 0);
  for (const auto& [i, j] : segments) {
    if (i >= n || j >= n || !finite(points[i]) || !finite(points[j]) || !valid_radius(radii[i]) ||
        !valid_radius(radii[j])) {
      ++skipped;
      continue;
    }
    m_prims.push_back(Primitive::make_segment(points[i], points[j], radii[i], radii[j], weight));
    used[i] = used[j] = true;
    if (i != j) {
      ++degree[i], ++degree[j];
      other[i] = j, other[j] = i;
    }
    ++added;
  }
  if (cap_free_ends) {
    for (std::size_t i = 0; i < n; ++i) {
      if (degree[i] != 1) continue;
      const glm::vec3 out = points[i] - points[other[i]];
      // A segment shorter than this is a point primitive (make_segment): no end to cap.
      if (!(glm::length(out) > 1e-6f * radii[i])) continue;
      m_prims.push_back(Primitive::make_cap(points[i], glm::normalize(out), radii[i], weight));
      ++added;
    }
  }
  // An isolated skeleton point (a dot painted with the brush) becomes a sphere.
  for (std::size_t i = 0; i < n; ++i) {
    if (used[i]) continue;
    if (!finite(points[i]) || !valid_radius(radii[i])) {
      ++skipped;
      continue;
    }
    m_prims.push_back(Primitive::make_point(points[i], radii[i], weight));
    ++added;
  }
  if (skipped) log::warn("Field::add_skeleton: skipped " + std::to_string(skipped) + " invalid entries");
  rebuild();
  return added;
}

void Field::clear() {
  m_prims.clear();
  rebuild();
}

void Field::rebuild() {
  m_positive_bounds = AABB{};
  m_all_bounds = AABB{};
  m_min_radius = 0.0f;
  bool first = true;
  for (const Primitive& p : m_prims) {
    m_all_bounds.grow(p.box);
    if (p.weight > 0.0) {
      m_positive_bounds.grow(p.box);
      const float r = float(p.min_radius());
      m_min_radius = first ? r : std::min(m_min_radius, r);
      first = false;
    }
  }
  m_order.resize(m_prims.size());
  std::iota(m_order.begin(), m_order.end(), 0u);
  m_nodes.clear();
  if (!m_prims.empty()) build(0, std::uint32_t(m_prims.size()));
}

std::uint32_t Field::build(std::uint32_t first, std::uint32_t count) {
  const std::uint32_t index = std::uint32_t(m_nodes.size());
  m_nodes.push_back({});
  AABB box, centres;
  for (std::uint32_t i = first; i < first + count; ++i) {
    box.grow(m_prims[m_order[i]].box);
    centres.grow(m_prims[m_order[i]].box.center());
  }
  m_nodes[index].box = box;
  if (count <= kLeafSize) {
    m_nodes[index].first = first;
    m_nodes[index].count = count;
    return index;
  }
  const glm::vec3 ext = centres.size();
  const int axis = ext.x >= ext.y && ext.x >= ext.z ? 0 : (ext.y >= ext.z ? 1 : 2);
  const std::uint32_t half = count / 2;
  // Ties broken by index so the tree (and so the summation order) is deterministic.
  std::nth_element(m_order.begin() + first, m_order.begin() + first + half,
                   m_order.begin() + first + count, [&](std::uint32_t a, std::uint32_t b) {
                     const float ca = m_prims[a].box.center()[axis];
                     const float cb = m_prims[b].box.center()[axis];
                     return ca < cb || (ca == cb && a < b);
                   });
  const std::uint32_t left = build(first, half);
  const std::uint32_t right = build(first + half, count - half);
  m_nodes[index].left = left;
  m_nodes[index].right = right;
  return index;
}

template <class Visit>
void Field::visit_point(const glm::vec3& p, Visit&& visit) const {
  if (m_nodes.empty() || !m_nodes[0].box.contains(p)) return;
  std::uint32_t stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = m_nodes[stack[--top]];
    if (node.count > 0) {
      for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
        const std::uint32_t id = m_order[i];
        if (m_prims[id].box.contains(p)) visit(m_prims[id]);
      }
      continue;
    }
    if (m_nodes[node.left].box.contains(p) && top < 64) stack[top++] = node.left;
    if (m_nodes[node.right].box.contains(p) && top < 64) stack[top++] = node.right;
  }
}

double Field::value_d(const glm::dvec3& p) const {
  double sum = 0.0;
  visit_point(glm::vec3(p), [&](const Primitive& prim) { sum += primitive_value(prim, p); });
  return sum;
}

float Field::value(const glm::vec3& p) const { return float(value_d(glm::dvec3(p))); }

FieldSample Field::sample(const glm::vec3& p) const {
  const glm::dvec3 dp(p);
  double sum = 0.0;
  glm::dvec3 grad(0.0);
  visit_point(p, [&](const Primitive& prim) { sum += primitive_value_gradient(prim, dp, grad); });
  return {float(sum), glm::vec3(grad)};
}

glm::vec3 Field::gradient(const glm::vec3& p) const { return sample(p).gradient; }

void Field::query(const AABB& box, std::vector<std::uint32_t>& out) const {
  out.clear();
  if (m_nodes.empty() || !m_nodes[0].box.overlaps(box)) return;
  std::uint32_t stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = m_nodes[stack[--top]];
    if (node.count > 0) {
      for (std::uint32_t i = node.first; i < node.first + node.count; ++i)
        if (m_prims[m_order[i]].box.overlaps(box)) out.push_back(m_order[i]);
      continue;
    }
    if (m_nodes[node.left].box.overlaps(box) && top < 64) stack[top++] = node.left;
    if (m_nodes[node.right].box.overlaps(box) && top < 64) stack[top++] = node.right;
  }
  std::sort(out.begin(), out.end());
}

}  // namespace bs
