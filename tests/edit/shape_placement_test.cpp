#include <cmath>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "edit/shape_placement.hpp"
#include "util/shape_test_helpers.hpp"

namespace bs {
namespace {

constexpr float kAspect = 1.6f;

BrushRegion disc_region(glm::vec2 view_centre, float radius) {
  BrushRegion r;
  r.add_stamp({{view_centre.x * kAspect, view_centre.y}, radius, false});
  return r;
}

BrushRegion band_region(glm::vec2 a, glm::vec2 b, float radius) {
  BrushRegion r;
  const std::vector<glm::vec2> pts{{a.x * kAspect, a.y}, {b.x * kAspect, b.y}};
  r.add_stroke(pts, {}, radius, 0.0f);
  return r;
}

TEST(ShapePlacement, OverEmptySpaceMakesANewShapeOnTheTargetPlane) {
  Camera cam;
  cam.target = {3.0f, -2.0f, 1.0f};
  const BrushRegion region = band_region({0.3f, 0.4f}, {0.7f, 0.6f}, 0.03f);
  Field far_away;
  far_away.add_point({500.0f, 0.0f, 0.0f}, 2.0f);
  const PlacementTarget targets[] = {{7, &far_away}, {8, nullptr}};
  const Placement p = place_region(region, kAspect, cam, targets);
  EXPECT_FALSE(p.extend_shape_id.has_value());
  EXPECT_FLOAT_EQ(p.depth, cam.distance);
  EXPECT_EQ(p.samples, 64u);
  EXPECT_NEAR(glm::distance(p.part.frame.origin, cam.target), 0.0f, 1e-4f);
  EXPECT_NEAR(glm::distance(p.part.frame.x_axis, cam.right()), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::distance(p.part.frame.y_axis, -cam.up()), 0.0f, 1e-6f);
  // Every stamp lands where it was painted, at the plane's scale.
  ASSERT_EQ(p.part.region.stamps().size(), region.stamps().size());
  const float scale = cam.world_per_view_height(cam.distance);
  for (std::size_t i = 0; i < region.stamps().size(); ++i) {
    const BrushStamp& v = region.stamps()[i];
    const BrushStamp& w = p.part.region.stamps()[i];
    const glm::vec3 proj = cam.project(p.part.frame.to_world(w.center));
    EXPECT_NEAR(proj.x, v.center.x / kAspect, 1e-5f);
    EXPECT_NEAR(proj.y, v.center.y, 1e-5f);
    EXPECT_NEAR(proj.z, cam.distance, 1e-3f);
    EXPECT_FLOAT_EQ(w.radius, v.radius * scale);
    // The view -> plane map is a similarity: plane coords = scale * (view - centre).
    EXPECT_NEAR(w.center.x, scale * (v.center.x - 0.5f * kAspect), 1e-3f);
    EXPECT_NEAR(w.center.y, scale * (v.center.y - 0.5f), 1e-3f);
  }
}

// The extension lies in the plane through the shape's middle under the brush (halfway
// between where each ray enters and leaves it), so a tube extended pass by pass stays on
// its axis. (Until the S vessels of tests/derive/fill_branches_test.cpp showed it, the rule
// was the surface's depth: each pass then stepped toward the camera by a radius.)
TEST(ShapePlacement, OverASphereExtendsItThroughItsMiddle) {
  Camera cam;
  const float R = 8.0f;
  Field sphere, other;
  sphere.add_point(cam.target, R);
  other.add_point(cam.target + glm::vec3(0, 0, -30.0f), 20.0f);  // behind: hidden by the sphere
  const PlacementTarget targets[] = {{3, &other}, {5, &sphere}};
  // A small disc at the view centre: every ray enters the sphere near depth 80 - R and
  // leaves it near 80 + R; the plane goes through its centre, not the one behind it.
  const Placement p = place_region(disc_region({0.5f, 0.5f}, 0.02f), kAspect, cam, targets);
  ASSERT_TRUE(p.extend_shape_id.has_value());
  EXPECT_EQ(*p.extend_shape_id, 5u);
  EXPECT_EQ(p.hits, p.samples);
  EXPECT_NEAR(p.depth, cam.distance, 0.01f);
  EXPECT_NEAR(glm::distance(p.part.frame.origin, cam.target), 0.0f, 0.01f);
  // The radius is scaled at the plane's depth.
  EXPECT_NEAR(p.part.region.stamps()[0].radius, 0.02f * cam.world_per_view_height(cam.distance), 1e-4f);
  // A long shape seen end on (a row of spheres of radius 4 along the view axis, its near
  // end at depth 80 - 12 - 4 = 64): the plane lies a local radius behind where the rays
  // enter it, at its near end, not halfway along its length (80).
  Field row;
  for (int k = -3; k <= 3; ++k) row.add_point(cam.target + glm::vec3(0, 0, 4.0f * float(k)), 4.0f);
  const PlacementTarget row_target[] = {{7, &row}};
  const Placement sl = place_region(disc_region({0.5f, 0.5f}, 0.01f), kAspect, cam, row_target);
  ASSERT_TRUE(sl.extend_shape_id.has_value());
  EXPECT_NEAR(sl.depth, 68.0f, 1.5f);

  // A band mostly beside the sphere (less than 25% of samples over it) makes a new shape.
  const float sphere_view = R / cam.world_per_view_height(cam.distance);  // ~0.14 view heights
  const Placement q = place_region(band_region({0.5f, 0.5f}, {0.5f + 4.0f * sphere_view, 0.5f}, 0.02f), kAspect,
                                   cam, targets);
  EXPECT_FALSE(q.extend_shape_id.has_value());
  EXPECT_FLOAT_EQ(q.depth, cam.distance);
  // A band half over it extends it.
  const Placement h = place_region(band_region({0.5f, 0.5f}, {0.5f + 1.0f * sphere_view, 0.5f}, 0.02f), kAspect,
                                   cam, targets);
  ASSERT_TRUE(h.extend_shape_id.has_value());
  EXPECT_EQ(*h.extend_shape_id, 5u);
  EXPECT_NEAR(h.depth, cam.distance, 0.05f * R);
}

TEST(ShapePlacement, MostHitShapeWinsAndTiesGoToTheNearest) {
  Camera cam;
  Field left, right, near_centre, far_centre;
  const float s = cam.world_per_view_height(cam.distance);
  left.add_point({-0.2f * s, 0, 0}, 6.0f);
  right.add_point({0.1f * s, 0, 0}, 6.0f);
  // A band from the left sphere to a little past the right one: both hit, left more.
  const BrushRegion band = band_region({0.5f - 0.2f / kAspect - 0.05f, 0.5f}, {0.5f + 0.1f / kAspect, 0.5f}, 0.01f);
  const PlacementTarget lr[] = {{1, &right}, {2, &left}};
  const Placement p = place_region(band, kAspect, cam, lr);
  ASSERT_TRUE(p.extend_shape_id.has_value());
  EXPECT_EQ(*p.extend_shape_id, 2u);
  // Two coincident spheres: seen equally often at equal depth, the smaller id wins,
  // whatever the order of the targets.
  near_centre.add_point({0, 0, 10.0f}, 4.0f);
  far_centre.add_point({0, 0, 10.0f}, 4.0f);
  const PlacementTarget same[] = {{9, &far_centre}, {4, &near_centre}};
  const Placement t = place_region(disc_region({0.5f, 0.5f}, 0.01f), kAspect, cam, same);
  ASSERT_TRUE(t.extend_shape_id.has_value());
  EXPECT_EQ(*t.extend_shape_id, 4u);
  // A sphere in front of another takes every sample (nearest hit per ray).
  Field front;
  front.add_point({0, 0, 30.0f}, 4.0f);
  const PlacementTarget behind[] = {{1, &far_centre}, {2, &front}};
  const Placement f = place_region(disc_region({0.5f, 0.5f}, 0.01f), kAspect, cam, behind);
  ASSERT_TRUE(f.extend_shape_id.has_value());
  EXPECT_EQ(*f.extend_shape_id, 2u);
  EXPECT_NEAR(f.depth, cam.distance - 30.0f, 0.05f);  // through the front sphere's middle
}

TEST(ShapePlacement, PlaneAxesFollowTheCameraAfterAnOrbit) {
  Camera cam;
  cam.orbit({0.5f, 0.0f});   // yaw 90 degrees: now looking down +X
  cam.orbit({0.0f, 0.15f});  // and a little from above
  const Placement p = place_region(disc_region({0.6f, 0.4f}, 0.02f), kAspect, cam, {});
  EXPECT_FALSE(p.extend_shape_id.has_value());
  EXPECT_NEAR(glm::distance(p.part.frame.x_axis, cam.right()), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::distance(p.part.frame.y_axis, -cam.up()), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::distance(p.part.frame.normal(), -cam.forward()), 0.0f, 1e-5f);
  EXPECT_NEAR(std::abs(cam.right().z), 1.0f, 1e-5f);  // right is along Z after the yaw
  const glm::vec3 proj = cam.project(p.part.frame.to_world(p.part.region.stamps()[0].center));
  EXPECT_NEAR(proj.x, 0.6f, 1e-5f);
  EXPECT_NEAR(proj.y, 0.4f, 1e-5f);
}

TEST(ShapePlacement, DegenerateInputHasADefinedOutcome) {
  Camera cam;
  Field sphere;
  sphere.add_point(cam.target, 5.0f);
  const PlacementTarget targets[] = {{1, &sphere}};
  // Empty region: a new-shape placement with nothing in it, no ray cast.
  const Placement e = place_region(BrushRegion{}, kAspect, cam, targets);
  EXPECT_FALSE(e.extend_shape_id.has_value());
  EXPECT_EQ(e.samples, 0u);
  EXPECT_TRUE(e.part.region.empty());
  // Only erase stamps: no sample either.
  BrushRegion erase_only;
  erase_only.add_stamp({{0.8f, 0.5f}, 0.05f, true});
  const Placement o = place_region(erase_only, kAspect, cam, targets);
  EXPECT_EQ(o.samples, 0u);
  EXPECT_FALSE(o.extend_shape_id.has_value());
  EXPECT_EQ(o.part.region.stamps().size(), 1u);
  // A bad aspect falls back to the camera's own.
  const Placement a = place_region(disc_region({0.5f, 0.5f}, 0.02f), std::nanf(""), cam, targets);
  EXPECT_TRUE(a.extend_shape_id.has_value());
  // Few stamps: as many samples as paint stamps.
  BrushRegion three;
  for (int i = 0; i < 3; ++i) three.add_stamp({{0.8f, 0.5f}, 0.01f, false});
  EXPECT_EQ(place_region(three, kAspect, cam, targets).samples, 3u);
}

}  // namespace
}  // namespace bs
