#include "anim/flow_placement.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "core/log.hpp"
#include "core/rng.hpp"
#include "implicit/field.hpp"

namespace bs::anim {

namespace {
constexpr std::size_t kMaxCandidates = 4'000'000;
}

std::vector<glm::vec3> place_in_container(const Field& field, float iso, std::size_t count, float radius,
                                          std::uint64_t seed) {
  std::vector<glm::vec3> out;
  const AABB box = field.bounds();
  if (count == 0 || box.empty() || !(radius > 0.0f) || !std::isfinite(radius)) return out;
  const float spacing = 2.0f * radius * (1.0f + kPlacementGap);
  const glm::vec3 size = box.size();
  double cells = 1.0;
  int dims[3];
  for (int a = 0; a < 3; ++a) {
    dims[a] = int(std::floor(size[a] / spacing)) + 1;
    cells *= dims[a];
  }
  if (cells > double(kMaxCandidates)) {
    log::warn("place_in_container: the container is too large for spheres this small; none placed");
    return out;
  }
  std::vector<glm::vec3> dirs;
  for (int z = -1; z <= 1; ++z)
    for (int y = -1; y <= 1; ++y)
      for (int x = -1; x <= 1; ++x)
        if (x || y || z) dirs.push_back(glm::normalize(glm::vec3(x, y, z)));
  const float reach = radius * (1.0f + kPlacementGap);
  std::vector<glm::vec3> candidates;
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i) {
        const glm::vec3 c = box.min + spacing * glm::vec3(i, j, k);
        if (!(field.value(c) > iso)) continue;
        bool inside = true;
        for (const glm::vec3& d : dirs)
          if (!(field.value(c + reach * d) > iso)) {
            inside = false;
            break;
          }
        if (inside) candidates.push_back(c);
      }
  // A seeded partial Fisher-Yates shuffle picks `count` of them.
  Rng rng(seed);
  std::vector<std::uint32_t> order(candidates.size());
  for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  const std::size_t take = std::min(count, candidates.size());
  for (std::size_t i = 0; i < take; ++i) {
    const std::size_t j = i + rng.below(std::uint32_t(order.size() - i));
    std::swap(order[i], order[j]);
  }
  order.resize(take);
  std::sort(order.begin(), order.end());
  for (std::uint32_t i : order) out.push_back(candidates[i]);
  return out;
}

}  // namespace bs::anim
