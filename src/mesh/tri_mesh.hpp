#pragma once
// An indexed triangle mesh: the plain arrays the core hands to the renderer and to the
// glTF exporter. Triangles are counter-clockwise seen from outside (outward normals).
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace bs {

struct TriMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;       // one per position, unit length (may be empty)
  std::vector<std::uint32_t> indices;   // 3 per triangle

  std::size_t vertex_count() const { return positions.size(); }
  std::size_t triangle_count() const { return indices.size() / 3; }
  bool empty() const { return indices.empty(); }
};

}  // namespace bs
