#pragma once
// Coordinates inside a container (a vessel) for the flow: for a point p, where it is along
// the container's skeleton and how deep across it.
//
//   - nearest segment: the one whose tube p is deepest in, i.e. the smallest
//     distance-to-axis minus radius there (not distance / radius: inside a thick trunk
//     next to the root of a thin branch that leaves it, a ratio would hand trunk points to
//     the thin branch); candidates from a uniform grid over the segments' boxes grown by
//     two radii, all segments where p is outside the grid or its cell is empty;
//   - its branch and the arc length s along it (branch_graph.hpp), the parameter t on the
//     segment (in branch order), the axis point, the radius there;
//   - the local frame: the rotation-minimising frames at the segment's two vertices
//     (rotation_minimising_frames.hpp) blended by t, re-orthonormalised: continuous along a
//     branch, so the flow's direction turns smoothly through a bend;
//   - the relative depth, from the container's field rather than the radius: 0 on the axis,
//     1 on the surface. A SCALIS tube of radius r has the field F(d / r) at distance d from
//     its axis (scalis_kernel.hpp: F(x) = kIso ((R^2 - x^2) / (R^2 - 1))^(7/2), R the support
//     ratio), so depth = F^-1(value * kIso / iso): exactly d / r in a tube, and, where parts
//     blend (junctions, the overlap of two painted pieces, a cap), constant on the field's
//     iso-surfaces - the paper's rule (5.1: speed constant along iso-lines of the field),
//     with the wall at exactly 1 wherever it is. Values above F(0) (a blend's middle) are 0;
//     F^-1 comes from a table of F over [0, kDepthTableEnd] made with +, *, / and sqrt only,
//     inverted by bisection and linear interpolation, so it is the same bit for bit
//     wherever IEEE arithmetic is.
//
// The field is the caller's (it must outlive this object, as SimElement::container does);
// no field (null) gives depth from the distance to the axis over the skeleton radius.
// A const VesselCoordinates is safe to read from several threads at once.
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "anim/branch_graph.hpp"
#include "anim/flow_skeleton.hpp"
#include "anim/rotation_minimising_frames.hpp"
#include "implicit/aabb.hpp"

namespace bs {
class Field;
}

namespace bs::anim {

inline constexpr float kDepthTableEnd = 2.0f;

struct VesselPoint {
  bool valid = false;  // false: the skeleton is empty
  std::uint32_t segment = kNoIndex;
  std::uint32_t branch = kNoIndex;
  std::uint32_t index = 0;  // the segment joins vertices index and index + 1 of the branch
  float t = 0.0f;           // on the segment, in branch order, [0, 1]
  float s = 0.0f;           // arc length along the branch
  glm::vec3 axis{0.0f};     // nearest axis point
  Frame frame;              // tangent in branch order
  float radius = 0.0f;      // skeleton radius at the axis point
  float distance = 0.0f;    // |p - axis|
};

class VesselCoordinates {
public:
  VesselCoordinates() = default;
  // `skeleton` is sanitised first (flow_skeleton.hpp); `field` may be null.
  VesselCoordinates(const FlowSkeleton& skeleton, const Field* field, float iso);

  const BranchGraph& graph() const { return m_graph; }
  const GraphFrames& frames() const { return m_frames; }
  const Field* field() const { return m_field; }
  float iso() const { return m_iso; }
  bool empty() const { return m_graph.branches().empty(); }

  VesselPoint locate(const glm::vec3& p) const;
  // The frame at arc length s along branch b (tangent in branch order).
  Frame frame_at(std::uint32_t b, float s) const;

  // Relative depth for a field value (see above); with no field, distance / radius.
  float depth(float field_value) const;
  float depth(const glm::vec3& p, const VesselPoint& at) const;
  // The inverse: the field value at relative depth x in a tube (F(x) scaled to the iso).
  float value_at_depth(float x) const;

private:
  void build_grid();
  Frame blend(std::uint32_t b, std::uint32_t i, float t) const;

  BranchGraph m_graph;
  GraphFrames m_frames;
  const Field* m_field = nullptr;
  float m_iso = 1.0f;
  std::vector<float> m_depth_value;  // F at uniform depths over [0, kDepthTableEnd], decreasing

  AABB m_grid_box;
  float m_cell = 1.0f;
  int m_dims[3] = {0, 0, 0};
  std::vector<std::uint32_t> m_cell_start;  // CSR over cells
  std::vector<std::uint32_t> m_cell_segments;
};

}  // namespace bs::anim
