#include <cmath>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "core/job_pool.hpp"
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

}  // namespace
}  // namespace bs
