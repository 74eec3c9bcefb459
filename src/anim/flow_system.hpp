#pragma once
// The elements carried by a container's flow, stepped together (paper 5.1): the medium's
// velocity (flow_field.hpp) drags them, they collide with the wall and with each other
// (contact_solver.hpp), and what leaves downstream comes back upstream (toroidal_wrap.hpp).
// Unlike the independent motions of anim/simulation.hpp, elements in a flow interact, so a
// flow's elements are one system with one state (a FlowBody each) that the caller keeps,
// snapshots and steps.
//
// One step k -> k + 1 of dt (the story's fixed 1/60 s):
//   1. per element: the medium's velocity u at its centre; a random motion (model/story.hpp,
//      the Ornstein-Uhlenbeck walk of random_walk.hpp) is its swimming velocity w relative
//      to the medium, stepped with the same noise keyed by (seed, element, step) as a walk
//      outside a flow; viscous friction toward u + w at rate `drag`, integrated implicitly
//      (semi-implicit, symplectic Euler):
//         v' = (v + drag dt (u + w)) / (1 + drag dt),   x' = x + dt v'
//      stable for any drag and step (the friction can only bring v closer to u + w), and
//      without drag's own time scale limiting the step. Further forces (the gradient
//      triangles of issue 10, later) add their acceleration to v before the friction;
//   2. the wrap: an element past an outlet's cut re-enters at an inlet;
//   3. collisions, position-based: the neighbours of every element within a margin
//      (sphere_neighbours.hpp, on the positions after 1 and 2), then `iterations` rounds of
//      one Jacobi pass over the pairs and the wall projection of every element that moved
//      (the first round: all), so the wall has the last word and nothing ends a step outside.
//      The projection's two field samples are skipped for an element certainly inside: the
//      SCALIS sum is never below one of its primitives, so the container holds the tube of
//      the element's nearest segment, and an element whose clearance in that tube (radius
//      - distance to the axis, less a quarter radius for how far a bend's surface falls
//      inside the capsules) exceeds its radius after all it moved this step cannot touch
//      the wall (most elements, away from the wall: the step's cost is mostly field samples);
//   4. the velocity takes the collisions' displacement (v' += (x_final - x') / dt, as in
//      position-based dynamics): what pushed into the wall or into another element loses
//      that part of its velocity, so contacts are inelastic and nothing bounces;
//   5. opacity from the wrap's fade.
// Kinematic elements (on an arrow's trajectory, whose position the caller sets before each
// step) are not integrated, never pushed, and push the others (inverse mass 0). Elements
// whose centre was outside the container when they joined the flow (`contained` false) feel
// no flow and no wall; the others are kept inside (nothing escapes unless a later hole in
// the field lets it). Inverse mass is 1 / radius^3 (equal density), so a big cell pushes a
// small one aside.
//
// Determinism: no wall clock, no std distributions, only the step index keys the noise.
// Every stage writes per-index results (parallel_for with a pool), each element sums its
// contacts in ascending order, and the neighbour lists come from a counting sort: the bodies
// after a step are the same bit for bit on any number of threads and in any run.
//
// Simplified: elements are their bounding spheres (a disc-shaped red cell collides as its
// sphere); a flow does not rotate its elements (no tumbling in the shear); elements of
// different flows do not collide with each other (each flow's walls separate them).
#include <cstdint>
#include <memory>
#include <span>

#include <glm/vec3.hpp>

#include "anim/flow_field.hpp"
#include "anim/simulation.hpp"
#include "anim/toroidal_wrap.hpp"
#include "anim/vessel_coordinates.hpp"
#include "model/story.hpp"

namespace bs {
class JobPool;
}

namespace bs::anim {

struct FlowSettings {
  // 1/s: the viscous friction's rate toward the local flow velocity. 1 / drag is how long
  // an element takes to follow a change of the medium's velocity: 0.05 s, so cells follow
  // the streamlines round a bend (a slower response flings them to the outer wall).
  float drag = 20.0f;
  int iterations = 4;      // collision rounds per step
  std::uint64_t seed = 1;  // the wrap's choice among several inlets
};

struct FlowElement {
  ElementRef ref;
  float radius = 0.0f;                   // its bounding sphere
  const RandomMotion* motion = nullptr;  // swims relative to the medium (null: does not)
  bool kinematic = false;                // moved by the caller (a trajectory)
};

// A story element as the flow sees it: kinematic when it follows a trajectory.
FlowElement flow_element(const SimElement& e);

struct FlowBody {
  glm::vec3 position{0.0f};  // centre, world
  glm::vec3 velocity{0.0f};
  glm::vec3 swim{0.0f};      // the random motion's velocity relative to the medium
  float opacity = 1.0f;
  bool contained = true;     // kept inside the container (its centre was inside when it joined)
  std::uint32_t wraps = 0;   // times it went round through the wrap
  bool operator==(const FlowBody&) const = default;
};

class FlowSystem {
public:
  // `vessel` (and the field it reads) must outlive the system; `vessel` may be shared by
  // several flows of one container.
  FlowSystem(std::shared_ptr<const VesselCoordinates> vessel, const FlowSketch& sketch, FlowSettings settings = {});

  const VesselCoordinates& vessel() const { return *m_vessel; }
  const FlowField& field() const { return *m_field; }
  const ToroidalWrap& wrap() const { return m_wrap; }
  const FlowSettings& settings() const { return m_settings; }

  // A body at rest at `centre`: contained when the centre is inside the container, opacity
  // from the wrap's fade.
  FlowBody body_at(const glm::vec3& centre, float radius) const;

  // One step k -> k + 1 (see above). elements[i] and bodies[i] go together (the shorter
  // span's length is used); kinematic bodies' positions are the caller's at k + 1.
  void step(std::span<const FlowElement> elements, std::span<FlowBody> bodies, std::int64_t k, double dt,
            JobPool* pool = nullptr) const;

  // The body into a story element's state (offset from its rest centre, velocity,
  // opacity; rotation, scale, visibility and the walk's wander left as they are), and
  // back (the swimming velocity and wrap count restart from 0: a story event records
  // ElementState only).
  static void write_state(const FlowBody& body, const glm::vec3& rest_centre, ElementState& state);
  FlowBody body_from_state(const ElementState& state, const glm::vec3& rest_centre, float radius) const;

private:
  std::shared_ptr<const VesselCoordinates> m_vessel;
  std::unique_ptr<FlowField> m_field;  // on the heap: m_wrap points at it and the system moves
  ToroidalWrap m_wrap;
  FlowSettings m_settings;
};

}  // namespace bs::anim
