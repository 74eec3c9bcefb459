#pragma once
// Rotation-minimising frames along a container's skeleton (Wang, Juttler, Zheng, Liu 2008,
// "Computation of rotation minimizing frames", ACM TOG 27(1): the double reflection
// method). The paper's flow (5.1) is 2.5D: a direction from a scalar product with the view,
// which cannot carry a flow round a vessel that bends back. Frames carried consistently
// along the skeleton give every point of the vessel a local (tangent, normal, binormal)
// that varies smoothly and never flips, in whatever plane each part was painted.
//
// Double reflection, from frame (t_i, r_i) at x_i to x_{i+1} with tangent t_{i+1}:
//   v1 = x_{i+1} - x_i,   r_L = r_i - (2 / v1.v1) (v1.r_i) v1,   t_L = t_i - (2 / v1.v1) (v1.t_i) v1
//   v2 = t_{i+1} - t_L,   r_{i+1} = r_L - (2 / v2.v2) (v2.r_L) v2
// (a reflection in the bisector plane of the chord, then one that takes the reflected
// tangent onto the next; two reflections make a rotation, with fourth-order error in the
// step against the exact RMF). Each normal is re-orthogonalised to its tangent against
// float drift. Tangents are the branch graph's chord tangents (branch_graph.hpp).
//
// Over a graph (graph_frames): per component, the first branch is the root, seeded with
// the normal made from the world axis least aligned with its first tangent (any normal
// would do; this one is deterministic). Branches are then reached breadth-first through
// the nodes; each is seeded from its parent's frame at the node they share: the parent's
// normal turned by the smallest rotation that takes the parent's through-direction (into
// the node) onto the child's direction out of it, and carried along the child from that
// end. So a branch continuing straight on keeps its parent's normal, and a side branch's
// is its parent's turned with it.
//
// Simplified: a cycle in the graph (a ring, or two branches meeting at both ends) is
// closed with a frame mismatch where the breadth-first order reaches a node a second time
// (the holonomy of the loop); nothing here needs frames to agree round a loop.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "anim/branch_graph.hpp"

namespace bs::anim {

struct Frame {
  glm::vec3 tangent{1, 0, 0};
  glm::vec3 normal{0, 1, 0};
  glm::vec3 binormal() const { return glm::cross(tangent, normal); }
};

// Frames at points[0..n) with unit tangents, from `first_normal` (made orthogonal to
// tangents[0]). points and tangents have the same size; empty in, empty out.
std::vector<Frame> double_reflection(std::span<const glm::vec3> points, std::span<const glm::vec3> tangents,
                                     const glm::vec3& first_normal);

// A unit vector orthogonal to unit t: the world axis least aligned with t, made orthogonal.
glm::vec3 any_normal(const glm::vec3& t);

// The smallest rotation taking unit `from` onto unit `to`, applied to v (a half turn about
// an axis orthogonal to both, the first of x, y, z that is not parallel, when they are
// opposite).
glm::vec3 rotate_between(const glm::vec3& from, const glm::vec3& to, const glm::vec3& v);

struct GraphFrames {
  std::vector<std::vector<Frame>> branch;  // per branch, one frame per vertex, tangents in branch order
  std::vector<std::uint32_t> parent;       // the branch each was seeded from (kNoIndex: a root)
  std::vector<std::uint32_t> order;        // branches in the order they were framed
};

GraphFrames graph_frames(const BranchGraph& graph);

}  // namespace bs::anim
