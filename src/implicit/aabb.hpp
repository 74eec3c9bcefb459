#pragma once
// An axis-aligned box: primitive supports, field bounds, mesher blocks, clip regions.
// A default-constructed box is empty (min > max) so that growing it by points works.
#include <algorithm>
#include <limits>

#include <glm/common.hpp>
#include <glm/vec3.hpp>

namespace bs {

struct AABB {
  glm::vec3 min{std::numeric_limits<float>::max()};
  glm::vec3 max{-std::numeric_limits<float>::max()};

  bool empty() const { return min.x > max.x || min.y > max.y || min.z > max.z; }
  void grow(const glm::vec3& p) {
    min = glm::min(min, p);
    max = glm::max(max, p);
  }
  void grow(const AABB& b) {
    if (b.empty()) return;
    min = glm::min(min, b.min);
    max = glm::max(max, b.max);
  }
  glm::vec3 size() const { return empty() ? glm::vec3(0.0f) : max - min; }
  glm::vec3 center() const { return 0.5f * (min + max); }
  bool contains(const glm::vec3& p) const {
    return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y && p.z >= min.z &&
           p.z <= max.z;
  }
  // Closed boxes: touching counts, so a point on a shared face is seen by both sides.
  bool overlaps(const AABB& b) const {
    return !empty() && !b.empty() && min.x <= b.max.x && b.min.x <= max.x && min.y <= b.max.y &&
           b.min.y <= max.y && min.z <= b.max.z && b.min.z <= max.z;
  }
  AABB expanded(float margin) const {
    if (empty()) return *this;
    return AABB{min - glm::vec3(margin), max + glm::vec3(margin)};
  }
};

}  // namespace bs
