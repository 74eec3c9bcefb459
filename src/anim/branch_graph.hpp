#pragma once
// A flow skeleton (anim/flow_skeleton.hpp) as branches: maximal chains of points used by two
// segments, between nodes (points used by one segment: free ends; or by three or more:
// junctions). A ring with no node is one closed branch. Branches are what the flow is
// oriented along and what frames are carried along (rotation_minimising_frames.hpp).
//
// Order (deterministic): nodes by point index; the branches leaving each node in the order
// of its segments, each walked away from the node (so a branch runs from its lower-index
// node, except when both its ends are at one node); then closed rings, each from its
// lowest point. Every segment belongs to exactly one branch.
//
// Arc length s runs from 0 at a branch's first vertex to length() at its last. The tangent
// at a vertex is the chord through the points one local radius before and after it along
// the branch (clamped to the branch's ends; wrapping round a ring): a polyline's own
// vertex directions turn by the full angle at each vertex, and a joined piece's short
// lateral link or a raster skeleton's one-cell zigzag would turn the flow sideways; a
// chord over a radius follows the tube instead.
//
// Expects a sanitised skeleton (flow_skeleton.hpp: no invalid entry, no repeated or
// degenerate segment); points used by no segment are ignored.
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "anim/flow_skeleton.hpp"

namespace bs::anim {

inline constexpr std::uint32_t kNoIndex = std::numeric_limits<std::uint32_t>::max();

struct Branch {
  std::vector<std::uint32_t> vertices;  // skeleton points in order (a ring repeats its first at the end)
  std::vector<float> arc;               // arc length at each vertex; arc[0] = 0
  std::uint32_t start_node = kNoIndex;  // the nodes at its ends (kNoIndex on a ring)
  std::uint32_t end_node = kNoIndex;
  bool closed = false;                  // a ring with no node
  std::uint32_t component = 0;
  float length() const { return arc.empty() ? 0.0f : arc.back(); }
};

struct BranchEnd {
  std::uint32_t branch = kNoIndex;
  bool at_start = true;  // the branch's first vertex (else its last) is at the node
};

struct BranchNode {
  std::uint32_t vertex = 0;
  std::vector<BranchEnd> ends;  // one per segment at the node; a loop's branch appears twice
  bool free_end() const { return ends.size() == 1; }
};

class BranchGraph {
public:
  BranchGraph() = default;
  explicit BranchGraph(FlowSkeleton skeleton);

  const FlowSkeleton& skeleton() const { return m_skeleton; }
  const std::vector<Branch>& branches() const { return m_branches; }
  const std::vector<BranchNode>& nodes() const { return m_nodes; }
  std::size_t component_count() const { return m_components; }

  // Where segment k is: its branch and the index i such that it joins vertices[i] and
  // vertices[i + 1] of that branch.
  struct SegmentPlace {
    std::uint32_t branch = kNoIndex;
    std::uint32_t index = 0;
  };
  SegmentPlace place(std::uint32_t segment) const { return m_places[segment]; }

  // The axis point and the radius at arc length s along branch b (clamped to [0, length]
  // on an open branch, wrapped on a ring).
  glm::vec3 point_at(std::uint32_t b, float s) const;
  float radius_at(std::uint32_t b, float s) const;
  glm::vec3 vertex_point(std::uint32_t b, std::uint32_t i) const { return m_skeleton.points[m_branches[b].vertices[i]]; }
  float vertex_radius(std::uint32_t b, std::uint32_t i) const { return m_skeleton.radii[m_branches[b].vertices[i]]; }
  // Unit tangent at vertex i of branch b (chord over one radius, in branch order).
  glm::vec3 vertex_tangent(std::uint32_t b, std::uint32_t i) const { return m_tangents[b][i]; }

  // The unit direction from the node into branch end `e`, and the branch's typical radius
  // near it (at one node radius from the node, where a junction's own bulge has ended).
  glm::vec3 outward(const BranchEnd& e) const;
  float end_radius(const BranchEnd& e) const;

  // The segment of branch b holding arc length s (clamped, or wrapped on a ring): its index
  // i (vertices i, i + 1) and the parameter t in [0, 1] on it.
  std::pair<std::uint32_t, float> arc_place(std::uint32_t b, float s) const;

private:

  FlowSkeleton m_skeleton;
  std::vector<Branch> m_branches;
  std::vector<BranchNode> m_nodes;
  std::vector<SegmentPlace> m_places;
  std::vector<std::vector<glm::vec3>> m_tangents;
  std::size_t m_components = 0;
};

}  // namespace bs::anim
