#pragma once
// Which spheres may touch: a spatial hash (a uniform grid) over sphere centres, for the
// collisions between flowing elements (contact_solver.hpp).
//
// For every sphere i, the spheres j != i with |c_i - c_j| < r_i + r_j + margin, in
// ascending j. The grid's cells are 2 max radius + margin wide over the centres' bounding
// box, so every such pair lies in neighbouring cells (27 looked at per sphere); the cells
// are filled by a counting sort in index order and each sphere's list is sorted, so the
// result depends on nothing but the input (not on timing or threads). The grid is coarsened
// when it would have more than max(64, 8 n) cells (spheres spread far apart), which only
// makes the lists' candidates more numerous, never wrong. A sphere with a non-finite
// centre or radius has no neighbour and is nobody's.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace bs::anim {

struct Neighbours {
  std::vector<std::uint32_t> start;  // CSR: the neighbours of i are list[start[i] .. start[i + 1])
  std::vector<std::uint32_t> list;
  std::span<const std::uint32_t> of(std::size_t i) const {
    return {list.data() + start[i], list.data() + start[i + 1]};
  }
  std::size_t size() const { return start.empty() ? 0 : start.size() - 1; }
};

Neighbours sphere_neighbours(std::span<const glm::vec3> centres, std::span<const float> radii, float margin);

}  // namespace bs::anim
