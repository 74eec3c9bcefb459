// The flow's velocity field: the sketched profile across a tube, a direction that follows
// the skeleton round bends and through junctions (where the paper's view-direction rule
// reverses), flux shares at a split, and the wrap's mapping and fade.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "anim/flow_field.hpp"
#include "anim/toroidal_wrap.hpp"
#include "anim/vessel_coordinates.hpp"
#include "flow_test_vessels.hpp"

namespace bs::anim {
namespace {

FlowSketch sketch_of(const test::TestVessel& v, float speed = 10.0f, SpeedProfile profile = {}) {
  FlowSketch s;
  s.point = v.sketch_point;
  s.direction = v.sketch_direction;
  s.max_speed = speed;
  s.profile = profile;
  return s;
}

TEST(SpeedProfile, NormalisedMonotoneAndBadInputIsUniformWithAMessage) {
  const std::vector<float> wobbly{2.0f, 1.8f, 1.9f, 1.0f, 0.5f};
  std::string err;
  const SpeedProfile p = SpeedProfile::from_samples(wobbly, &err);
  EXPECT_TRUE(err.empty());
  EXPECT_FLOAT_EQ(p.at(0.0f), 1.0f);
  EXPECT_FLOAT_EQ(p.at(0.5f), 0.9f);  // the bump to 1.9 is flattened to the 1.8 before it
  EXPECT_FLOAT_EQ(p.at(1.0f), 0.25f);
  EXPECT_FLOAT_EQ(p.at(3.0f), 0.25f);
  for (float d = 0.0f; d < 1.0f; d += 0.01f) EXPECT_LE(p.at(d + 0.01f), p.at(d));
  for (const std::vector<float>& bad :
       {std::vector<float>{}, std::vector<float>{1.0f, NAN}, std::vector<float>{1.0f, -0.5f},
        std::vector<float>{0.0f, 0.0f}}) {
    err.clear();
    const SpeedProfile u = SpeedProfile::from_samples(bad, &err);
    EXPECT_FALSE(err.empty());
    EXPECT_FLOAT_EQ(u.at(0.7f), 1.0f);
  }
  EXPECT_NEAR(SpeedProfile::parabolic(0.2f).at(0.5f), 1.0f - 0.8f * 0.25f, 1e-3f);
}

TEST(FlowField, AcrossAStraightTubeTheSpeedIsTheSketchedProfile) {
  const test::TestVessel t = test::straight_vessel();
  const VesselCoordinates vc(t.skeleton, &t.field, 1.0f);
  const SpeedProfile profile = SpeedProfile::parabolic(0.1f);
  const FlowField flow(vc, sketch_of(t, 12.0f, profile));
  for (float x : {20.0f, 60.0f, 100.0f})
    for (float d = 0.0f; d <= 4.9f; d += 0.7f) {
      const glm::vec3 v = flow.velocity(glm::vec3(x, 0.0f, d));
      EXPECT_NEAR(v.x, 12.0f * profile.at(d / 5.0f), 0.01f * 12.0f) << x << " " << d;
      EXPECT_NEAR(v.y, 0.0f, 1e-4f);
      EXPECT_NEAR(v.z, 0.0f, 1e-4f);
    }
  EXPECT_EQ(flow.velocity(glm::vec3(60, 0, 5.5f)), glm::vec3(0.0f));  // outside
  // Sketched the other way, it flows the other way.
  FlowSketch back = sketch_of(t);
  back.direction = {-1, 0.2f, 0};
  EXPECT_LT(FlowField(vc, back).velocity(glm::vec3(60, 0, 0)).x, -9.9f);
}

// Along the skeleton of a single-branch vessel, the flow's velocity . the direction of
// travel from the inlet, at every vertex.
std::vector<float> along_flow(const FlowField& flow) {
  const BranchGraph& g = flow.vessel().graph();
  std::vector<float> out;
  for (std::uint32_t b = 0; b < g.branches().size(); ++b)
    for (std::uint32_t i = 0; i < g.branches()[b].vertices.size(); ++i) {
      const glm::vec3 p = g.vertex_point(b, i);
      out.push_back(glm::dot(flow.velocity(p), g.vertex_tangent(b, i) * float(flow.direction(b))));
    }
  return out;
}

TEST(FlowField, RoundAUTurnTheFlowKeepsGoingWhereTheViewRuleWouldReverse) {
  const test::TestVessel u = test::u_vessel();
  const VesselCoordinates vc(u.skeleton, &u.field, 1.0f);
  const FlowField flow(vc, sketch_of(u));
  for (float a : along_flow(flow)) EXPECT_NEAR(a, 10.0f, 1e-3f);
  // On the way back (y = 40) it runs along -x, against the sketched +x: the paper's rule,
  // the sign of tangent . sketched direction, would send it back toward the bend.
  EXPECT_LT(flow.velocity(glm::vec3(30, 40, 0)).x, -9.9f);
  EXPECT_GT(flow.velocity(glm::vec3(30, 0, 0)).x, 9.9f);
  // Sketched on the return leg, going -x, the flow is the same.
  FlowSketch s2 = sketch_of(u);
  s2.point = {30, 40, 0};
  s2.direction = {-1, 0, 0};
  const FlowField flow2(vc, s2);
  EXPECT_EQ(flow2.direction(0), flow.direction(0));
}

TEST(FlowField, ThroughBothViewsOfTheSInOneDirection) {
  const test::TestVessel s = test::s_two_view_vessel();
  const VesselCoordinates vc(s.skeleton, &s.field, 1.0f);
  const FlowField flow(vc, sketch_of(s));
  for (float a : along_flow(flow)) EXPECT_GT(a, 9.0f);  // blends at the overlap: depth < 0 there
  // The second view's final leg (z = 40) runs +x, its first (z = 0, y = 40) -x.
  EXPECT_GT(flow.velocity(glm::vec3(30, 40, 40)).x, 9.9f);
  EXPECT_LT(flow.velocity(glm::vec3(8, 40, 0)).x, -9.0f);
}

TEST(FlowField, AtAYTheTrunkSplitsIntoBothChildrenByArea) {
  const test::TestVessel y = test::y_vessel(5.0f, 4.0f);
  const VesselCoordinates vc(y.skeleton, &y.field, 1.0f);
  const BranchGraph& g = vc.graph();
  // Sketched anywhere, any way along the Y's main line, the same tree: in by the trunk,
  // out by both children.
  std::vector<FlowSketch> sketches;
  sketches.push_back(sketch_of(y));
  FlowSketch on_child = sketch_of(y);
  on_child.point = glm::vec3(50, 0, 0) + 30.0f * glm::vec3(0.866f, 0.5f, 0);
  on_child.direction = {0.866f, 0.5f, 0};
  sketches.push_back(on_child);
  for (const FlowSketch& sk : sketches) {
    const FlowField flow(vc, sk);
    ASSERT_EQ(flow.splits().size(), 1u);
    const JunctionSplit& split = flow.splits()[0];
    EXPECT_EQ(split.outflows.size(), 2u);
    const Branch& trunk = g.branches()[split.inflow.branch];
    EXPECT_LT(g.vertex_point(split.inflow.branch, 0).x + g.vertex_point(split.inflow.branch,
              std::uint32_t(trunk.vertices.size() - 1)).x, 60.0f);  // the trunk is the one along x < 50
    EXPECT_NEAR(split.shares[0], 0.5f, 1e-4f);
    EXPECT_NEAR(split.shares[0] + split.shares[1], 1.0f, 1e-6f);
    // Volume flux is conserved: children run at trunk speed * A_trunk / (A_1 + A_2).
    const float trunk_speed = flow.axis_speed(split.inflow.branch);
    for (const BranchEnd& e : split.outflows) {
      const float rt = g.end_radius(split.inflow), rc = g.end_radius(e);
      EXPECT_NEAR(flow.axis_speed(e.branch), trunk_speed * rt * rt / (2.0f * rc * rc), 1e-3f);
      // And each child's flow leaves the junction.
      const glm::vec3 node = g.vertex_point(e.branch, e.at_start ? 0 : std::uint32_t(g.branches()[e.branch].vertices.size() - 1));
      EXPECT_GT(glm::dot(flow.velocity(node + 15.0f * g.outward(e)), g.outward(e)), 0.9f * flow.axis_speed(e.branch));
    }
    EXPECT_NEAR(flow.axis_speed(flow.sketch_branch()), 10.0f, 1e-5f);
  }
}

TEST(FlowField, ABadSketchWarnsAndStillGivesAField) {
  const test::TestVessel t = test::straight_vessel();
  const VesselCoordinates vc(t.skeleton, &t.field, 1.0f);
  FlowSketch s = sketch_of(t);
  s.direction = {0, 0, 0};
  const FlowField f(vc, s);
  EXPECT_EQ(f.direction(0), 1);
  s.max_speed = NAN;
  EXPECT_EQ(FlowField(vc, s).velocity(glm::vec3(50, 0, 0)), glm::vec3(0.0f));
  const VesselCoordinates none(FlowSkeleton{}, nullptr, 1.0f);
  EXPECT_EQ(FlowField(none, s).velocity(glm::vec3(0.0f)), glm::vec3(0.0f));
  EXPECT_TRUE(ToroidalWrap(FlowField(none, s)).inlets().empty());
}

TEST(ToroidalWrap, PastTheOutletItReentersAtTheInletAcrossTheSameSpot) {
  const test::TestVessel t = test::straight_vessel(120.0f);
  const VesselCoordinates vc(t.skeleton, &t.field, 1.0f);
  const FlowField flow(vc, sketch_of(t));
  const ToroidalWrap wrap(flow);
  ASSERT_EQ(wrap.inlets().size(), 1u);
  ASSERT_EQ(wrap.outlets().size(), 1u);
  EXPECT_NEAR(wrap.inlets()[0].point.x, 0.0f, 1e-5f);
  EXPECT_NEAR(wrap.outlets()[0].point.x, 120.0f, 1e-5f);
  const ElementRef e{1, 0, 0};
  // Not yet at the cut: stays.
  const glm::vec3 before(119.0f, 1.5f, -2.0f);
  EXPECT_FALSE(wrap.wrap(before, vc.locate(before), {10, 0, 0}, 1, e, 0).wrapped);
  // 0.7 past it: 0.7 past the inlet's, same offset, same velocity.
  const glm::vec3 past(120.7f, 1.5f, -2.0f);
  glm::vec3 swim(0.3f, 0.1f, 0.2f);
  const WrapResult w = wrap.wrap(past, vc.locate(past), {10, 1, 0}, 1, e, 0, &swim);
  ASSERT_TRUE(w.wrapped);
  EXPECT_NEAR(w.position.x, 0.7f, 1e-4f);
  EXPECT_NEAR(w.position.y, 1.5f, 1e-4f);
  EXPECT_NEAR(w.position.z, -2.0f, 1e-4f);
  EXPECT_NEAR(glm::length(w.velocity - glm::vec3(10, 1, 0)), 0.0f, 1e-4f);
  EXPECT_NEAR(glm::length(swim - glm::vec3(0.3f, 0.1f, 0.2f)), 0.0f, 1e-5f);
  // Fade: 0 at both cuts, 1 two radii away, continuous across the seam.
  const float r = 1.0f;
  EXPECT_NEAR(wrap.opacity(glm::vec3(120, 0, 0), vc.locate(glm::vec3(120, 0, 0)), r), 0.0f, 1e-5f);
  EXPECT_NEAR(wrap.opacity(glm::vec3(119, 0, 0), vc.locate(glm::vec3(119, 0, 0)), r), 0.5f, 1e-4f);
  EXPECT_NEAR(wrap.opacity(glm::vec3(1, 0, 0), vc.locate(glm::vec3(1, 0, 0)), r), 0.5f, 1e-4f);
  EXPECT_NEAR(wrap.opacity(glm::vec3(60, 0, 0), vc.locate(glm::vec3(60, 0, 0)), r), 1.0f, 1e-6f);
}

TEST(ToroidalWrap, RoundTheUTheRelativePositionAcrossTheSectionIsKept) {
  const test::TestVessel u = test::u_vessel();
  const VesselCoordinates vc(u.skeleton, &u.field, 1.0f);
  const FlowField flow(vc, sketch_of(u));
  const ToroidalWrap wrap(flow);
  ASSERT_EQ(wrap.outlets().size(), 1u);
  // The outlet is the return leg's end, (0, 40, 0); the inlet (0, 0, 0).
  EXPECT_NEAR(glm::length(wrap.outlets()[0].point - glm::vec3(0, 40, 0)), 0.0f, 1e-4f);
  const glm::vec3 past(-0.2f, 40.0f + 2.0f, 1.0f);
  const VesselPoint at = vc.locate(past);
  const WrapResult w = wrap.wrap(past, at, {-8, 0, 0}, 1, ElementRef{}, 0);
  ASSERT_TRUE(w.wrapped);
  // In the flow frames: the distance from the axis is kept, and the coordinate along the
  // plane's normal (the frames' out-of-plane part is the same at both ends of a plane U).
  const VesselPoint in = vc.locate(w.position);
  EXPECT_NEAR(in.distance, std::sqrt(5.0f), 1e-3f);  // the lateral (0, 2, 1); the overshoot is along the axis
  EXPECT_NEAR(w.position.z, 1.0f, 1e-3f);
  EXPECT_NEAR(w.position.x, 0.2f, 1e-3f);
  EXPECT_NEAR(w.position.y, -2.0f, 1e-3f);  // on the U's outer side at both ends
  EXPECT_GT(w.velocity.x, 7.99f);  // now going +x, downstream from the inlet
}

}  // namespace
}  // namespace bs::anim
