#pragma once
// A flat skeleton with radii: what a painted region turns into, and what the implicit
// module makes SCALIS primitives from. Every segment (points[a], points[b]) with radii
// varying linearly from radii[a] to radii[b] is one primitive; a point used by no
// segment is a point primitive (a sphere of its radius). Units are the caller's.
//
// holes: for a painted region, the skeleton of each hole in it (the hole's own medial
// axis, radii = distance to the painted boundary around it), in the same units. The
// region's skeleton already goes around each hole (a loop); these say where the hole
// itself is, for a caller whose fields would otherwise add up across it.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>

namespace bs {

struct Skeleton2D {
  std::vector<glm::vec2> points;
  std::vector<float> radii;  // one per point, > 0
  std::vector<std::array<uint32_t, 2>> segments;
  // Connected components of the graph (points and segments); 0 for an empty skeleton.
  std::size_t component_count = 0;
  std::vector<Skeleton2D> holes;

  bool empty() const { return points.empty(); }
};

}  // namespace bs
