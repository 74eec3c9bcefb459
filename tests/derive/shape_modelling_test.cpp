// End to end: pointer events -> RegionBrush -> place_region -> build_shape_field ->
// polygonize, measured on the mesh with checks written independently of the code under
// test (tests/util/mesh_checks.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "util/shape_test_helpers.hpp"
#include "util/mesh_checks.hpp"

namespace bs {
namespace {

constexpr float kAspect = 1.6f;

struct Stats {
  double mean = 0.0, worst = 0.0;  // relative: mean of d / r, max of |d / r - 1|
  std::size_t n = 0;
};

// The plane point under a normalised view position, at depth `depth`.
glm::vec3 under(const Camera& cam, glm::vec2 view, float depth) {
  const Ray r = cam.ray_through(view);
  return r.origin + r.direction * (depth / glm::dot(r.direction, cam.forward()));
}

// One region painted in one go, placed over `shapes`, applied to them; returns the shape.
Shape& paint(std::vector<Shape>& shapes, const Camera& cam, float base_radius,
             const std::vector<std::vector<glm::vec2>>& strokes, Placement* placement_out = nullptr,
             float pressure = 1.0f) {
  test::Painter p(kAspect);
  p.tool.set_base_radius(base_radius);
  for (const auto& s : strokes) p.stroke(s, pressure);
  auto region = p.commit();
  EXPECT_TRUE(region.has_value());
  std::vector<ShapeField> fields;
  fields.reserve(shapes.size());
  std::vector<PlacementTarget> targets;
  for (const Shape& s : shapes) {
    fields.push_back(*build_shape_field(s, JobControl{}));
    targets.push_back({s.id, &fields.back().field});
  }
  const Placement pl = place_region(region ? region->region : BrushRegion{}, kAspect, cam, targets);
  if (placement_out) *placement_out = pl;
  return test::apply_placement(shapes, pl);
}

void expect_closed(const TriMesh& m) {
  ASSERT_FALSE(m.empty());
  EXPECT_TRUE(test::closed_manifold(m));
  EXPECT_TRUE(test::normals_agree(m, 60.0));
}

TEST(ShapeModelling, PaintedDiscGivesASphereOfItsRadius) {
  Camera cam;
  const float s = cam.world_per_view_height(cam.distance);
  for (float r_world : {0.8f, 3.75f, 12.0f}) {
    for (glm::vec2 at : {glm::vec2(0.5f, 0.5f), glm::vec2(0.3f, 0.65f)}) {
      std::vector<Shape> shapes;
      Shape& shape = paint(shapes, cam, r_world / s, {{at}});
      const TriMesh m = test::mesh_shape(shape);
      expect_closed(m);
      EXPECT_EQ(test::component_count(m), 1u);
      EXPECT_EQ(test::genus(m), 0);
      const glm::vec3 c = under(cam, at, cam.distance);
      Stats st;
      for (const glm::vec3& v : m.positions) {
        const double d = glm::length(glm::dvec3(v - c)) / r_world;
        st.mean += d;
        st.worst = std::max(st.worst, std::abs(d - 1.0));
      }
      st.mean /= double(m.positions.size());
      EXPECT_NEAR(st.mean, 1.0, 0.03) << "r=" << r_world;
      EXPECT_LT(st.worst, 0.03) << "r=" << r_world;
      std::printf("disc r=%.2f at (%.2f,%.2f): mean %.4f r, worst %.4f, %zu tris\n", r_world, at.x, at.y, st.mean,
                  st.worst, m.triangle_count());
    }
  }
}

// Distance of v from the line through a with unit direction u.
double axis_distance(glm::vec3 v, glm::vec3 a, glm::vec3 u) {
  const glm::dvec3 d = glm::dvec3(v - a);
  return glm::length(d - glm::dot(d, glm::dvec3(u)) * glm::dvec3(u));
}

TEST(ShapeModelling, LongBandGivesATubeOfItsHalfWidth) {
  Camera cam;
  const float s = cam.world_per_view_height(cam.distance);
  for (float r_view : {0.015f, 0.03f}) {
    for (float angle : {0.0f, 0.5f}) {  // horizontal, and at ~29 degrees (a staircase raster)
      const glm::vec2 c(0.5f, 0.5f);
      const glm::vec2 d(0.3f * std::cos(angle) / kAspect, 0.3f * std::sin(angle));
      std::vector<Shape> shapes;
      Shape& shape = paint(shapes, cam, r_view, {test::polyline({c - d, c + d}, kAspect)});
      const TriMesh m = test::mesh_shape(shape);
      expect_closed(m);
      EXPECT_EQ(test::component_count(m), 1u);
      const glm::vec3 a = under(cam, c - d, cam.distance), b = under(cam, c + d, cam.distance);
      const glm::vec3 u = glm::normalize(b - a);
      const float len = glm::distance(a, b), r = r_view * s;
      Stats st;
      for (const glm::vec3& v : m.positions) {
        const float t = glm::dot(v - a, u);
        if (t < 6.0f * r || t > len - 6.0f * r) continue;  // away from the ends
        const double q = axis_distance(v, a, u) / r;
        st.mean += q;
        st.worst = std::max(st.worst, std::abs(q - 1.0));
        ++st.n;
      }
      ASSERT_GT(st.n, 100u);
      st.mean /= double(st.n);
      EXPECT_NEAR(st.mean, 1.0, 0.03) << "r_view=" << r_view << " angle=" << angle;
      EXPECT_LT(st.worst, 0.03) << "r_view=" << r_view << " angle=" << angle;
      std::printf("band r=%.3f angle %.2f: mean %.4f r, worst %.4f over %zu vertices\n", r, angle, st.mean,
                  st.worst, st.n);
    }
  }
}

TEST(ShapeModelling, ThinBranchKeepsItsRadiusNextToAThickOne) {
  Camera cam;
  const float s = cam.world_per_view_height(cam.distance);
  const float R_view = 0.06f, r_view = 0.015f;  // 4:1
  // Thick trunk across, thin branch up from its middle; one region, two strokes.
  std::vector<Shape> shapes;
  test::Painter p(kAspect);
  p.tool.set_base_radius(R_view);
  p.stroke(test::polyline({{0.2f, 0.6f}, {0.8f, 0.6f}}, kAspect));
  p.tool.set_base_radius(r_view);
  p.stroke(test::polyline({{0.5f, 0.6f}, {0.5f, 0.15f}}, kAspect));
  auto region = p.commit();
  ASSERT_TRUE(region.has_value());
  Shape& shape = test::apply_placement(shapes, place_region(region->region, kAspect, cam, {}));
  const TriMesh m = test::mesh_shape(shape);
  expect_closed(m);
  EXPECT_EQ(test::component_count(m), 1u);
  const glm::vec3 root = under(cam, {0.5f, 0.6f}, cam.distance), tip = under(cam, {0.5f, 0.15f}, cam.distance);
  const glm::vec3 u = glm::normalize(tip - root);
  const float R = R_view * s, r = r_view * s, len = glm::distance(root, tip);
  // The junction itself is a smooth fillet: up to 1.5 R beyond the trunk's surface the
  // trunk's own field (SCALIS support 3 R) adds to the branch's. From there (2.5 R from
  // the trunk's axis) to the end of the trunk's support the branch keeps its radius
  // within 10%; beyond, as a lone tube, within 3%. Profile printed below.
  Stats near, far;
  std::vector<Stats> profile(12);
  for (const glm::vec3& v : m.positions) {
    const float t = glm::dot(v - root, u);
    if (t > len - 4.0f * r) continue;
    const double q0 = axis_distance(v, root, u) / r;
    const int bin = int(t / (0.5f * R));
    if (bin >= 0 && bin < int(profile.size()) && q0 < 3.0) {
      profile[bin].mean += q0;
      profile[bin].worst = std::max(profile[bin].worst, q0);
      ++profile[bin].n;
    }
    if (t < 2.5f * R) continue;
    const double q = axis_distance(v, root, u) / r;
    Stats& st = t < 3.0f * R ? near : far;
    st.mean += q;
    st.worst = std::max(st.worst, std::abs(q - 1.0));
    ++st.n;
  }
  ASSERT_GT(near.n, 50u);
  ASSERT_GT(far.n, 50u);
  near.mean /= double(near.n);
  far.mean /= double(far.n);
  for (std::size_t b = 0; b < profile.size(); ++b)
    if (profile[b].n)
      std::printf("  branch radius at %.1f..%.1f R from the trunk axis: mean %.3f r, max %.3f r\n", 0.5 * double(b),
                  0.5 * double(b + 1), profile[b].mean / double(profile[b].n), profile[b].worst);
  std::printf("thin branch r=%.3f next to R=%.3f: within the trunk's support mean %.4f worst %.4f; beyond mean "
              "%.4f worst %.4f\n",
              r, R, near.mean, near.worst, far.mean, far.worst);
  EXPECT_NEAR(near.mean, 1.0, 0.10);
  EXPECT_LT(near.worst, 0.10);
  EXPECT_NEAR(far.mean, 1.0, 0.03);
  EXPECT_LT(far.worst, 0.05);
}

TEST(ShapeModelling, YRegionGivesOneWatertightManifold) {
  Camera cam;
  std::vector<Shape> shapes;
  const glm::vec2 c(0.5f, 0.55f);
  Shape& shape = paint(shapes, cam, 0.03f,
                       {test::polyline({{0.5f, 0.9f}, c}, kAspect), test::polyline({c, {0.3f, 0.2f}}, kAspect),
                        test::polyline({c, {0.72f, 0.15f}}, kAspect)});
  const TriMesh m = test::mesh_shape(shape);
  expect_closed(m);
  EXPECT_EQ(test::component_count(m), 1u);
  EXPECT_EQ(test::genus(m), 0);
}

TEST(ShapeModelling, AnnulusHasGenusOne) {
  Camera cam;
  std::vector<Shape> shapes;
  Shape& shape = paint(shapes, cam, 0.03f, {test::circle({0.5f, 0.5f}, 0.2f, kAspect)});
  const TriMesh m = test::mesh_shape(shape);
  expect_closed(m);
  EXPECT_EQ(test::component_count(m), 1u);
  EXPECT_EQ(test::genus(m), 1);
}

TEST(ShapeModelling, RegionFromAViewOrbitedBy90DegreesBlendsIntoOneShape) {
  Camera cam;
  std::vector<Shape> shapes;
  Placement first, second;
  paint(shapes, cam, 0.05f, {test::polyline({{0.25f, 0.5f}, {0.75f, 0.5f}}, kAspect)}, &first);
  ASSERT_FALSE(first.extend_shape_id.has_value());
  const TriMesh before = test::mesh_shape(shapes[0]);
  ASSERT_EQ(test::component_count(before), 1u);

  // Yaw by 90 degrees: the band is now seen end-on, its near cap a disc at the centre.
  cam.orbit({0.5f, 0.0f});
  ASSERT_NEAR(std::abs(cam.forward().x), 1.0f, 1e-5f);
  // A stroke from over the band's end down past its silhouette.
  paint(shapes, cam, 0.03f, {test::polyline({{0.5f, 0.5f}, {0.5f, 0.68f}}, kAspect)}, &second);
  ASSERT_EQ(shapes.size(), 1u) << "the second region should extend the first shape";
  ASSERT_TRUE(second.extend_shape_id.has_value());
  EXPECT_EQ(*second.extend_shape_id, shapes[0].id);
  EXPECT_EQ(shapes[0].parts.size(), 2u);
  // Its plane lies at the band's near end (the cap at x = -len/2 - r from the target): a
  // local radius behind where the rays enter the rounded cap (shape_placement.hpp).
  const float s0 = Camera{}.world_per_view_height(Camera{}.distance);
  const float half_len = 0.25f * kAspect * s0, r = 0.05f * s0;
  // The median hit lies part way down the cap, tip at half_len + r (within the caps' 7%):
  // from just before the tip to half a radius behind it, then one radius deeper.
  EXPECT_GT(second.depth, cam.distance - half_len - r - 0.1f * r + 0.9f * r);
  EXPECT_LT(second.depth, cam.distance - half_len - r + 0.5f * r + 1.1f * r);
  EXPECT_NEAR(glm::dot(second.part.frame.normal(), glm::vec3(-1, 0, 0)), 1.0f, 1e-4f);
  const TriMesh m = test::mesh_shape(shapes[0]);
  expect_closed(m);
  EXPECT_EQ(test::component_count(m), 1u);
  EXPECT_EQ(test::genus(m), 0);
  EXPECT_GT(m.triangle_count(), before.triangle_count());

  // The same from the top (pitch near 90 degrees): an L over the band and off it.
  Camera top;
  top.orbit({0.0f, 0.5f});
  std::vector<Shape> shapes2;
  paint(shapes2, Camera{}, 0.05f, {test::polyline({{0.25f, 0.5f}, {0.75f, 0.5f}}, kAspect)});
  Placement l;
  paint(shapes2, top, 0.03f, {test::polyline({{0.5f, 0.5f}, {0.6f, 0.5f}, {0.6f, 0.72f}}, kAspect)}, &l);
  ASSERT_EQ(shapes2.size(), 1u);
  EXPECT_NEAR(l.depth, top.distance, 0.15f * r);  // through the band's middle (its axis)
  const TriMesh m2 = test::mesh_shape(shapes2[0]);
  expect_closed(m2);
  EXPECT_EQ(test::component_count(m2), 1u);
}

TEST(ShapeModelling, DegenerateInputHasADefinedOutcome) {
  Camera cam;
  const float s = cam.world_per_view_height(cam.distance);
  {  // One dot at the lightest pressure: a sphere of the smallest brush radius.
    std::vector<Shape> shapes;
    Shape& shape = paint(shapes, cam, 0.03f, {{{0.5f, 0.5f}}}, nullptr, 0.0f);
    ShapeField sf;
    const TriMesh m = test::mesh_shape(shape, 0.0f, &sf);
    ASSERT_EQ(sf.field.primitives().size(), 1u);
    EXPECT_EQ(sf.field.primitives()[0].kind, Primitive::Kind::point);
    EXPECT_NEAR(sf.field.primitives()[0].ra, 0.03 * RegionBrush::kMinPressureScale * s, 1e-3);
    expect_closed(m);
    EXPECT_EQ(test::component_count(m), 1u);
  }
  {  // A one-pixel sliver (brush half a pixel wide on an 800-pixel-high view): a thin
     // tube of that radius. The mesh lattice is capped at 256 cells along the shape, so
     // at 0.11 world units per cell a 0.036-unit tube is resolved only where it crosses
     // lattice corners: what comes out is a closed manifold, possibly empty or broken into
     // beads (here one piece: the axis happens to lie on a lattice line).
    std::vector<Shape> shapes;
    const float half_px = 0.5f / 800.0f;
    Shape& shape = paint(shapes, cam, half_px, {test::polyline({{0.3f, 0.5f}, {0.7f, 0.5f}}, kAspect)});
    ShapeField sf;
    const TriMesh m = test::mesh_shape(shape, 0.0f, &sf);
    ASSERT_FALSE(sf.field.empty());
    for (const Primitive& p : sf.field.primitives()) EXPECT_NEAR(p.min_radius(), half_px * s, 0.3 * half_px * s);
    if (!m.empty()) {
      EXPECT_TRUE(test::closed_manifold(m));
    }
    std::printf("one-pixel sliver: %zu triangles, %zu components at the shape's own lattice\n", m.triangle_count(),
                test::component_count(m));
    // At its own scale (cells of a third of its radius, clipped to a piece) it is a tube.
    PolygonizeSettings ps;
    ps.cell_size = half_px * s / 3.0f;
    ps.bounds = AABB{glm::vec3(-1.0f), glm::vec3(1.0f)};
    const auto piece = polygonize(sf.field, ps);
    ASSERT_TRUE(piece.has_value());
    ASSERT_FALSE(piece->empty());
    // (Closed along the clip box, where field-gradient normals are not the cut's: no
    // normals check here.)
    EXPECT_TRUE(test::closed_manifold(*piece));
    EXPECT_EQ(test::component_count(*piece), 1u);
  }
  {  // A stroke leaving the screen: painted along the edge, one closed shape.
    std::vector<Shape> shapes;
    Placement pl;
    Shape& shape = paint(shapes, cam, 0.03f, {test::polyline({{0.6f, 0.5f}, {1.5f, 0.5f}, {1.5f, -0.4f}}, kAspect)},
                         &pl);
    for (const BrushStamp& st : pl.part.region.stamps()) {
      const glm::vec3 v = cam.project(pl.part.frame.to_world(st.center));
      EXPECT_LE(v.x, 1.0f + 1e-4f);
      EXPECT_GE(v.y, -1e-4f);
    }
    const TriMesh m = test::mesh_shape(shape);
    expect_closed(m);
    EXPECT_EQ(test::component_count(m), 1u);
  }
  {  // NaN pressure throughout: full pressure, a tube of the base radius.
    std::vector<Shape> shapes;
    Shape& shape = paint(shapes, cam, 0.03f, {test::polyline({{0.3f, 0.5f}, {0.7f, 0.5f}}, kAspect)}, nullptr,
                         std::numeric_limits<float>::quiet_NaN());
    ShapeField sf;
    const TriMesh m = test::mesh_shape(shape, 0.0f, &sf);
    expect_closed(m);
    ASSERT_FALSE(sf.field.empty());
    float max_r = 0.0f;
    for (const Primitive& p : sf.field.primitives()) max_r = std::max(max_r, float(p.max_radius()));
    EXPECT_NEAR(max_r, 0.03f * s, 0.02f * 0.03f * s);
  }
}

TEST(ShapeModelling, StrokeEndsAndShortDabsReachThePaintedTips) {
  // Without the free-end caps a SCALIS segment's surface stops 1.455 r short of the
  // painted tip, and a dab about as long as it is wide gives nothing at all.
  Camera cam;
  const float s = cam.world_per_view_height(cam.distance);
  for (float len_view : {0.02f, 0.05f, 0.4f}) {  // ~0.7 r, 1.7 r and a long band
    const float r_view = 0.03f, r = r_view * s;
    const glm::vec2 a(0.5f - 0.5f * len_view / kAspect, 0.45f), b(0.5f + 0.5f * len_view / kAspect, 0.45f);
    std::vector<Shape> shapes;
    Shape& shape = paint(shapes, cam, r_view, {test::polyline({a, b}, kAspect, 0.002f)});
    const TriMesh m = test::mesh_shape(shape);
    expect_closed(m);
    EXPECT_EQ(test::component_count(m), 1u);
    const glm::vec3 wa = under(cam, a, cam.distance), wb = under(cam, b, cam.distance);
    const glm::vec3 u = glm::normalize(wb - wa);
    const float L = glm::distance(wa, wb);
    float lo = 1e9f, hi = -1e9f, widest = 0.0f;
    for (const glm::vec3& v : m.positions) {
      const float t = glm::dot(v - wa, u);
      lo = std::min(lo, t);
      hi = std::max(hi, t);
      widest = std::max(widest, float(axis_distance(v, wa, u)));
    }
    std::printf("dab/band length %.2f r: ends at %.3f r and %.3f r beyond the painted ends, widest %.3f r\n", L / r,
                -lo / r, (hi - L) / r, widest / r);
    EXPECT_NEAR(-lo, r, 0.1f * r) << "length " << L / r << " r";
    EXPECT_NEAR(hi - L, r, 0.1f * r) << "length " << L / r << " r";
    EXPECT_NEAR(widest, r, 0.07f * r) << "length " << L / r << " r";
  }
}

TEST(ShapeModelling, FieldReusesUnchangedPartsAndMatchesAFreshBuild) {
  Camera cam;
  std::vector<Shape> shapes;
  paint(shapes, cam, 0.04f, {test::polyline({{0.3f, 0.5f}, {0.7f, 0.5f}}, kAspect)});
  const auto one = build_shape_field(shapes[0], JobControl{});
  ASSERT_TRUE(one.has_value());
  // Mostly over the band, then off it: extends it.
  paint(shapes, cam, 0.03f, {test::polyline({{0.45f, 0.5f}, {0.55f, 0.5f}, {0.55f, 0.35f}}, kAspect)});
  ASSERT_EQ(shapes.size(), 1u);
  ASSERT_EQ(shapes[0].parts.size(), 2u);
  const auto reused = build_shape_field(shapes[0], JobControl{}, &*one);
  const auto fresh = build_shape_field(shapes[0], JobControl{});
  ASSERT_TRUE(reused && fresh);
  ASSERT_EQ(reused->field.primitives().size(), fresh->field.primitives().size());
  for (std::size_t i = 0; i < fresh->field.primitives().size(); ++i) {
    EXPECT_EQ(reused->field.primitives()[i].a, fresh->field.primitives()[i].a);
    EXPECT_EQ(reused->field.primitives()[i].ra, fresh->field.primitives()[i].ra);
  }
  // Part bookkeeping: ranges tile the primitive list; bounds hold every support.
  std::uint32_t next = 0;
  for (const PartGeometry& g : fresh->parts) {
    EXPECT_EQ(g.first_primitive, next);
    next += g.primitive_count;
    EXPECT_GT(g.primitive_count, 0u);
    for (std::uint32_t k = 0; k < g.primitive_count; ++k) {
      const AABB& b = fresh->field.primitives()[g.first_primitive + k].box;
      EXPECT_TRUE(g.bounds.contains(b.min) && g.bounds.contains(b.max));
    }
  }
  EXPECT_EQ(next, fresh->field.primitives().size());
  // Cancelled: nullopt.
  JobControl cancelled = JobControl::make();
  cancelled.cancel();
  EXPECT_FALSE(build_shape_field(shapes[0], cancelled).has_value());
}

}  // namespace
}  // namespace bs
