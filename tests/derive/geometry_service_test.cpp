#include <chrono>
#include <cmath>
#include <future>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "core/job_pool.hpp"
#include "mesh/polygonizer.hpp"
#include "derive/geometry_service.hpp"
#include "util/shape_test_helpers.hpp"
#include "util/mesh_checks.hpp"

namespace bs {
namespace {

// A part in the default plane (z = 0): a band from a to b of radius r (world units).
ShapePart band(glm::vec2 a, glm::vec2 b, float r, glm::vec3 origin = glm::vec3(0.0f)) {
  ShapePart p;
  p.frame.origin = origin;
  const std::vector<glm::vec2> pts{a, b};
  p.region.add_stroke(pts, {}, r, 0.0f);
  return p;
}

Shape shape_with(std::uint32_t id, std::vector<ShapePart> parts, std::uint64_t revision = 1) {
  Shape s;
  s.id = id;
  s.parts = std::move(parts);
  s.revision = revision;
  return s;
}

void expect_same_mesh(const TriMesh& a, const TriMesh& b) {
  ASSERT_EQ(a.positions.size(), b.positions.size());
  ASSERT_EQ(a.indices.size(), b.indices.size());
  EXPECT_TRUE(a.positions == b.positions);
  EXPECT_TRUE(a.normals == b.normals);
  EXPECT_TRUE(a.indices == b.indices);
}

TriMesh full_mesh(const Field& f, float cell) {
  PolygonizeSettings ps;
  ps.cell_size = cell;
  return *polygonize(f, ps);
}

TEST(GeometryService, FieldIsSynchronousMeshArrivesAfterWaitAndCollect) {
  JobPool pool(2);
  GeometryService geo(pool);
  const std::vector<Shape> doc{shape_with(4, {band({-10, 0}, {10, 0}, 2.0f)})};
  geo.sync(doc);
  ASSERT_NE(geo.field(4), nullptr);  // at once, for the next placement
  EXPECT_TRUE(geo.field(4)->has_positive());
  EXPECT_EQ(geo.last_rebuilt(), std::vector<std::uint32_t>{4});
  geo.wait_idle();
  EXPECT_FALSE(geo.busy());
  EXPECT_FLOAT_EQ(geo.progress(), 1.0f);
  EXPECT_EQ(geo.mesh(4), nullptr);  // not swapped in before collect()
  EXPECT_TRUE(geo.collect());
  ASSERT_NE(geo.mesh(4), nullptr);
  const TriMesh& m = *geo.mesh(4);
  EXPECT_TRUE(test::closed_manifold(m));
  EXPECT_EQ(test::component_count(m), 1u);
  EXPECT_GT(geo.mesh_revision(4), 0u);
  EXPECT_FALSE(geo.collect());  // nothing new
  // The lattice rule: the band's radius / 2.8 or the painting view's pixel bound, the finer
  // (here the extent bound is looser). Painted as one stroke of its own width, the band's
  // painting view is 2 / 0.03 units high: 0.083 units a pixel at 800 px, the band 24 px in
  // radius, just past where the pixel bound takes over (~21 px).
  EXPECT_EQ(geo.cell_size(4), shape_cell_size(*geo.field(4), painting_pixel_size(doc[0])));
  EXPECT_NEAR(painting_pixel_size(doc[0]), 2.0f / kBrushRadiusViewHeights / kReferenceViewHeightPx, 1e-6f);
  EXPECT_NEAR(geo.cell_size(4), std::sqrt(kSilhouettePx / kFacetDepth * 2.0f * painting_pixel_size(doc[0])), 0.02f);
  EXPECT_LT(geo.cell_size(4), 2.0f / kCellsPerRadius);
  expect_same_mesh(m, full_mesh(*geo.field(4), geo.cell_size(4)));
  EXPECT_EQ(geo.field(99), nullptr);
  EXPECT_EQ(geo.mesh(99), nullptr);
  EXPECT_EQ(geo.mesh_revision(99), 0u);
}

TEST(GeometryService, NewerRevisionCancelsTheStaleJob) {
  JobPool pool(1);
  GeometryService geo(pool);
  // Hold the only worker so both revisions queue up behind it.
  std::promise<void> release;
  std::shared_future<void> gate = release.get_future().share();
  pool.submit([gate] { gate.wait(); });
  Shape s = shape_with(1, {band({-10, 0}, {10, 0}, 2.0f)});
  geo.sync({s});
  s.parts.push_back(band({0, 0}, {0, 12}, 1.0f));
  s.revision = 2;
  geo.sync({s});
  EXPECT_TRUE(geo.busy());
  EXPECT_LT(geo.progress(), 1.0f);
  release.set_value();
  geo.wait_idle();
  EXPECT_EQ(geo.jobs_meshed(), 1u);  // revision 1 never reached the polygonizer
  EXPECT_TRUE(geo.collect());
  ASSERT_NE(geo.mesh(1), nullptr);
  expect_same_mesh(*geo.mesh(1), full_mesh(*geo.field(1), geo.cell_size(1)));
  EXPECT_EQ(geo.field(1)->primitives().size(), geo.shape_field(1)->parts[0].primitive_count +
                                                    geo.shape_field(1)->parts[1].primitive_count);
  const std::uint64_t rev = geo.mesh_revision(1);
  EXPECT_FALSE(geo.collect());
  EXPECT_EQ(geo.mesh_revision(1), rev);
}

TEST(GeometryService, AddedPartReMeshesOnlyItsOwnSupport) {
  JobPool two(2);
  GeometryService geo(two);
  Shape s = shape_with(1, {band({-40, 0}, {40, 0}, 2.0f)});
  geo.sync({s});
  geo.wait_idle();
  geo.collect();
  const float cell = geo.cell_size(1);
  const std::size_t first_blocks = geo.last_meshed_blocks(1);
  ASSERT_GT(first_blocks, 0u);
  // A small bump near one end: its support is a small part of the shape.
  s.parts.push_back(band({35, 0}, {35, 5}, 2.0f));
  s.revision = 2;
  geo.sync({s});
  geo.wait_idle();
  EXPECT_TRUE(geo.collect());
  EXPECT_EQ(geo.cell_size(1), cell);  // same lattice
  EXPECT_GT(geo.last_meshed_blocks(1), 0u);
  EXPECT_LT(geo.last_meshed_blocks(1), first_blocks / 3);
  // And the result is what a full re-mesh gives, bit for bit.
  expect_same_mesh(*geo.mesh(1), full_mesh(*geo.field(1), cell));
  EXPECT_TRUE(test::closed_manifold(*geo.mesh(1)));
  EXPECT_EQ(test::component_count(*geo.mesh(1)), 1u);
  // Undo (the older revision again): the part's old support is re-meshed, result exact.
  s.parts.pop_back();
  s.revision = 1;
  geo.sync({s});
  geo.wait_idle();
  EXPECT_TRUE(geo.collect());
  expect_same_mesh(*geo.mesh(1), full_mesh(*geo.field(1), cell));
}

TEST(GeometryService, ThinnerPartChangesTheLattice) {
  JobPool two(2);
  GeometryService geo(two);
  Shape s = shape_with(1, {band({-10, 0}, {10, 0}, 3.0f)});
  geo.sync({s});
  const float coarse = geo.cell_size(1);
  s.parts.push_back(band({0, 0}, {0, 10}, 0.6f));
  s.revision = 2;
  geo.sync({s});
  geo.wait_idle();
  geo.collect();
  EXPECT_LT(geo.cell_size(1), 0.5f * coarse);
  // The thin part sets both bounds: its radius, and its stamps' painting view.
  EXPECT_EQ(geo.cell_size(1), shape_cell_size(*geo.field(1), painting_pixel_size(s)));
  EXPECT_LE(geo.cell_size(1), 0.6f / kCellsPerRadius + 1e-3f);
  expect_same_mesh(*geo.mesh(1), full_mesh(*geo.field(1), geo.cell_size(1)));
}

TEST(GeometryService, ColourOnlyEditRebuildsNothing) {
  JobPool two(2);
  GeometryService geo(two);
  Shape s = shape_with(1, {band({-10, 0}, {10, 0}, 2.0f)});
  geo.sync({s});
  geo.wait_idle();
  geo.collect();
  const std::uint64_t rev = geo.mesh_revision(1);
  const Field* f = geo.field(1);
  s.color = glm::vec4(0.1f, 0.2f, 0.3f, 1.0f);
  s.category = ShapeCategory::red_cell;
  s.revision = 2;
  geo.sync({s});
  EXPECT_TRUE(geo.last_rebuilt().empty());
  EXPECT_EQ(geo.field(1), f);
  geo.wait_idle();
  EXPECT_FALSE(geo.collect());
  EXPECT_EQ(geo.mesh_revision(1), rev);
  EXPECT_EQ(geo.jobs_meshed(), 1u);
}

TEST(GeometryService, RemovedShapeDropsItsGeometry) {
  JobPool two(2);
  GeometryService geo(two);
  const Shape a = shape_with(1, {band({-10, 0}, {10, 0}, 2.0f)});
  const Shape b = shape_with(2, {band({-10, 20}, {10, 20}, 2.0f)});
  geo.sync({a, b});
  geo.wait_idle();
  geo.collect();
  ASSERT_NE(geo.mesh(1), nullptr);
  ASSERT_NE(geo.mesh(2), nullptr);
  geo.sync({b});
  EXPECT_EQ(geo.field(1), nullptr);
  EXPECT_EQ(geo.mesh(1), nullptr);
  EXPECT_EQ(geo.shape_field(1), nullptr);
  EXPECT_EQ(geo.mesh_revision(1), 0u);
  EXPECT_EQ(geo.ids(), std::vector<std::uint32_t>{2});
  ASSERT_NE(geo.mesh(2), nullptr);
  // Removing a shape whose job is still queued is safe, and its result never lands.
  JobPool pool(1);
  GeometryService g2(pool);
  std::promise<void> release;
  std::shared_future<void> gate = release.get_future().share();
  pool.submit([gate] { gate.wait(); });
  g2.sync({a});
  g2.sync({});
  release.set_value();
  g2.wait_idle();
  EXPECT_FALSE(g2.collect());
  EXPECT_EQ(g2.mesh(1), nullptr);
  EXPECT_TRUE(g2.ids().empty());
  // Destroying a service with a job in flight is safe too.
  {
    GeometryService g3(two);
    g3.sync({a, b});
  }
}

// A multi-part shape edited over several steps, synced and waited for at each: its meshes.
// Shape 1 is long and thin (over 256 blocks: the polygonizer splits it over the pool) and
// gains parts from another viewpoint at each step (build_shape_field skeletonises them on
// the pool); shape 2 is small (meshed on the job's thread alone).
std::vector<TriMesh> edit_session(JobPool& pool, std::vector<std::size_t>* meshed_blocks = nullptr) {
  GeometryService geo(pool);
  std::vector<TriMesh> out;
  // Parts cross each other: shape 1 stays one component.
  std::vector<Shape> doc{shape_with(1, {band({-60, 0}, {60, 0}, 1.0f), band({-60, 3}, {60, -3}, 0.8f)}),
                         shape_with(2, {band({-5, 15}, {5, 18}, 1.5f)})};
  for (int step = 0; step < 4; ++step) {
    ShapePart p = band({0, 0}, {0, 8.0f + float(step)}, 1.2f, glm::vec3(-45.0f + 30.0f * float(step), 0, 0));
    p.frame.x_axis = glm::vec3(0, 0, 1);  // a plane seen from the side
    p.frame.y_axis = glm::vec3(0, -1, 0);
    doc[0].parts.push_back(p);
    if (step == 2) doc[0].parts.push_back(band({-30, 1.5f}, {30, -1.5f}, 0.9f));
    doc[0].revision++;
    geo.sync(doc);
    geo.wait_idle();
    geo.collect();
    out.push_back(*geo.mesh(1));
    out.push_back(*geo.mesh(2));
    if (meshed_blocks) meshed_blocks->push_back(geo.last_meshed_blocks(1));
  }
  return out;
}

TEST(GeometryService, WaitIdleMakesRunsIdentical) {
  JobPool pool(2);
  const auto a = edit_session(pool), b = edit_session(pool);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) expect_same_mesh(a[i], b[i]);
  EXPECT_TRUE(test::closed_manifold(a[a.size() - 2]));
  EXPECT_EQ(test::component_count(a[a.size() - 2]), 1u);
}

TEST(GeometryService, SameMeshesOnPoolsOfOneAndFourThreads) {
  JobPool one(1), four(4);
  std::vector<std::size_t> blocks;
  const auto a = edit_session(one, &blocks), b = edit_session(four);
  // The first mesh of shape 1 is big enough for the polygonizer to use the pool.
  ASSERT_FALSE(blocks.empty());
  EXPECT_GT(blocks.front(), 256u);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    SCOPED_TRACE(i);
    ASSERT_FALSE(a[i].empty());
    expect_same_mesh(a[i], b[i]);
  }
  // And the fields (skeletons of several parts at once): same primitives, bit for bit.
  std::vector<Shape> doc{shape_with(1, {band({-60, 0}, {60, 0}, 1.0f), band({-60, 6}, {60, 9}, 0.8f),
                                        band({-20, -9}, {25, -4}, 1.3f)})};
  GeometryService g1(one), g4(four);
  g1.sync(doc);
  g4.sync(doc);
  const auto& p1 = g1.field(1)->primitives();
  const auto& p4 = g4.field(1)->primitives();
  ASSERT_EQ(p1.size(), p4.size());
  for (std::size_t i = 0; i < p1.size(); ++i) {
    EXPECT_EQ(p1[i].a, p4[i].a);
    EXPECT_EQ(p1[i].u, p4[i].u);
    EXPECT_EQ(p1[i].length, p4[i].length);
    EXPECT_EQ(p1[i].ra, p4[i].ra);
    EXPECT_EQ(p1[i].slope, p4[i].slope);
    EXPECT_EQ(p1[i].weight, p4[i].weight);
  }
}

TEST(GeometryService, EmptyAndDuplicateInputIsHandled) {
  JobPool two(2);
  GeometryService geo(two);
  // A shape with no parts, and one whose only part is fully erased.
  Shape empty = shape_with(1, {});
  ShapePart erased = band({-5, 0}, {5, 0}, 1.0f);
  erased.region.add_stamp({{0, 0}, 50.0f, true});
  Shape gone = shape_with(2, {erased});
  geo.sync({empty, gone, gone});  // a duplicate id is ignored
  geo.wait_idle();
  geo.collect();
  ASSERT_NE(geo.field(1), nullptr);
  EXPECT_TRUE(geo.field(1)->empty());
  ASSERT_NE(geo.mesh(2), nullptr);
  EXPECT_TRUE(geo.mesh(2)->empty());
  EXPECT_EQ(geo.ids(), (std::vector<std::uint32_t>{1, 2}));
}

}  // namespace
}  // namespace bs
