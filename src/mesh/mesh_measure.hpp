#pragma once
// Measures of a TriMesh: bounding box, surface area, signed volume (divergence theorem:
// sum over triangles of det(a, b, c) / 6, positive for a closed outward-oriented mesh).
// Sums run in double over triangles in index order, so results are deterministic.
#include "implicit/aabb.hpp"
#include "mesh/tri_mesh.hpp"

namespace bs {

AABB mesh_bounds(const TriMesh& mesh);
double mesh_area(const TriMesh& mesh);
double mesh_signed_volume(const TriMesh& mesh);

}  // namespace bs
