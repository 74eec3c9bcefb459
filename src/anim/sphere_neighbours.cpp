#include "anim/sphere_neighbours.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "implicit/aabb.hpp"

namespace bs::anim {

Neighbours sphere_neighbours(std::span<const glm::vec3> centres, std::span<const float> radii, float margin) {
  const std::size_t n = std::min(centres.size(), radii.size());
  Neighbours out;
  out.start.assign(n + 1, 0);
  if (n == 0) return out;
  if (!(margin >= 0.0f) || !std::isfinite(margin)) margin = 0.0f;

  std::vector<bool> ok(n);
  AABB box;
  float max_r = 0.0f;
  for (std::size_t i = 0; i < n; ++i) {
    const glm::vec3& c = centres[i];
    ok[i] = std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z) && std::isfinite(radii[i]) && radii[i] >= 0.0f;
    if (!ok[i]) continue;
    box.grow(c);
    max_r = std::max(max_r, radii[i]);
  }
  if (box.empty()) return out;

  float cell = std::max(2.0f * max_r + margin, 1e-6f);
  const glm::vec3 size = box.size();
  const std::size_t max_cells = std::max<std::size_t>(64, 8 * n);
  int dims[3];
  for (;;) {
    double cells = 1.0;
    for (int a = 0; a < 3; ++a) {
      dims[a] = int(std::min(std::floor(double(size[a]) / cell) + 1.0, 1e6));
      cells *= dims[a];
    }
    if (cells <= double(max_cells)) break;
    cell *= 1.5f;
  }
  auto coord = [&](const glm::vec3& c, int a) {
    return std::clamp(int((c[a] - box.min[a]) / cell), 0, dims[a] - 1);
  };
  const std::size_t cells = std::size_t(dims[0]) * dims[1] * dims[2];
  std::vector<std::uint32_t> cell_of(n, 0), cell_start(cells + 1, 0), members;
  for (std::size_t i = 0; i < n; ++i) {
    if (!ok[i]) continue;
    cell_of[i] = std::uint32_t((std::size_t(coord(centres[i], 2)) * dims[1] + coord(centres[i], 1)) * dims[0] +
                               coord(centres[i], 0));
    ++cell_start[cell_of[i] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cell_start[c + 1] += cell_start[c];
  members.resize(cell_start[cells]);
  {
    std::vector<std::uint32_t> fill(cell_start.begin(), cell_start.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      if (ok[i]) members[fill[cell_of[i]]++] = std::uint32_t(i);
  }

  std::vector<std::uint32_t> found;
  for (std::size_t i = 0; i < n; ++i) {
    out.start[i] = std::uint32_t(out.list.size());
    if (!ok[i]) continue;
    const int cx = coord(centres[i], 0), cy = coord(centres[i], 1), cz = coord(centres[i], 2);
    found.clear();
    for (int z = std::max(cz - 1, 0); z <= std::min(cz + 1, dims[2] - 1); ++z)
      for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, dims[1] - 1); ++y)
        for (int x = std::max(cx - 1, 0); x <= std::min(cx + 1, dims[0] - 1); ++x) {
          const std::size_t c = (std::size_t(z) * dims[1] + y) * dims[0] + x;
          for (std::uint32_t k = cell_start[c]; k < cell_start[c + 1]; ++k) {
            const std::uint32_t j = members[k];
            if (j == i) continue;
            const float reach = radii[i] + radii[j] + margin;
            const glm::vec3 d = centres[j] - centres[i];
            if (glm::dot(d, d) < reach * reach) found.push_back(j);
          }
        }
    // Cells are visited in z, y, x order, each in index order: merge into one ascending list.
    std::sort(found.begin(), found.end());
    out.list.insert(out.list.end(), found.begin(), found.end());
  }
  out.start[n] = std::uint32_t(out.list.size());
  return out;
}

}  // namespace bs::anim
