// A painted vessel's flow skeleton: the parts a person painted from two views (a band in
// the front view, a band in a side view continuing it) become one graph the flow runs
// through, end to end, along each part's own direction.
#include <gtest/gtest.h>

#include <vector>

#include <glm/geometric.hpp>

#include "anim/branch_graph.hpp"
#include "anim/flow_field.hpp"
#include "anim/vessel_coordinates.hpp"
#include "derive/shape_geometry.hpp"
#include "edit/shape_flow_skeleton.hpp"

namespace bs {
namespace {

ShapePart band(const PlaneFrame& frame, glm::vec2 a, glm::vec2 b, float radius) {
  ShapePart part;
  part.frame = frame;
  const std::vector<glm::vec2> pts{a, b};
  part.region.add_stroke(pts, {}, radius, 0.0f);
  return part;
}

TEST(ShapeFlowSkeleton, ABandPaintedFromTwoViewsIsOneFlowPath) {
  Shape shape;
  shape.id = 1;
  shape.category = ShapeCategory::vessel;
  // Front view (plane z = 0): along world +x from 0 to 60.
  PlaneFrame front;
  shape.parts.push_back(band(front, {0, 0}, {60, 0}, 6.0f));
  // Side view (plane x = 55, facing +x): from the first band's end along world -z.
  PlaneFrame side;
  side.origin = {55, 0, 0};
  side.x_axis = {0, 0, -1};
  side.y_axis = {0, -1, 0};
  shape.parts.push_back(band(side, {0, 0}, {50, 0}, 6.0f));
  const auto field = build_shape_field(shape, JobControl{});
  ASSERT_TRUE(field.has_value());

  anim::SkeletonReport report;
  const anim::FlowSkeleton skeleton = shape_flow_skeleton(*field, &report);
  EXPECT_EQ(report.joins, 1u);
  const anim::BranchGraph graph(skeleton);
  EXPECT_EQ(graph.component_count(), 1u);
  std::size_t free_ends = 0;
  for (const anim::BranchNode& n : graph.nodes()) free_ends += n.free_end();
  EXPECT_EQ(free_ends, 2u);

  // Sketched along the front band, the flow goes on into the side band, along -z.
  const auto vessel = anim::VesselCoordinates(skeleton, &field->field, 1.0f);
  anim::FlowSketch sketch;
  sketch.point = {20, 0, 0};
  sketch.direction = {1, 0, 0};
  sketch.max_speed = 5.0f;
  const anim::FlowField flow(vessel, sketch);
  EXPECT_GT(flow.velocity(glm::vec3(30, 0, 0)).x, 4.5f);
  EXPECT_LT(flow.velocity(glm::vec3(55, 0, -30)).z, -4.5f);

  // No parts, no skeleton; an empty part adds nothing.
  EXPECT_TRUE(shape_flow_skeleton(ShapeField{}).empty());
}

}  // namespace
}  // namespace bs
