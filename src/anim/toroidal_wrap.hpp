#pragma once
// The toroidal topology of a flowing container (paper 5.1, Fig. 7): a vessel is a closed
// surface, so its far ends are cut, and what the flow carries out of a downstream end comes
// back in at an upstream end. The number of elements stays constant.
//
// Ends. The free ends of the skeleton graph (nodes with one branch) on branches that carry
// flow: an inlet where the flow leaves the end, an outlet where it arrives (flow_field.hpp;
// with one sketch the network has one inlet and any number of outlets). The cut is at the
// free end's skeleton point: beyond it lies only the end's round cap, and every element
// inside the container can reach the cut's plane (its centre is within the tube's radius
// less its own there), so none gets stuck short of it.
//
// Wrap. An element whose centre passes an outlet's cut - its flow distance to the cut,
// along the branch or past the end point along the end's tangent, is <= 0 - re-enters at
// an inlet: the overshoot past the cut becomes its distance past the inlet's cut, its
// offset from the axis keeps its coordinates in the flow frames (normal, binormal) scaled
// by the ratio of the two radii ("the same relative position across the section"), and
// its velocity keeps its components in the flow frames. With several inlets (not from one
// sketch, but possible when the orientation meets a cycle) one is picked from a hash of
// (seed, element, step) weighted by the inlets' areas.
//
// No pop. Opacity ramps from 1 to 0 over the last `fade` before an outlet's cut and from 0
// to 1 over the first `fade` after an inlet's cut (fade = kFadeRadii element radii), so an
// element vanishes before it jumps and appears after. Simplified: the ramp is measured
// along the end's own branch only, so an end branch shorter than the ramp starts its
// element's fade part-way (a small step in opacity where it enters that branch).
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "anim/flow_field.hpp"
#include "model/story.hpp"

namespace bs::anim {

inline constexpr float kFadeRadii = 2.0f;

struct WrapEnd {
  std::uint32_t node = kNoIndex;
  BranchEnd end;             // the branch and which of its ends is the free end
  glm::vec3 point{0.0f};     // the cut's centre (the free end's skeleton point)
  float radius = 0.0f;       // the container's radius there
  float share = 0.0f;        // inlets: area share among the inlets
};

struct WrapResult {
  bool wrapped = false;
  glm::vec3 position{0.0f};
  glm::vec3 velocity{0.0f};
  std::uint32_t inlet = kNoIndex;  // index into inlets()
};

class ToroidalWrap {
public:
  ToroidalWrap() = default;
  // `flow` (and its vessel) must outlive this object.
  explicit ToroidalWrap(const FlowField& flow);

  const std::vector<WrapEnd>& inlets() const { return m_inlets; }
  const std::vector<WrapEnd>& outlets() const { return m_outlets; }

  // The element at `p` (located at `at`) with velocity v: where it is after the wrap, if
  // it has passed an outlet's cut. `vectors` (e.g. its swimming velocity) are carried
  // into the inlet's frame as the velocity is.
  WrapResult wrap(const glm::vec3& p, const VesselPoint& at, const glm::vec3& v, std::uint64_t seed,
                  const ElementRef& element, std::int64_t step, glm::vec3* carried = nullptr) const;

  // The opacity of an element of `radius` at p (see above): 1 away from the cuts.
  float opacity(const glm::vec3& p, const VesselPoint& at, float radius) const;

  // The flow distance from p to the outlet cut on its branch (<= 0: past it), or a large
  // value when its branch has no outlet; and from the inlet cut on its branch.
  float to_outlet(const glm::vec3& p, const VesselPoint& at) const;
  float from_inlet(const glm::vec3& p, const VesselPoint& at) const;

private:
  // Signed distance of p before (> 0) or past (< 0) the cut at free end `e` of its branch,
  // measured along the branch toward that end.
  float before_end(const glm::vec3& p, const VesselPoint& at, const BranchEnd& e) const;

  const FlowField* m_flow = nullptr;
  std::vector<WrapEnd> m_inlets, m_outlets;
  std::vector<std::uint32_t> m_outlet_of_branch, m_inlet_of_branch;  // kNoIndex: none
};

}  // namespace bs::anim
