#pragma once
// The scalar field of a skeleton: a sum of SCALIS primitives (see primitive.hpp,
// scalis_kernel.hpp). Positive primitives add matter; negative ones dig holes. The surface
// is {p : value(p) = scalis::kIso}; inside is value > kIso, so the field decreases outward
// and the outward normal is -gradient.
//
// A BVH over the primitives' compact supports makes value(p) touch only the primitives
// whose support box contains p. The BVH is rebuilt by every add_* call, so a const Field
// can be read from several threads at once.
//
// Skeleton input (add_skeleton): points[i] (3D, placed by the caller), radii[i] > 0 (one
// per point), segments = pairs of point indices. Invalid entries (out-of-range index,
// non-finite coordinate, radius <= 0 or non-finite) are skipped with a warning; the count
// of primitives added is returned. A point used by no segment becomes a sphere. With
// cap_free_ends, every point used by exactly one segment (a free end) also gets a cap
// (add_cap) pointing away from that segment.
//
// Known behaviour of SCALIS segments (measured, see tests/implicit): a long constant-radius
// tube has its surface at r (exact up to quadrature, any scale); a cone follows the
// linear radius within ~0.3% away from its ends and ~1.4% within 2 radii of them. A free
// end (a skeleton vertex of degree 1) is not capped by add_skeleton: on the axis the
// surface stops 0.45 r short of the end point, as the kernel window is cut there, and the
// tube narrows over the last ~2 r. add_cap gives such an end its hemisphere (see
// primitive.hpp: a constant-radius segment with caps at both ends is exactly a capsule).
// Next to a thick branch of radius R_t, a thin one keeps its radius within 3% from 2.5 R_t
// off the thick axis on (exactly beyond 3 R_t: compact support).
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "implicit/aabb.hpp"
#include "implicit/primitive.hpp"

namespace bs {

struct FieldSample {
  float value = 0.0f;
  glm::vec3 gradient{0.0f};
};

class Field {
public:
  // Each returns false (and adds nothing) for invalid input.
  bool add_point(const glm::vec3& centre, float radius, float weight = 1.0f);
  bool add_segment(const glm::vec3& a, const glm::vec3& b, float ra, float rb,
                   float weight = 1.0f);
  // The cap of a free segment end at `end`, `outward` pointing away from the segment
  // (any non-zero length), radius = the segment's radius there, weight = the segment's.
  bool add_cap(const glm::vec3& end, const glm::vec3& outward, float radius, float weight = 1.0f);
  std::size_t add_skeleton(std::span<const glm::vec3> points, std::span<const float> radii,
                           std::span<const std::pair<std::uint32_t, std::uint32_t>> segments,
                           float weight = 1.0f, bool cap_free_ends = false);
  void clear();

  float value(const glm::vec3& p) const;
  glm::vec3 gradient(const glm::vec3& p) const;
  FieldSample sample(const glm::vec3& p) const;
  double value_d(const glm::dvec3& p) const;

  // Union of the supports of the positive primitives: the surface lies inside it.
  AABB bounds() const { return m_positive_bounds; }
  // Union of all supports (negative ones included).
  AABB support_bounds() const { return m_all_bounds; }
  // Smallest radius of a positive primitive (0 when there is none).
  float min_radius() const { return m_min_radius; }
  bool empty() const { return m_prims.empty(); }
  bool has_positive() const { return !m_positive_bounds.empty(); }

  const std::vector<Primitive>& primitives() const { return m_prims; }
  // Indices (ascending) of the primitives whose support box overlaps `box`.
  void query(const AABB& box, std::vector<std::uint32_t>& out) const;

private:
  struct Node {
    AABB box;
    std::uint32_t first = 0, count = 0;  // leaf: range in m_order; inner: count == 0
    std::uint32_t left = 0, right = 0;
  };
  void rebuild();
  std::uint32_t build(std::uint32_t first, std::uint32_t count);
  template <class Visit>
  void visit_point(const glm::vec3& p, Visit&& visit) const;

  std::vector<Primitive> m_prims;
  std::vector<std::uint32_t> m_order;
  std::vector<Node> m_nodes;
  AABB m_positive_bounds, m_all_bounds;
  float m_min_radius = 0.0f;
};

}  // namespace bs
