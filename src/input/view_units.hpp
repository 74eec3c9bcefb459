#pragma once
// Distances between normalised view positions, measured in view widths. Positions are
// normalised per axis ([0,1] across the width and across the height), so on a 16:10 view
// one unit of y is only 1/1.6 of a unit of x on the glass; palm radii, tap distances and
// camera drags must be isotropic, hence the aspect (width / height) correction.
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

namespace bs {

inline glm::vec2 to_view_widths(glm::vec2 normalised_delta, float view_aspect) {
  const float aspect = view_aspect > 0.0f ? view_aspect : 1.0f;
  return glm::vec2(normalised_delta.x, normalised_delta.y / aspect);
}

inline float view_distance(glm::vec2 a, glm::vec2 b, float view_aspect) {
  return glm::length(to_view_widths(b - a, view_aspect));
}

}  // namespace bs
