#pragma once
// Collisions of flowing elements (paper 5.1: "collisions are detected and processed to
// avoid any unwanted escape of the shapes through the container's surface"): spheres
// (each element's bounding sphere, SimElement::radius) against the container's wall and
// against each other, resolved by moving positions (position-based, like the rest of the
// step in flow_system.hpp).
//
// Wall: projection along the field gradient, from the sphere's contact point. The sphere
// is inside when its point nearest the wall, c - r' n (n the unit field gradient at the
// centre, pointing inward; r' = radius (1 + kWallSlop)), has the field above the iso-value.
// If not, the centre moves along n by the Newton step that brings that point's value to the
// iso-value ((iso - f(q)) / (grad f(q) . n)), and again from there, up to `iterations`
// times. Why the contact point rather than the centre against a distance estimate: a SCALIS
// field is not a distance. Its first-order estimate (f - iso) / |grad f| overestimates the
// distance to a tube's wall inside it (the profile is concave there: by 13% at 0.3 radius
// from the wall, 34% at 0.5), and varies through blends, so "centre deeper than one radius"
// would let elements into the wall; the field itself at the contact point is exact
// wherever the wall is, blends and caps included. It costs a second field sample per
// sphere and pass; the flow step only re-checks spheres that moved since.
// Simplified: one contact point per sphere per iteration, the one along the gradient. A
// wall folded more tightly than the sphere (a crotch sharper than the element) could touch
// it elsewhere too; the SCALIS sum rounds every crotch to about the branches' radius, and
// the tests sample each sphere's whole surface.
// A centre on the axis of a perfect tube has no gradient: it is as far inside as can be.
//
// Pairs: Jacobi iterations. Each iteration computes, for every sphere, the sum of the
// corrections its overlapping neighbours ask (each overlap split between the two in
// proportion to their inverse masses, along the line of centres), from the positions of
// the previous iteration only, and scales it by min(1, kRelaxation / contacts) (averaged,
// over-relaxed: plain summing overshoots in a crowd, plain averaging crawls). Because
// every sphere reads only the previous positions and sums its neighbours in ascending
// order, the result does not depend on the order pairs are visited in nor on how spheres
// are split over threads: each index writes only its own result (parallel_for). Gauss-
// Seidel converges in fewer iterations, but its result depends on the visiting order, so it
// could only run on one thread in a fixed order. Spheres are separated to (r_i + r_j)(1 +
// kPairSlop), a hair beyond touching, so the overlap that remains after a few iterations is
// mostly none. Coincident centres separate along a direction hashed from the pair.
// Inverse mass 0 (a kinematic element: on a trajectory) never moves and pushes the others.
#include <cstdint>
#include <span>

#include <glm/vec3.hpp>

#include "anim/sphere_neighbours.hpp"

namespace bs {
class Field;
class JobPool;
}  // namespace bs

namespace bs::anim {

inline constexpr float kWallSlop = 0.02f;
inline constexpr float kPairSlop = 0.005f;
inline constexpr float kRelaxation = 1.5f;

// The centre moved so the sphere is inside the field's surface (see above). Returns the
// centre unchanged when it is already inside or the field gives no usable gradient.
glm::vec3 keep_inside(const Field& field, float iso, glm::vec3 centre, float radius, int iterations = 4);

// One Jacobi iteration over `in` into `out` (same size; not the same storage).
void separate_pairs(std::span<const glm::vec3> in, std::span<glm::vec3> out, std::span<const float> radii,
                    std::span<const float> inverse_mass, const Neighbours& neighbours, JobPool* pool = nullptr);

}  // namespace bs::anim
