#pragma once
// The velocity of the medium inside a container (paper 5.1, the flow tool), in 3D.
//
// The user sketches three arrows and a line inside the container: a point, a main
// direction, a maximum speed and a speed profile from the axis to the wall (a straight
// line: uniform; a curved one: slower toward the wall). From that:
//
//   velocity(p) = profile(depth(p)) * max_speed * speed_factor(branch) * sign(branch) * tangent(p)
//
// with depth and tangent from the container's coordinates (vessel_coordinates.hpp: the
// rotation-minimising frame's tangent of the nearest segment, the field's relative depth, so
// speed is constant on the field's iso-surfaces, fastest on the axis) and zero outside the
// container (depth > 1). The paper's direction is a scalar product with the view
// direction, so a vessel that bends back carries no flow round the bend; here the direction
// follows the skeleton everywhere, in parts painted from other views as well.
//
// Orientation (sign per branch). The branch the sketch's point lies in flows the sketched
// way (the sign of tangent . direction there). The others follow through the junctions,
// breadth-first from that branch: at a node reached from a branch whose flow is known,
//   - if the node already has an inflow, every other branch there flows out of it (a split);
//   - if not (the known branch flows out of it: we came from downstream), the branch that
//     continues it most straight (the most opposite direction out of the node) flows in,
//     and the rest flow out.
// So every junction has one inflow and the network is a bifurcating tree from one inlet,
// like an arterial tree; the sketch point may be anywhere in it. Simplified: a confluence
// (two vessels merging, a vein) cannot come from one sketch - it would need the sketch of
// the second branch, which this does not take - and in a cycle the branch reached last
// keeps the sign it was given first. A component of the skeleton the sketch is not in has
// no flow (sign 0).
//
// Junctions: how the flow splits. The medium is taken as incompressible: the volume flux
// coming in, speed * area, leaves by the outflows in proportion to their cross-section
// areas (radius squared, taken one node radius away from the node, past the junction's own
// bulge), which gives every outflow the same axis speed, inflow speed * A_in / sum A_out.
// The speed factor of each branch comes from that, 1 on the sketch's branch, clamped to
// [1/16, 16] against absurd radii. Within a branch the speed is the paper's: constant
// along iso-surfaces (a taper does not speed it up; simplified). An element follows the
// streamline it is on: the nearest tube's tangent carries it into the child whose side of
// the junction it is on, so streams never cross (a random pick per element would send
// elements across each other at every junction, and would need per-element memory in every
// snapshot); elements spread over the trunk's section split in proportion to the part of
// it nearest each child, close to the area shares. splits() reports the shares.
//
// Speed profile: samples from the axis (depth 0) to the wall (depth 1), uniformly spaced,
// linear between them; normalised to 1 on the axis and made non-increasing (a running
// minimum: the sketched curve may wobble, a flow faster near the wall than on the axis is
// not what the tool means). Bad input - no sample, a non-finite or negative one, or all
// zero - gives the uniform profile and an error message.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "anim/vessel_coordinates.hpp"

namespace bs::anim {

class SpeedProfile {
public:
  SpeedProfile() = default;  // uniform
  static SpeedProfile from_samples(std::span<const float> values, std::string* error = nullptr);
  // Poiseuille's 1 - (1 - wall) d^2, sampled.
  static SpeedProfile parabolic(float wall = 0.0f);
  float at(float depth) const;
  const std::vector<float>& samples() const { return m_samples; }

private:
  std::vector<float> m_samples{1.0f, 1.0f};
};

struct FlowSketch {
  glm::vec3 point{0.0f};            // where it was sketched (world; inside the container)
  glm::vec3 direction{1, 0, 0};     // the sketched main direction (world; any length > 0)
  float max_speed = 10.0f;          // on the axis where it was sketched, world units per second
  SpeedProfile profile;
};

struct JunctionSplit {
  std::uint32_t node = kNoIndex;
  BranchEnd inflow;
  std::vector<BranchEnd> outflows;
  std::vector<float> shares;  // of the inflow's volume flux, one per outflow, summing to 1
};

inline constexpr float kMaxSpeedFactor = 16.0f;

class FlowField {
public:
  // `vessel` must outlive the field. A sketch with a non-finite part or a zero direction
  // is taken as (the first branch, its own direction, speed 0) with a warning.
  FlowField(const VesselCoordinates& vessel, const FlowSketch& sketch);

  const VesselCoordinates& vessel() const { return *m_vessel; }
  const FlowSketch& sketch() const { return m_sketch; }
  std::uint32_t sketch_branch() const { return m_root; }
  // +1: the flow runs in the branch's vertex order; -1: against it; 0: no flow there.
  int direction(std::uint32_t branch) const { return m_sign[branch]; }
  // Axis speed on the branch (max_speed * speed factor).
  float axis_speed(std::uint32_t branch) const { return m_speed[branch]; }
  const std::vector<JunctionSplit>& splits() const { return m_splits; }

  glm::vec3 velocity(const glm::vec3& p) const;
  glm::vec3 velocity(const VesselPoint& at, float depth) const;
  // The frame at `at` turned to the flow: tangent downstream (a branch flowing against its
  // vertex order has tangent and binormal reversed, the normal kept).
  Frame flow_frame(const VesselPoint& at) const;

private:
  const VesselCoordinates* m_vessel = nullptr;
  FlowSketch m_sketch;
  std::uint32_t m_root = kNoIndex;
  std::vector<int> m_sign;
  std::vector<float> m_speed;
  std::vector<JunctionSplit> m_splits;
};

}  // namespace bs::anim
