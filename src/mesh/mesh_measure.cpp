#include "mesh/mesh_measure.hpp"

#include <glm/geometric.hpp>

namespace bs {

AABB mesh_bounds(const TriMesh& mesh) {
  AABB box;
  for (const glm::vec3& p : mesh.positions) box.grow(p);
  return box;
}

double mesh_area(const TriMesh& mesh) {
  double area = 0.0;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const glm::dvec3 a(mesh.positions[mesh.indices[t]]), b(mesh.positions[mesh.indices[t + 1]]),
        c(mesh.positions[mesh.indices[t + 2]]);
    area += 0.5 * glm::length(glm::cross(b - a, c - a));
  }
  return area;
}

double mesh_signed_volume(const TriMesh& mesh) {
  double vol = 0.0;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const glm::dvec3 a(mesh.positions[mesh.indices[t]]), b(mesh.positions[mesh.indices[t + 1]]),
        c(mesh.positions[mesh.indices[t + 2]]);
    vol += glm::dot(a, glm::cross(b, c));
  }
  return vol / 6.0;
}

}  // namespace bs
