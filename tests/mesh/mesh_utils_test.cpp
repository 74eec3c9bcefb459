#include <gtest/gtest.h>

#include "mesh/mesh_measure.hpp"
#include "mesh/mesh_topology.hpp"
#include "mesh/polygonizer.hpp"
#include "test_shapes.hpp"
#include "util/mesh_checks.hpp"

namespace bs {
namespace {

// Unit cube, 12 outward triangles.
TriMesh cube() {
  TriMesh m;
  for (int i = 0; i < 8; ++i) m.positions.push_back({float(i & 1), float((i >> 1) & 1), float((i >> 2) & 1)});
  m.indices = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
               2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
  return m;
}

TEST(MeshUtils, CubeMeasuresAndTopology) {
  const TriMesh m = cube();
  EXPECT_TRUE(test::closed_manifold(m));
  EXPECT_NEAR(mesh_signed_volume(m), 1.0, 1e-9);
  EXPECT_NEAR(mesh_area(m), 6.0, 1e-9);
  EXPECT_EQ(euler_characteristic(m), 2);
  EXPECT_EQ(genus(m), 0);
  EXPECT_EQ(connected_components(m).count, 1u);
  const AABB b = mesh_bounds(m);
  EXPECT_EQ(b.min, glm::vec3(0.0f));
  EXPECT_EQ(b.max, glm::vec3(1.0f));
  // Flipping every triangle flips the volume and breaks is_outward, not watertightness.
  TriMesh f = m;
  for (std::size_t t = 0; t < f.indices.size(); t += 3) std::swap(f.indices[t + 1], f.indices[t + 2]);
  EXPECT_NEAR(mesh_signed_volume(f), -1.0, 1e-9);
  EXPECT_TRUE(test::is_watertight(f));
  EXPECT_FALSE(test::is_outward(f));
}

TEST(MeshUtils, ChecksCatchBrokenMeshes) {
  TriMesh open = cube();
  open.indices.resize(open.indices.size() - 3);
  EXPECT_FALSE(test::is_watertight(open));
  TriMesh flipped = cube();
  std::swap(flipped.indices[1], flipped.indices[2]);
  EXPECT_FALSE(test::is_watertight(flipped));
  // Two cubes sharing one corner vertex: watertight edges, but the vertex is not a disc.
  TriMesh bow = cube();
  const TriMesh c = cube();
  const std::uint32_t base = std::uint32_t(bow.positions.size());
  for (const auto& p : c.positions) bow.positions.push_back(p + glm::vec3(1.0f));
  for (std::uint32_t i : c.indices) bow.indices.push_back(i == 0 ? 7 : i + base);
  EXPECT_TRUE(test::is_watertight(bow));
  EXPECT_FALSE(test::is_vertex_manifold(bow));
  TriMesh degenerate = cube();
  degenerate.positions[3] = degenerate.positions[0];
  degenerate.positions[1] = degenerate.positions[0];
  EXPECT_FALSE(test::has_no_degenerate_triangles(degenerate));
  TriMesh bad = cube();
  bad.indices[4] = 99;
  EXPECT_FALSE(test::is_watertight(bad));
  EXPECT_EQ(connected_components(bad).count, 0u);
}

TEST(MeshUtils, ComponentsOfTwoSpheres) {
  Field f;
  f.add_point({0, 0, 0}, 1.0f);
  f.add_point({5, 0, 0}, 0.5f);
  const TriMesh m = *polygonize(f, {});
  const MeshComponents comps = connected_components(m);
  EXPECT_EQ(comps.count, 2u);
  EXPECT_EQ(test::component_count(m), 2u);
  EXPECT_EQ(genus(m), 0);
  EXPECT_EQ(euler_characteristic(m), 4);
  // The first component is the one of the first triangle.
  EXPECT_EQ(comps.vertex_component[m.indices[0]], 0u);
  EXPECT_NEAR(mesh_area(m), 4 * 3.14159 * (1.0 + 0.25), 0.05 * 4 * 3.14159 * 1.25);
}

}  // namespace
}  // namespace bs
