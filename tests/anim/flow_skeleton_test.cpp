// The flow's geometry: pieces painted from different views joined into one graph,
// branches, rotation-minimising frames (continuity, planar invariance, the helix's known
// twist, seeding across a junction) and the coordinates of points inside a vessel.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include <glm/geometric.hpp>

#include "anim/branch_graph.hpp"
#include "anim/flow_skeleton.hpp"
#include "anim/rotation_minimising_frames.hpp"
#include "anim/vessel_coordinates.hpp"
#include "flow_test_vessels.hpp"

namespace bs::anim {
namespace {

std::size_t free_ends(const BranchGraph& g) {
  std::size_t n = 0;
  for (const BranchNode& node : g.nodes()) n += node.free_end();
  return n;
}

std::size_t junctions(const BranchGraph& g) {
  std::size_t n = 0;
  for (const BranchNode& node : g.nodes()) n += node.ends.size() >= 3;
  return n;
}

TEST(FlowSkeleton, SanitisingDropsWhatIsInvalidAndSaysSo) {
  FlowSkeleton s;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  s.points = {{0, 0, 0}, {10, 0, 0}, {nan, 0, 0}, {20, 0, 0}, {30, 0, 0}, {30, 0, 0}};
  s.radii = {2, 2, 2, -1, 2, 2};
  s.segments = {{0, 1}, {1, 2}, {1, 3}, {1, 9}, {0, 1}, {1, 1}, {1, 4}, {4, 5}};
  SkeletonReport rep;
  const FlowSkeleton c = sanitised(s, &rep);
  EXPECT_EQ(rep.dropped_points, 2u);  // the NaN one and the negative radius
  // {1,2} {1,3} (invalid points), {1,9} (out of range), the repeated {0,1}, the loop {1,1}.
  EXPECT_EQ(rep.dropped_segments, 5u);
  // {4,5} has coincident ends: merged into one point, not dropped.
  ASSERT_EQ(c.segments.size(), 2u);
  EXPECT_EQ(c.points.size(), 3u);
  // Nothing at all is fine too.
  EXPECT_TRUE(sanitised(FlowSkeleton{}).empty());
  EXPECT_TRUE(join_pieces({}).empty());
  const BranchGraph empty{FlowSkeleton{}};
  EXPECT_TRUE(empty.branches().empty());
}

TEST(FlowSkeleton, TwoViewPiecesJoinIntoOneGraphWithoutTheOverlapStub) {
  const test::TestVessel s = test::s_two_view_vessel();
  SkeletonReport rep;
  const FlowSkeleton joined = join_pieces(s.pieces, &rep);
  EXPECT_EQ(rep.joins, 1u);          // the second overlap end finds the pieces already one
  EXPECT_EQ(rep.pruned_chains, 1u);  // the other piece's end inside the first one's tube
  const BranchGraph g(joined);
  EXPECT_EQ(g.component_count(), 1u);
  EXPECT_EQ(free_ends(g), 2u);
  EXPECT_EQ(junctions(g), 0u);
  ASSERT_EQ(g.branches().size(), 1u);
  // Its ends are the S's far ends: (0, 0, 0) and (50, 40, 40).
  const Branch& b = g.branches()[0];
  const glm::vec3 e0 = g.vertex_point(0, 0), e1 = g.vertex_point(0, std::uint32_t(b.vertices.size() - 1));
  EXPECT_LT(std::min(glm::length(e0), glm::length(e1)), 1e-4f);
  EXPECT_LT(std::min(glm::length(e0 - glm::vec3(50, 40, 40)), glm::length(e1 - glm::vec3(50, 40, 40))), 1e-4f);
  // About the S's length: 50 + 20 pi + 35 + (25 - 15 overlap) ... + 20 pi + 50.
  EXPECT_NEAR(b.length(), 50 + 20 * 3.14159f + 35 + 15 + 20 * 3.14159f + 50, 10.0f);
}

TEST(FlowSkeleton, CollinearOverlappingStrokesMakeOneTube) {
  FlowSkeleton a, b;
  test::add_polyline(a, test::line_points({0, 0, 0}, {50, 0, 0}, 10.0f), 4.0f);
  test::add_polyline(b, test::line_points({44, 0.5f, 0}, {100, 0.5f, 0}, 10.0f), 4.0f);
  const BranchGraph g(join_pieces(std::vector<FlowSkeleton>{a, b}));
  EXPECT_EQ(g.branches().size(), 1u);
  EXPECT_EQ(free_ends(g), 2u);
  EXPECT_NEAR(g.branches()[0].length(), 100.0f, 1.5f);
  // Pieces that do not touch stay apart.
  FlowSkeleton c;
  test::add_polyline(c, test::line_points({0, 30, 0}, {50, 30, 0}, 10.0f), 4.0f);
  EXPECT_EQ(BranchGraph(join_pieces(std::vector<FlowSkeleton>{a, c})).component_count(), 2u);
}

TEST(FlowSkeleton, ASideBranchPaintedSeparatelyJoinsMidSegment) {
  FlowSkeleton trunk, side;
  test::add_polyline(trunk, {{0, 0, 0}, {100, 0, 0}}, 6.0f);
  // Painted from another view, in the plane x = 50, starting inside the trunk.
  test::add_polyline(side, test::line_points({50, 0, 2}, {50, 0, 60}, 10.0f), 3.0f);
  SkeletonReport rep;
  const BranchGraph g(join_pieces(std::vector<FlowSkeleton>{trunk, side}, &rep));
  EXPECT_EQ(rep.joins, 1u);
  EXPECT_EQ(rep.pruned_chains, 0u);
  EXPECT_EQ(g.branches().size(), 3u);
  EXPECT_EQ(junctions(g), 1u);
  EXPECT_EQ(free_ends(g), 3u);
}

TEST(BranchGraph, YHasThreeBranchesMeetingAtOneJunction) {
  const test::TestVessel y = test::y_vessel();
  const BranchGraph g(y.skeleton);
  ASSERT_EQ(g.branches().size(), 3u);
  EXPECT_EQ(junctions(g), 1u);
  EXPECT_EQ(free_ends(g), 3u);
  for (std::uint32_t k = 0; k < g.skeleton().segments.size(); ++k) {
    const auto place = g.place(k);
    ASSERT_LT(place.branch, g.branches().size());
    const Branch& b = g.branches()[place.branch];
    const auto seg = g.skeleton().segments[k];
    const std::uint32_t u = b.vertices[place.index], v = b.vertices[place.index + 1];
    EXPECT_TRUE((u == seg[0] && v == seg[1]) || (u == seg[1] && v == seg[0]));
  }
  for (const Branch& b : g.branches()) {
    EXPECT_EQ(b.arc.front(), 0.0f);
    for (std::size_t i = 1; i < b.arc.size(); ++i) EXPECT_GT(b.arc[i], b.arc[i - 1]);
  }
}

// The largest angle (radians) between consecutive normals along every branch.
float largest_normal_turn(const GraphFrames& f) {
  float worst = 0.0f;
  for (const auto& frames : f.branch)
    for (std::size_t i = 1; i < frames.size(); ++i)
      worst = std::max(worst, std::acos(std::clamp(glm::dot(frames[i - 1].normal, frames[i].normal), -1.0f, 1.0f)));
  return worst;
}

TEST(RotationMinimisingFrames, APlanarBendKeepsTheOutOfPlaneComponentAndNeverFlips) {
  const test::TestVessel u = test::u_vessel();
  const BranchGraph g(u.skeleton);
  ASSERT_EQ(g.branches().size(), 1u);
  const GraphFrames f = graph_frames(g);
  const auto& frames = f.branch[0];
  ASSERT_EQ(frames.size(), g.branches()[0].vertices.size());
  // An RMF of a plane curve turns only about the plane's normal: the normal's component
  // along it is constant (whatever the seed).
  const glm::vec3 z(0, 0, 1);
  for (const Frame& fr : frames) {
    EXPECT_NEAR(glm::dot(fr.normal, z), glm::dot(frames.front().normal, z), 1e-4f);
    EXPECT_NEAR(glm::length(fr.normal), 1.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(fr.normal, fr.tangent), 0.0f, 1e-5f);
  }
  // Continuous: consecutive normals turn no more than the tangent does (the half turn is
  // over 20 arcs of 9 degrees; the chord tangents round the ends of the legs).
  EXPECT_LT(largest_normal_turn(f), 0.2f);
  // Seeded in the plane instead, the normal stays in it and turns with the tangent: round
  // the U it ends reversed.
  std::vector<glm::vec3> pts, tan;
  for (std::uint32_t i = 0; i < g.branches()[0].vertices.size(); ++i) {
    pts.push_back(g.vertex_point(0, i));
    tan.push_back(g.vertex_tangent(0, i));
  }
  const std::vector<Frame> in_plane = double_reflection(pts, tan, {0, 1, 0});
  EXPECT_NEAR(in_plane.back().normal.y, -1.0f, 1e-3f);
  for (const Frame& fr : in_plane) EXPECT_NEAR(fr.normal.z, 0.0f, 1e-4f);
}

TEST(RotationMinimisingFrames, AHelixTwistsByItsTorsionAgainstTheFrenetFrame) {
  // Helix (a cos t, a sin t, c t): an RMF turns against the Frenet frame at the torsion's
  // rate, so over one turn by 2 pi c / sqrt(a^2 + c^2) (Wang et al., Bishop 1975).
  const float a = 10.0f, c = 4.0f;
  const int n = 720;
  std::vector<glm::vec3> pts, tan;
  for (int k = 0; k <= n; ++k) {
    const float t = 6.2831853f * float(k) / float(n);
    pts.push_back({a * std::cos(t), a * std::sin(t), c * t});
    tan.push_back(glm::normalize(glm::vec3(-a * std::sin(t), a * std::cos(t), c)));
  }
  // Start at the Frenet normal (toward the axis).
  const std::vector<Frame> f = double_reflection(pts, tan, {-1, 0, 0});
  // At the end the Frenet normal is (-1, 0, 0) again; the RMF has turned about the tangent.
  const Frame& last = f.back();
  const glm::vec3 frenet(-1, 0, 0);
  const glm::vec3 frenet_b = glm::cross(last.tangent, frenet);
  const float angle = std::atan2(glm::dot(last.normal, frenet_b), glm::dot(last.normal, frenet));
  const double expected = 2.0 * 3.14159265358979 * c / std::sqrt(a * a + c * c);
  // Wrapped to (-pi, pi]; the RMF turns the other way to the Frenet frame.
  double want = -expected;
  while (want <= -3.14159265358979) want += 2 * 3.14159265358979;
  EXPECT_NEAR(angle, want, 2e-3);
  EXPECT_GT(std::abs(angle), 1.0f);  // a real twist, not a frame that never turned
}

TEST(RotationMinimisingFrames, ChildrenAreSeededFromTheirParentAtTheJunction) {
  const test::TestVessel y = test::y_vessel();
  const BranchGraph g(y.skeleton);
  const GraphFrames f = graph_frames(g);
  std::size_t children = 0;
  for (std::uint32_t b = 0; b < g.branches().size(); ++b) {
    if (f.parent[b] == kNoIndex) continue;
    ++children;
    const std::uint32_t p = f.parent[b];
    const Branch& pb = g.branches()[p];
    const Branch& cb = g.branches()[b];
    // The node they share.
    const std::uint32_t node = cb.start_node == pb.start_node || cb.start_node == pb.end_node ? cb.start_node : cb.end_node;
    const bool p_start = pb.start_node == node, c_start = cb.start_node == node;
    const Frame& pf = p_start ? f.branch[p].front() : f.branch[p].back();
    const Frame& cf = c_start ? f.branch[b].front() : f.branch[b].back();
    const glm::vec3 through = p_start ? -pf.tangent : pf.tangent;
    const glm::vec3 out = c_start ? cf.tangent : -cf.tangent;
    const glm::vec3 expected = rotate_between(through, out, pf.normal);
    EXPECT_GT(glm::dot(expected, cf.normal), 0.99999f) << "branch " << b;
  }
  EXPECT_EQ(children, 2u);
  EXPECT_LT(largest_normal_turn(f), 0.05f);  // straight branches: frames barely turn
}

TEST(RotationMinimisingFrames, ContinuousThroughBothViewsOfTheS) {
  const test::TestVessel s = test::s_two_view_vessel();
  const BranchGraph g(s.skeleton);
  const GraphFrames f = graph_frames(g);
  // Two half turns in perpendicular planes and the join between them: no flip anywhere.
  EXPECT_LT(largest_normal_turn(f), 0.3f);
}

TEST(VesselCoordinates, AStraightTubeIsParametrisedByItsAxis) {
  const test::TestVessel t = test::straight_vessel();
  const VesselCoordinates vc(t.skeleton, &t.field, 1.0f);
  for (float x : {10.0f, 33.0f, 60.0f, 97.0f})
    for (float d : {0.0f, 1.0f, 2.5f, 4.0f, 4.9f}) {
      const glm::vec3 p(x, d * 0.6f, d * 0.8f);
      const VesselPoint at = vc.locate(p);
      ASSERT_TRUE(at.valid);
      EXPECT_NEAR(at.s, x, 1e-3f);  // the branch starts at its lower-index end, x = 0
      EXPECT_NEAR(std::abs(at.frame.tangent.x), 1.0f, 1e-5f);
      EXPECT_NEAR(at.distance, d, 1e-4f);
      EXPECT_NEAR(at.radius, 5.0f, 1e-5f);
      // The field's relative depth is distance / radius in a tube.
      EXPECT_NEAR(vc.depth(p, at), d / 5.0f, 0.01f) << x << " " << d;
    }
  // Outside the wall the depth is past 1; no skeleton, no point.
  const glm::vec3 out(50, 6, 0);
  EXPECT_GT(vc.depth(out, vc.locate(out)), 1.0f);
  EXPECT_FALSE(VesselCoordinates(FlowSkeleton{}, nullptr, 1.0f).locate({0, 0, 0}).valid);
  EXPECT_FALSE(vc.locate({std::numeric_limits<float>::quiet_NaN(), 0, 0}).valid);
}

}  // namespace
}  // namespace bs::anim
