#pragma once
// Spheres placed inside a container without overlap: the elements of a flow where nothing
// placed them (a bench's or a test's vessel; a flow started in a container with no
// filling).
//
// Candidates are the points of a cubic lattice of spacing 2 radius (1 + kPlacementGap)
// over the field's bounds (so no two overlap) whose sphere lies inside the surface, the
// field above the iso-value at its centre and at 26 points of its surface at radius
// (1 + kPlacementGap) (the directions to a cube's corners, edges and faces); `count` of
// them are taken in a seeded random order (core/rng.hpp) and returned in lattice order.
// Fewer come back when fewer fit. Deterministic; lattice planes are counted from the
// bounds' minimum corner.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace bs {
class Field;
}

namespace bs::anim {

inline constexpr float kPlacementGap = 0.1f;

std::vector<glm::vec3> place_in_container(const Field& field, float iso, std::size_t count, float radius,
                                          std::uint64_t seed);

}  // namespace bs::anim
