#pragma once
// The skeleton a flow runs along (anim/vessel_coordinates.hpp, flow_field.hpp): a container's
// axis graph as plain data, world points with radii and segments, so that the animation
// core needs nothing of how the container was made. edit/shape_flow_skeleton.hpp builds
// it from a painted shape's parts; tests build it by hand.
//
// Pieces. A shape painted in several passes, or from several views, has one skeleton per
// part (each in its own plane) and one field that sums them: the field is one tube, the
// skeletons are separate graphs. join_pieces makes them one graph, so that the flow can
// carry on from one part into the next:
//   1. every piece is sanitised (below) and the pieces are concatenated;
//   2. each free end (a point used by exactly one segment), in point order, that lies
//      inside the tube of another connected component - distance to that component's
//      nearest segment below the radius there - is joined to the nearest point of that
//      segment (which is split there, unless the nearest point is within kJoinSnap radii
//      of one of its ends, which is then used). A join merges the two components, and a
//      free end only joins a component it is not connected to yet, so joining never makes
//      a loop (two overlapping pieces overlap at both ends; only the first end joins);
//   3. overlap stubs are pruned: the end of the other piece in such an overlap is now the
//      free end of a short terminal chain that lies inside the first piece's tube. A
//      terminal chain (from a free end along points used by two segments, up to a junction)
//      whose free end lies inside the tube of a segment that is not part of it adds
//      nothing to the container's shape; it would only be a dead end (or a false inlet) for
//      the flow, so it is removed. The same holds for a short spur of a single piece whose
//      end stays within its trunk. A chain that is a whole component is never removed;
//   4. points no segment uses (a painted dot, the inside of pruned chains) are dropped and
//      the rest renumbered in order.
// Deterministic: everything is in point and segment order.
//
// Sanitising: a point with a non-finite coordinate or a radius that is not finite and
// positive, a segment with an index out of range, with both ends the same point, or
// repeating an earlier segment, is dropped (with every segment using the point), and
// counted in the returned report; a radii array shorter than the points drops the points
// that have none.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace bs::anim {

struct FlowSkeleton {
  std::vector<glm::vec3> points;  // world
  std::vector<float> radii;       // one per point: the container's radius there (> 0)
  std::vector<std::array<std::uint32_t, 2>> segments;
  bool empty() const { return segments.empty(); }
};

// A free end within this many radii of a segment's end joins that end instead of splitting
// the segment into a sliver.
inline constexpr float kJoinSnap = 0.25f;

struct SkeletonReport {
  std::size_t dropped_points = 0;
  std::size_t dropped_segments = 0;
  std::size_t joins = 0;          // free ends joined to another piece
  std::size_t pruned_chains = 0;  // overlap stubs removed
};

FlowSkeleton sanitised(const FlowSkeleton& skeleton, SkeletonReport* report = nullptr);

FlowSkeleton join_pieces(std::span<const FlowSkeleton> pieces, SkeletonReport* report = nullptr);

// The nearest point of segment [a, b] (radii ra, rb) to p: parameter t in [0, 1] and the
// distance to it; the radius there is ra + t (rb - ra).
struct SegmentFoot {
  float t = 0.0f;
  float distance = 0.0f;
  float radius = 0.0f;
};
SegmentFoot segment_foot(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b, float ra, float rb);

}  // namespace bs::anim
