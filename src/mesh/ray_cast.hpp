#pragma once
// Ray casts used to place a region painted from a second viewpoint at the depth of the
// surface under it, and to pick membrane-cell kernels.
//
// Field: the field is not a distance, so sphere tracing could step over thin parts.
// Instead the ray (clipped to the field's support bounds) is marched with a fixed step
// (default: a quarter of the smallest radius, so a tube of that radius is sampled at least
// ~8 times along a diameter) until the inside/outside state changes, then the crossing is
// bisected. A tangential graze thinner than the step can be missed. The first change of
// state is reported: an entry for an outside origin, the exit for an origin inside.
// Normal: -gradient, normalised (outward).
//
// TriMesh: Möller-Trumbore against every triangle (both faces), nearest hit; normal
// interpolated from the vertex normals when present, else the face normal. MeshRayCaster
// builds a BVH once for repeated casts on the same mesh.
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "implicit/aabb.hpp"
#include "implicit/field.hpp"
#include "mesh/tri_mesh.hpp"

namespace bs {

struct Ray {
  glm::vec3 origin{0.0f};
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  // need not be unit: t is in units of |direction|
};

struct RayHit {
  float t = 0.0f;                  // hit = origin + t * direction
  glm::vec3 point{0.0f};
  glm::vec3 normal{0.0f};          // unit, outward
  std::uint32_t triangle = std::numeric_limits<std::uint32_t>::max();  // mesh casts only
  glm::vec3 barycentric{0.0f};     // mesh casts only: weights of the triangle's 3 vertices
};

struct FieldRaySettings {
  float max_t = std::numeric_limits<float>::infinity();
  float step = 0.0f;  // world units; 0 = field.min_radius() / 4
  int bisection_steps = 40;
};

std::optional<RayHit> ray_cast(const Field& field, const Ray& ray, const FieldRaySettings& settings = {});
std::optional<RayHit> ray_cast(const TriMesh& mesh, const Ray& ray,
                               float max_t = std::numeric_limits<float>::infinity());

class MeshRayCaster {
public:
  explicit MeshRayCaster(const TriMesh& mesh);  // keeps a reference: the mesh must outlive it
  std::optional<RayHit> cast(const Ray& ray, float max_t = std::numeric_limits<float>::infinity()) const;

private:
  struct Node {
    AABB box;
    std::uint32_t first = 0, count = 0, left = 0, right = 0;
  };
  std::uint32_t build(std::uint32_t first, std::uint32_t count, int depth);
  const TriMesh& m_mesh;
  std::vector<std::uint32_t> m_tris;
  std::vector<AABB> m_boxes;
  std::vector<Node> m_nodes;
};

}  // namespace bs
