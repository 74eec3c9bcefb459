#include "mesh/ray_cast.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "implicit/scalis_kernel.hpp"

namespace bs {
namespace {

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Slab test: the [t0, t1] part of the ray inside the box.
bool clip_to_box(const Ray& ray, const AABB& box, float& t0, float& t1) {
  for (int a = 0; a < 3; ++a) {
    const float d = ray.direction[a], o = ray.origin[a];
    if (std::abs(d) < 1e-30f) {
      if (o < box.min[a] || o > box.max[a]) return false;
      continue;
    }
    float ta = (box.min[a] - o) / d, tb = (box.max[a] - o) / d;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

// Möller-Trumbore; false when parallel or outside.
bool intersect(const Ray& ray, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, float& t,
               float& u, float& v) {
  const glm::vec3 e1 = b - a, e2 = c - a;
  const glm::vec3 p = glm::cross(ray.direction, e2);
  const float det = glm::dot(e1, p);
  if (std::abs(det) < 1e-20f) return false;
  const float inv = 1.0f / det;
  const glm::vec3 s = ray.origin - a;
  u = glm::dot(s, p) * inv;
  if (u < 0.0f || u > 1.0f) return false;
  const glm::vec3 q = glm::cross(s, e1);
  v = glm::dot(ray.direction, q) * inv;
  if (v < 0.0f || u + v > 1.0f) return false;
  t = glm::dot(e2, q) * inv;
  return true;
}

void test_triangle(const TriMesh& mesh, const Ray& ray, std::uint32_t tri, float max_t,
                   std::optional<RayHit>& best) {
  const glm::vec3& a = mesh.positions[mesh.indices[3 * tri]];
  const glm::vec3& b = mesh.positions[mesh.indices[3 * tri + 1]];
  const glm::vec3& c = mesh.positions[mesh.indices[3 * tri + 2]];
  float t, u, v;
  if (!intersect(ray, a, b, c, t, u, v) || t < 0.0f || t > max_t) return;
  // Ties go to the lower triangle index, whatever the traversal order.
  if (best && (t > best->t || (t == best->t && tri > best->triangle))) return;
  RayHit hit;
  hit.t = t;
  hit.point = ray.origin + t * ray.direction;
  hit.triangle = tri;
  hit.barycentric = {1.0f - u - v, u, v};
  glm::vec3 n = glm::cross(b - a, c - a);
  if (mesh.normals.size() == mesh.positions.size()) {
    const glm::vec3 s = hit.barycentric.x * mesh.normals[mesh.indices[3 * tri]] +
                        hit.barycentric.y * mesh.normals[mesh.indices[3 * tri + 1]] +
                        hit.barycentric.z * mesh.normals[mesh.indices[3 * tri + 2]];
    if (glm::length(s) > 1e-20f) n = s;
  }
  hit.normal = glm::length(n) > 0.0f ? glm::normalize(n) : glm::vec3(0.0f);
  best = hit;
}

bool valid_mesh(const TriMesh& mesh) {
  for (std::uint32_t i : mesh.indices)
    if (i >= mesh.positions.size()) return false;
  return true;
}

}  // namespace

std::optional<RayHit> ray_cast(const Field& field, const Ray& ray, const FieldRaySettings& settings) {
  if (!finite(ray.origin) || !finite(ray.direction) || glm::length(ray.direction) <= 0.0f ||
      field.empty() || !field.has_positive())
    return std::nullopt;
  float t0 = 0.0f, t1 = settings.max_t;
  if (!clip_to_box(ray, field.bounds(), t0, t1)) return std::nullopt;
  const float dir_len = glm::length(ray.direction);
  float step = settings.step > 0.0f ? settings.step : field.min_radius() / 4.0f;
  step /= dir_len;  // in t units
  if (!(step > 0.0f)) return std::nullopt;
  const double iso = scalis::kIso;
  auto inside = [&](float t) { return field.value_d(glm::dvec3(ray.origin + t * ray.direction)) > iso; };
  const bool start = inside(t0);
  float prev = t0;
  // t from an integer count, so a step below float resolution still advances.
  for (long i = 1;; ++i) {
    const float tc = std::min(t0 + float(double(i) * step), t1);
    if (inside(tc) != start) {
      float lo = prev, hi = tc;
      for (int i = 0; i < settings.bisection_steps; ++i) {
        const float mid = 0.5f * (lo + hi);
        (inside(mid) == start ? lo : hi) = mid;
      }
      RayHit hit;
      hit.t = 0.5f * (lo + hi);
      hit.point = ray.origin + hit.t * ray.direction;
      const glm::vec3 g = field.gradient(hit.point);
      hit.normal = glm::length(g) > 0.0f ? -glm::normalize(g) : -glm::normalize(ray.direction);
      return hit;
    }
    prev = tc;
    if (tc >= t1) break;
  }
  return std::nullopt;
}

std::optional<RayHit> ray_cast(const TriMesh& mesh, const Ray& ray, float max_t) {
  if (!finite(ray.origin) || !finite(ray.direction) || !valid_mesh(mesh)) return std::nullopt;
  std::optional<RayHit> best;
  for (std::uint32_t t = 0; t < mesh.triangle_count(); ++t) test_triangle(mesh, ray, t, max_t, best);
  return best;
}

MeshRayCaster::MeshRayCaster(const TriMesh& mesh) : m_mesh(mesh) {
  if (!valid_mesh(mesh) || mesh.triangle_count() == 0) return;
  const std::uint32_t n = std::uint32_t(mesh.triangle_count());
  m_tris.resize(n);
  m_boxes.resize(n);
  for (std::uint32_t t = 0; t < n; ++t) {
    m_tris[t] = t;
    for (int k = 0; k < 3; ++k) m_boxes[t].grow(mesh.positions[mesh.indices[3 * t + k]]);
  }
  build(0, n, 0);
}

std::uint32_t MeshRayCaster::build(std::uint32_t first, std::uint32_t count, int depth) {
  const std::uint32_t index = std::uint32_t(m_nodes.size());
  m_nodes.push_back({});
  AABB box, centres;
  for (std::uint32_t i = first; i < first + count; ++i) {
    box.grow(m_boxes[m_tris[i]]);
    centres.grow(m_boxes[m_tris[i]].center());
  }
  m_nodes[index].box = box;
  if (count <= 8 || depth > 40) {
    m_nodes[index].first = first;
    m_nodes[index].count = count;
    return index;
  }
  const glm::vec3 ext = centres.size();
  const int axis = ext.x >= ext.y && ext.x >= ext.z ? 0 : (ext.y >= ext.z ? 1 : 2);
  const std::uint32_t half = count / 2;
  std::nth_element(m_tris.begin() + first, m_tris.begin() + first + half, m_tris.begin() + first + count,
                   [&](std::uint32_t a, std::uint32_t b) {
                     const float ca = m_boxes[a].center()[axis], cb = m_boxes[b].center()[axis];
                     return ca < cb || (ca == cb && a < b);
                   });
  const std::uint32_t l = build(first, half, depth + 1);
  const std::uint32_t r = build(first + half, count - half, depth + 1);
  m_nodes[index].left = l;
  m_nodes[index].right = r;
  return index;
}

std::optional<RayHit> MeshRayCaster::cast(const Ray& ray, float max_t) const {
  if (m_nodes.empty() || !finite(ray.origin) || !finite(ray.direction)) return std::nullopt;
  std::optional<RayHit> best;
  std::vector<std::uint32_t> stack{0};
  while (!stack.empty()) {
    const Node& node = m_nodes[stack.back()];
    stack.pop_back();
    float t0 = 0.0f, t1 = best ? std::min(best->t, max_t) : max_t;
    // Slightly grown so that hits on a box face are not lost to rounding.
    if (!clip_to_box(ray, node.box.expanded(1e-6f * (1.0f + glm::length(node.box.size()))), t0, t1)) continue;
    if (node.count > 0) {
      for (std::uint32_t i = node.first; i < node.first + node.count; ++i)
        test_triangle(m_mesh, ray, m_tris[i], max_t, best);
      continue;
    }
    stack.push_back(node.left);
    stack.push_back(node.right);
  }
  return best;
}

}  // namespace bs
