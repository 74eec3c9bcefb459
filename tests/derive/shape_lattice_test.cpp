// The lattice a shape is meshed with (derive/shape_geometry.hpp, shape_cell_size and
// painting_pixel_size; derive/geometry_service.hpp, set_view): what is seen of it stays
// within ~1 px of the exact iso-surface, at the view it was painted in and when the
// camera comes close, within the triangle budget, without re-meshing on every orbit.
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "derive/geometry_service.hpp"
#include "core/job_pool.hpp"
#include "edit/region_brush.hpp"
#include "util/mesh_checks.hpp"
#include "util/shape_test_helpers.hpp"
#include "util/silhouette.hpp"

namespace bs {
namespace {

constexpr glm::ivec2 kView{1280, 800};

// Painted in `cam` through the brush and placement, as the editor does.
Shape paint(const std::vector<std::vector<glm::vec2>>& strokes, const Camera& cam, float pressure = 1.0f) {
  test::Painter painter(cam.aspect);
  for (const auto& s : strokes) painter.stroke(s, pressure);
  auto region = painter.commit();
  EXPECT_TRUE(region.has_value());
  std::vector<Shape> shapes;
  return test::apply_placement(shapes, place_region(region->region, region->aspect, cam, {}));
}

// A plate over half the view: rows of strokes filling 0.5 x 0.4 of it.
Shape plate(const Camera& cam, float x0 = 0.25f, float x1 = 0.75f, float y0 = 0.3f, float y1 = 0.7f) {
  std::vector<std::vector<glm::vec2>> rows;
  for (float y = y0; y <= y1 + 1e-4f; y += 0.03f) rows.push_back(test::polyline({{x0, y}, {x1, y}}, cam.aspect));
  return paint(rows, cam);
}

test::SilhouetteDeviation silhouette(const Field& f, const TriMesh& m, const Camera& cam, float cell) {
  return test::SilhouetteProbe(f, m, cam, kView, 0.5 * cell).measure(8);
}

TEST(ShapeLattice, BrushRadiusIsTheOnePaintingPixelSizeAssumes) {
  EXPECT_EQ(kBrushRadiusViewHeights, RegionBrush::kDefaultBaseRadius);
}

TEST(ShapeLattice, PaintingViewIsRecoveredFromTheStampsOrTheRecordedScale) {
  Camera cam;
  cam.distance = 130.0f;  // not the default view
  const float view_height = cam.world_per_view_height(cam.distance);
  Shape s = paint({test::polyline({{0.2f, 0.5f}, {0.8f, 0.5f}}, cam.aspect)}, cam);
  // Placement records the painting view's scale.
  EXPECT_FLOAT_EQ(s.parts[0].view_height, view_height);
  EXPECT_FLOAT_EQ(painting_pixel_size(s), view_height / kReferenceViewHeightPx);
  // Not recorded (an older scene file), at full pressure: the stamps give it (to float rounding).
  s.parts[0].view_height = 0.0f;
  EXPECT_NEAR(painting_pixel_size(s), view_height / kReferenceViewHeightPx, 1e-4f * view_height);
  // A recorded scale wins; the smallest part's pixel sets the shape's.
  s.parts[0].view_height = 2.0f * view_height;
  EXPECT_FLOAT_EQ(painting_pixel_size(s), 2.0f * view_height / kReferenceViewHeightPx);
  ShapePart close = s.parts[0];
  close.view_height = 0.5f * view_height;
  s.parts.push_back(close);
  EXPECT_FLOAT_EQ(painting_pixel_size(s), 0.5f * view_height / kReferenceViewHeightPx);
  // A light touch paints smaller stamps: without the recorded scale the estimate is
  // smaller, never larger.
  Shape light = paint({test::polyline({{0.2f, 0.5f}, {0.8f, 0.5f}}, cam.aspect)}, cam, 0.3f);
  EXPECT_FLOAT_EQ(painting_pixel_size(light), view_height / kReferenceViewHeightPx);
  light.parts[0].view_height = 0.0f;
  EXPECT_LT(painting_pixel_size(light), view_height / kReferenceViewHeightPx);
  EXPECT_EQ(painting_pixel_size(Shape{}), 0.0f);
}

TEST(ShapeLattice, SilhouetteWithinAPixelFromThePaintingView) {
  // Broad and thin shapes, painted in two different views; each seen from its own.
  Camera near_cam;
  near_cam.distance = 45.0f;
  near_cam.yaw = 0.6f;
  struct Case {
    const char* name;
    Camera cam;
    Shape shape;
  };
  std::vector<Case> cases;
  const Camera def;
  cases.push_back({"plate over half the view", def, plate(def)});
  cases.push_back({"plate over the whole view", def, plate(def, 0.1f, 0.9f, 0.1f, 0.9f)});
  cases.push_back({"plate, closer view", near_cam, plate(near_cam, 0.3f, 0.8f, 0.35f, 0.75f)});
  {
    std::vector<std::vector<glm::vec2>> rows;
    for (float y = 0.46f; y <= 0.5401f; y += 0.02f) rows.push_back(test::polyline({{0.2f, y}, {0.8f, y}}, def.aspect));
    cases.push_back({"band", def, paint(rows, def)});
  }
  cases.push_back({"stroke", def, paint({test::polyline({{0.2f, 0.4f}, {0.5f, 0.6f}, {0.8f, 0.45f}}, def.aspect)}, def)});
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    ShapeField sf;
    const TriMesh m = test::mesh_shape(c.shape, 0.0f, &sf);
    ASSERT_TRUE(test::closed_manifold(m));
    const float cell = shape_cell_size(sf.field, painting_pixel_size(c.shape));
    const auto d = silhouette(sf.field, m, c.cam, cell);
    EXPECT_GT(d.samples, 60u);
    EXPECT_LE(d.max_px, 1.0);
    EXPECT_LE(d.mean_px, 0.4);
  }
  // What the radius bound alone made of the plate: facets several pixels deep.
  ShapeField sf;
  const Shape& p = cases[0].shape;
  const float coarse = shape_cell_size(build_shape_field(p, JobControl{})->field);
  const TriMesh m = test::mesh_shape(p, coarse, &sf);
  EXPECT_GT(silhouette(sf.field, m, def, coarse).max_px, 2.0);
  EXPECT_GT(coarse, 2.5f * shape_cell_size(sf.field, painting_pixel_size(p)));
}

// A service with the plate meshed at its painting lattice.
struct Served {
  JobPool pool{2};
  GeometryService geo;
  Shape shape;
  explicit Served(GeometryServiceSettings s = {}) : geo(pool, s), shape(plate(Camera{})) {
    geo.sync({shape});
    geo.wait_idle();
    geo.collect();
  }
  void view(const Camera& cam) {
    geo.set_view(cam, float(kView.y));
    geo.wait_idle();
    geo.collect();
  }
  const TriMesh& mesh() const { return *geo.mesh(shape.id); }
};

TEST(ShapeLattice, CloserCameraRefinesAndOrbitingDoesNot) {
  Served s;
  const std::uint32_t id = s.shape.id;
  const float base = s.geo.cell_size(id);
  const std::size_t base_tris = s.mesh().triangle_count();
  Camera cam;
  s.view(cam);  // the painting view: nothing to do
  EXPECT_EQ(s.geo.view_level(id), 0);
  EXPECT_EQ(s.geo.cell_size(id), base);
  const std::uint64_t jobs = s.geo.jobs_meshed();

  // Four times closer: pixels a quarter of the size, cells about half.
  cam.distance /= 4.0f;
  s.view(cam);
  EXPECT_GE(s.geo.view_level(id), 2);  // cells ~ sqrt(pixel): half the size, two sqrt(2) levels
  EXPECT_LT(s.geo.cell_size(id), 0.55f * base);
  EXPECT_GT(s.mesh().triangle_count(), 3 * base_tris);
  EXPECT_TRUE(test::closed_manifold(s.mesh()));
  EXPECT_LE(silhouette(*s.geo.field(id), s.mesh(), cam, s.geo.cell_size(id)).max_px, 1.0);
  const std::uint64_t after_zoom = s.geo.jobs_meshed();
  EXPECT_GT(after_zoom, jobs);

  // Orbiting and small zooms at that distance re-mesh nothing.
  const int level = s.geo.view_level(id);
  for (int i = 0; i < 12; ++i) {
    cam.orbit({0.01f, 0.004f});
    cam.zoom(i % 2 ? 1.05f : 1.0f / 1.05f);
    s.view(cam);
  }
  EXPECT_EQ(s.geo.view_level(id), level);
  EXPECT_EQ(s.geo.jobs_meshed(), after_zoom);

  // Back at the painting distance: coarser again, one level of slack kept.
  cam = Camera{};
  s.view(cam);
  EXPECT_LE(s.geo.view_level(id), 1);
  EXPECT_GE(s.geo.cell_size(id), 0.7f * base);
  // Looking away: no shape in view, nothing changes.
  cam.yaw = 3.14159f;
  const std::uint64_t before = s.geo.jobs_meshed();
  s.view(cam);
  EXPECT_EQ(s.geo.jobs_meshed(), before);
}

TEST(ShapeLattice, CloseUpsStayWithinTheTriangleBudgetAndAreDeterministic) {
  GeometryServiceSettings settings;
  settings.max_view_triangles = 20000;
  Served a(settings), b(settings);
  Camera cam;
  cam.distance = Camera::kMinDistance;  // as close as the camera gets
  a.view(cam);
  b.view(cam);
  EXPECT_GT(a.geo.view_level(a.shape.id), 0);
  EXPECT_LE(a.mesh().triangle_count(), std::size_t(1.3 * 20000));
  EXPECT_TRUE(a.mesh().positions == b.mesh().positions);
  EXPECT_TRUE(a.mesh().indices == b.mesh().indices);
  EXPECT_TRUE(test::closed_manifold(a.mesh()));
}

}  // namespace
}  // namespace bs
