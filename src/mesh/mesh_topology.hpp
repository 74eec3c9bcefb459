#pragma once
// Topology of a TriMesh: connected components (triangles sharing a vertex index are
// connected), Euler characteristic V - E + F over the vertices used by triangles, and the
// genus of a closed orientable mesh: sum over components of (2 - chi_c) / 2, i.e.
// (2 C - chi) / 2. Vertices referenced by no triangle are ignored.
#include <cstdint>
#include <vector>

#include "mesh/tri_mesh.hpp"

namespace bs {

struct MeshComponents {
  std::size_t count = 0;
  // Per vertex: its component in [0, count), or UINT32_MAX when no triangle uses it.
  // Components are numbered in order of their first triangle.
  std::vector<std::uint32_t> vertex_component;
};

MeshComponents connected_components(const TriMesh& mesh);
long euler_characteristic(const TriMesh& mesh);
// Meaningful for closed orientable meshes; a hollow sphere with a cavity (two components
// of genus 0) gives 0.
long genus(const TriMesh& mesh);

}  // namespace bs
