#include "model/fibre_field.hpp"

#include <algorithm>
#include <cmath>

namespace bs {

float FibreField::effective_depth() const {
  if (std::isfinite(depth) && depth > 0.0f) return depth;
  const glm::vec2 size = exemplar.frame_max - exemplar.frame_min;
  const float side = std::max(size.x, size.y);
  return std::isfinite(side) && side > 0.0f ? side : 1.0f;
}

glm::vec3 FibreField::depth_axis() const { return -plane.normal(); }

glm::mat4 FibreField::field_to_world() const {
  glm::mat4 m(1.0f);
  m[0] = glm::vec4(plane.x_axis, 0.0f);
  m[1] = glm::vec4(plane.y_axis, 0.0f);
  m[2] = glm::vec4(depth_axis(), 0.0f);
  m[3] = glm::vec4(plane.origin, 1.0f);
  return m;
}

}  // namespace bs
