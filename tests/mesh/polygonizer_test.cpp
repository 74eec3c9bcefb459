#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "core/job_pool.hpp"
#include "core/rng.hpp"
#include "implicit/scalis_kernel.hpp"
#include "mesh/mesh_measure.hpp"
#include "mesh/polygonizer.hpp"
#include "test_shapes.hpp"
#include "util/mesh_checks.hpp"

namespace bs {
namespace {

// `threads` in all: the calling one, helped by a pool of threads - 1 (kept for the run).
JobPool* helpers_for(unsigned threads) {
  static JobPool one(1), three(3);
  return threads >= 4 ? &three : threads >= 2 ? &one : nullptr;
}

TriMesh mesh_of(const Field& f, float cell = 0.0f, unsigned threads = 2) {
  PolygonizeSettings s;
  s.cell_size = cell;
  s.pool = helpers_for(threads);
  auto m = polygonize(f, s);
  EXPECT_TRUE(m.has_value());
  return m ? *m : TriMesh{};
}

void expect_closed(const TriMesh& m) {
  ASSERT_FALSE(m.empty());
  EXPECT_TRUE(test::closed_manifold(m));
  // Field normals vs the faces: the sharpest spot (a 0.2-radius branch tip at h = r/3)
  // reaches 45 degrees; 60 still catches flipped or garbage normals.
  EXPECT_TRUE(test::normals_agree(m, 60.0));
}

TEST(Polygonizer, SphereIsClosedGenusZeroWithRightRadius) {
  for (float r : {0.05f, 1.0f, 20.0f}) {
    Field f;
    const glm::vec3 c = glm::vec3(0.31f, -0.17f, 0.05f) * r;
    f.add_point(c, r);
    const TriMesh m = mesh_of(f);
    expect_closed(m);
    EXPECT_EQ(test::component_count(m), 1u);
    EXPECT_EQ(test::genus(m), 0);
    double mean = 0.0, worst = 0.0;
    for (const glm::vec3& p : m.positions) {
      const double d = glm::length(glm::dvec3(p - c));
      mean += d;
      worst = std::max(worst, std::abs(d / r - 1.0));
    }
    mean /= double(m.positions.size());
    EXPECT_NEAR(mean / r, 1.0, 0.03) << "r=" << r;
    EXPECT_LT(worst, 0.06) << "r=" << r;
    // Normals are radial.
    for (std::size_t v = 0; v < m.positions.size(); ++v)
      EXPECT_GT(glm::dot(m.normals[v], glm::normalize(m.positions[v] - c)), 0.99f);
    EXPECT_NEAR(mesh_signed_volume(m) / (4.18879 * double(r) * r * r), 1.0, 0.06);
  }
}

TEST(Polygonizer, YSkeletonIsOneClosedComponent) {
  test::Skeleton y;
  y.points = {{0, 0, 0}, {2, 0, 0}, {3, 1, 0}, {3, -1, 0.2f}};
  y.radii = {0.5f, 0.4f, 0.3f, 0.25f};
  y.segments = {{0, 1}, {1, 2}, {1, 3}};
  Field f;
  y.add_to(f);
  const TriMesh m = mesh_of(f);
  expect_closed(m);
  EXPECT_EQ(test::component_count(m), 1u);
  EXPECT_EQ(test::genus(m), 0);
}

TEST(Polygonizer, SkeletonsFromTwoViewpointsBlendIntoOne) {
  // One part sketched in the XY plane, another in the YZ plane, crossing it.
  test::Skeleton a, b;
  a.points = {{-2, 0, 0}, {0, 0.5f, 0}, {2, 0, 0}};
  a.radii = {0.4f, 0.5f, 0.4f};
  a.segments = {{0, 1}, {1, 2}};
  b.points = {{0, 0.5f, -2}, {0, 0.5f, 0}, {0, 2, 1}};
  b.radii = {0.3f, 0.4f, 0.3f};
  b.segments = {{0, 1}, {1, 2}};
  Field f;
  a.add_to(f);
  b.add_to(f);
  const TriMesh m = mesh_of(f);
  expect_closed(m);
  EXPECT_EQ(test::component_count(m), 1u);
  EXPECT_EQ(test::genus(m), 0);
}

TEST(Polygonizer, RingHasGenusOne) {
  Field f;
  test::ring(2.0f, 0.4f, 16).add_to(f);
  const TriMesh m = mesh_of(f);
  expect_closed(m);
  EXPECT_EQ(test::component_count(m), 1u);
  EXPECT_EQ(test::genus(m), 1);
}

TEST(Polygonizer, NegativePointPunchesAHoleThroughASlab) {
  // A flat slab: parallel segments close enough to merge into one plate.
  Field f;
  for (int i = 0; i <= 10; ++i) {
    const float y = -2.0f + 0.4f * i;
    f.add_segment({-3, y, 0}, {3, y, 0}, 0.3f, 0.3f);
  }
  const TriMesh plate = mesh_of(f);
  expect_closed(plate);
  EXPECT_EQ(test::component_count(plate), 1u);
  const long g0 = test::genus(plate);
  EXPECT_EQ(g0, 0);
  f.add_point({0, 0, 0}, 0.9f, -4.0f);
  EXPECT_LT(f.value({0, 0, 0}), 1.0f);
  const TriMesh holed = mesh_of(f);
  expect_closed(holed);
  EXPECT_EQ(test::component_count(holed), 1u);
  EXPECT_EQ(test::genus(holed), g0 + 1);
}

TEST(Polygonizer, VesselIsClosedTree) {
  Field f;
  test::vessel(0.5f).add_to(f);
  const TriMesh m = mesh_of(f);
  expect_closed(m);
  EXPECT_EQ(test::component_count(m), 1u);
  EXPECT_EQ(test::genus(m), 0);
}

TEST(Polygonizer, ClipRegionClosesTheCut) {
  Field f;
  f.add_segment({-3, 0, 0}, {3, 0, 0}, 0.5f, 0.5f);
  PolygonizeSettings s;
  s.bounds = AABB{{-1, -2, -2}, {1, 2, 2}};
  const auto m = polygonize(f, s);
  ASSERT_TRUE(m);
  // Normals are not compared with the faces': the cap rim is a crease.
  EXPECT_TRUE(test::closed_manifold(*m));
  const AABB b = mesh_bounds(*m);
  EXPECT_NEAR(b.min.x, -1.0f, 0.01f);
  EXPECT_NEAR(b.max.x, 1.0f, 0.01f);
  // A cylinder of radius ~0.5, length ~2: volume ~1.57.
  EXPECT_NEAR(mesh_signed_volume(*m), 3.14159 * 0.25 * 2.0, 0.08);
}

TEST(Polygonizer, CancelledGivesNullopt) {
  Field f;
  test::vessel(0.5f).add_to(f);
  PolygonizeSettings s;
  s.job = JobControl::make();
  s.job.cancel();
  EXPECT_FALSE(polygonize(f, s).has_value());
  // Cancelled from inside, at the first progress report.
  PolygonizeSettings s2;
  s2.job = JobControl::make();
  s2.job.progress = [flag = s2.job.cancel_flag](float) { flag->store(true); };
  EXPECT_FALSE(polygonize(f, s2).has_value());
}

TEST(Polygonizer, EmptyAndHoleOnlyFieldsGiveEmptyMeshes) {
  Field empty;
  auto m = polygonize(empty, {});
  ASSERT_TRUE(m.has_value());
  EXPECT_TRUE(m->empty());
  Field holes;
  holes.add_point({0, 0, 0}, 1.0f, -1.0f);
  m = polygonize(holes, {});
  ASSERT_TRUE(m.has_value());
  EXPECT_TRUE(m->empty());
  // A hole bigger than the shape swallows it.
  Field gone;
  gone.add_point({0, 0, 0}, 0.5f);
  gone.add_point({0, 0, 0}, 1.0f, -5.0f);
  m = polygonize(gone, {});
  ASSERT_TRUE(m.has_value());
  EXPECT_TRUE(m->empty());
}

TEST(Polygonizer, DeterministicAcrossRunsAndThreadCounts) {
  Field f;
  test::vessel(0.5f).add_to(f);
  const TriMesh a = mesh_of(f, 0.0f, 2), b = mesh_of(f, 0.0f, 4), c = mesh_of(f, 0.0f, 1);
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(a.normals, b.normals);
  EXPECT_EQ(a.indices, b.indices);
  EXPECT_EQ(a.positions, c.positions);
  EXPECT_EQ(a.indices, c.indices);
}

TEST(Polygonizer, IncrementalMatchesFullAndReusesBlocks) {
  Field f;
  test::vessel(0.5f).add_to(f);
  PolygonizeSettings s;
  s.cell_size = default_cell_size(f);
  IncrementalPolygonizer inc(s);
  const auto first = inc.update(f, {});
  ASSERT_TRUE(first);
  const TriMesh full1 = *polygonize(f, s);
  EXPECT_EQ(first->positions, full1.positions);
  EXPECT_EQ(first->indices, full1.indices);
  const std::size_t blocks = inc.cached_blocks();
  EXPECT_EQ(inc.last_meshed_blocks(), blocks);

  // A new part painted from another viewpoint, near the trunk's end.
  const std::size_t before = f.primitives().size();
  f.add_segment({4.5f, 0, -1.0f}, {4.5f, 0, 1.0f}, 0.25f, 0.25f);
  f.add_point({4.5f, 0.0f, 1.0f}, 0.3f, 1.0f);
  std::vector<AABB> dirty;
  for (std::size_t i = before; i < f.primitives().size(); ++i) dirty.push_back(f.primitives()[i].box);
  const auto second = inc.update(f, dirty);
  ASSERT_TRUE(second);
  EXPECT_LT(inc.last_meshed_blocks(), inc.cached_blocks() / 2);
  const TriMesh full2 = *polygonize(f, s);
  EXPECT_EQ(second->positions, full2.positions);
  EXPECT_EQ(second->normals, full2.normals);
  EXPECT_EQ(second->indices, full2.indices);
  expect_closed(*second);
  EXPECT_EQ(test::component_count(*second), 1u);

  // Nothing changed: nothing re-meshed.
  const auto third = inc.update(f, {});
  ASSERT_TRUE(third);
  EXPECT_EQ(inc.last_meshed_blocks(), 0u);
  EXPECT_EQ(third->indices, full2.indices);
}

TEST(Polygonizer, IncrementalRecoversFromCancel) {
  Field f;
  test::vessel(0.5f).add_to(f);
  PolygonizeSettings s;
  s.cell_size = default_cell_size(f);
  s.job = JobControl::make();
  IncrementalPolygonizer inc(s);
  ASSERT_TRUE(inc.update(f, {}));
  const std::size_t before = f.primitives().size();
  f.add_point({0, 0, 0.6f}, 0.4f);
  const std::vector<AABB> dirty{f.primitives()[before].box};
  s.job.cancel();
  EXPECT_FALSE(inc.update(f, dirty).has_value());
  s.job.cancel_flag->store(false);
  const auto again = inc.update(f, dirty);
  ASSERT_TRUE(again);
  PolygonizeSettings full = s;
  full.job = {};
  const TriMesh ref = *polygonize(f, full);
  EXPECT_EQ(again->positions, ref.positions);
  EXPECT_EQ(again->indices, ref.indices);
}

TEST(Polygonizer, CoarseGridStaysManifold) {
  // Cells as big as the radius: poor shape, but still a closed manifold.
  Field f;
  test::vessel(0.5f).add_to(f);
  const TriMesh m = mesh_of(f, 0.35f);
  ASSERT_FALSE(m.empty());
  EXPECT_TRUE(test::closed_manifold(m));
}

// Lattice edges (corner (i, j, k) at (i h, j h, k h)) whose ends lie on either side of the
// iso-value, counted by sampling every corner of the lattice over the field's bounds:
// what any marching-cubes method puts a vertex on, found without the polygonizer's
// octree. A closed marching-cubes surface with one vertex per such edge has
// 2 (edges - Euler characteristic) triangles, whatever its cube table.
std::size_t crossed_edges(const Field& f, double h) {
  const AABB b = f.bounds();
  const glm::ivec3 lo(glm::floor(glm::dvec3(b.min) / h) - 1.0), hi(glm::ceil(glm::dvec3(b.max) / h) + 1.0);
  const glm::ivec3 n = hi - lo + 1;
  std::vector<std::uint8_t> inside(std::size_t(n.x) * n.y * n.z);
  auto at = [&](int x, int y, int z) -> std::uint8_t& { return inside[(std::size_t(z) * n.y + y) * n.x + x]; };
  for (int z = 0; z < n.z; ++z)
    for (int y = 0; y < n.y; ++y)
      for (int x = 0; x < n.x; ++x)
        at(x, y, z) = f.value_d({double(lo.x + x) * h, double(lo.y + y) * h, double(lo.z + z) * h}) > scalis::kIso;
  std::size_t count = 0;
  for (int z = 0; z < n.z; ++z)
    for (int y = 0; y < n.y; ++y)
      for (int x = 0; x < n.x; ++x) {
        if (x + 1 < n.x) count += at(x, y, z) != at(x + 1, y, z);
        if (y + 1 < n.y) count += at(x, y, z) != at(x, y + 1, z);
        if (z + 1 < n.z) count += at(x, y, z) != at(x, y, z + 1);
      }
  return count;
}

// Many small overlapping blobs, some of them holes, at the lattice's scale: faces whose
// inside corners are diagonal (ambiguous) and loops that visit both segments of one, on
// every block face and in every orientation.
Field foam(std::uint64_t seed, int n) {
  Field f;
  Rng rng(seed);
  for (int i = 0; i < n; ++i) {
    const glm::vec3 c(float(rng.uniform(-2, 2)), float(rng.uniform(-2, 2)), float(rng.uniform(-2, 2)));
    const float r = float(rng.uniform(0.12, 0.45));
    if (i % 5 == 4) f.add_point(c, r * 1.3f, -0.6f);
    else if (i % 3 == 0) f.add_segment(c, c + glm::vec3(float(rng.uniform(-1, 1)), float(rng.uniform(-1, 1)), 0.3f), r, 0.7f * r);
    else f.add_point(c, r);
  }
  return f;
}

TEST(Polygonizer, TrianglesAreThoseOfPlainMarchingCubes) {
  struct Case {
    const char* name;
    Field field;
    float cell;
  };
  std::vector<Case> cases;
  {
    Field f;
    f.add_point({0.3f, -0.2f, 0.1f}, 1.0f);
    cases.push_back({"sphere", std::move(f), 0.0f});
  }
  {
    Field f;
    test::vessel(0.5f).add_to(f);
    cases.push_back({"vessel", std::move(f), 0.0f});
  }
  {
    Field f;
    test::ring(2.0f, 0.4f, 16).add_to(f);
    cases.push_back({"ring", std::move(f), 0.0f});
  }
  cases.push_back({"foam", foam(5, 60), 0.11f});
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const float h = c.cell > 0.0f ? c.cell : default_cell_size(c.field);
    const TriMesh m = mesh_of(c.field, h);
    ASSERT_TRUE(test::closed_manifold(m));
    const std::size_t edges = crossed_edges(c.field, h);
    const long chi = test::euler_characteristic(m);
    const double plain = 2.0 * (double(edges) - double(chi));
    // One vertex per crossed edge (plus the rare loop centre), all of them found.
    EXPECT_GE(m.vertex_count(), edges);
    EXPECT_LE(double(m.vertex_count()), 1.02 * double(edges));
    EXPECT_LE(double(m.triangle_count()), 1.1 * plain);
    EXPECT_GE(double(m.triangle_count()), plain);
  }
}

TEST(Polygonizer, AmbiguousFacesStayClosedAndManifold) {
  // Coarse and fine lattices over several foams: each ambiguous face is decided the same
  // way by both cubes that share it, so no hole and no edge used by four triangles. (Not
  // the normals: at a neck between two blobs thinner than a cell, facets can fold across
  // the field's normal, as any marching cubes does there.)
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const Field f = foam(seed, 80);
    for (float h : {0.07f, 0.13f, 0.21f}) {
      SCOPED_TRACE(testing::Message() << "seed " << seed << " h " << h);
      for (unsigned threads : {1u, 2u}) {
        const TriMesh m = mesh_of(f, h, threads);
        ASSERT_FALSE(m.empty());
        EXPECT_TRUE(test::closed_manifold(m));
        EXPECT_GT(test::component_count(m), 3u);
      }
    }
  }
}

}  // namespace
}  // namespace bs
