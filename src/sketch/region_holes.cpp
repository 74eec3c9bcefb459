#include "sketch/region_holes.hpp"

#include <algorithm>
#include <climits>
#include <cmath>

#include "sketch/distance_transform.hpp"

namespace bs {

RegionHoles find_holes(const RegionGrid& grid) {
  RegionHoles out;
  const int w = grid.w, h = grid.h;
  if (grid.empty() || grid.inside.size() != std::size_t(w) * h) return out;
  // Kept per thread between calls: this runs for every region, and most have no hole.
  thread_local std::vector<int32_t> stack;
  thread_local std::vector<uint8_t> reached;
  // The outside first: when it reaches every outside cell there is no hole to label.
  reached.assign(grid.inside.size(), 0);
  std::size_t outside_cells = 0, seen = 1;
  for (uint8_t v : grid.inside) outside_cells += v ? 0 : 1;
  reached[0] = 1;  // cell 0 is border (region_raster keeps a ring of outside cells)
  stack.assign(1, 0);
  while (!stack.empty()) {
    const int32_t c = stack.back();
    stack.pop_back();
    const int i = c % w, j = c / w;
    const int ni[4] = {i + 1, i - 1, i, i}, nj[4] = {j, j, j + 1, j - 1};
    for (int k = 0; k < 4; ++k) {
      if (ni[k] < 0 || nj[k] < 0 || ni[k] >= w || nj[k] >= h) continue;
      const int32_t q = nj[k] * w + ni[k];
      if (reached[std::size_t(q)] || grid.inside[std::size_t(q)]) continue;
      reached[std::size_t(q)] = 1;
      ++seen;
      stack.push_back(q);
    }
  }
  if (seen == outside_cells) return out;
  out.label.assign(grid.inside.size(), -1);
  for (std::size_t c = 0; c < reached.size(); ++c)
    if (reached[c]) out.label[c] = 0;
  auto flood = [&](int32_t start, int32_t id, RegionHoles::Hole& box) {
    out.label[std::size_t(start)] = id;
    stack.assign(1, start);
    while (!stack.empty()) {
      const int32_t c = stack.back();
      stack.pop_back();
      const int i = c % w, j = c / w;
      box.i0 = std::min(box.i0, i), box.i1 = std::max(box.i1, i);
      box.j0 = std::min(box.j0, j), box.j1 = std::max(box.j1, j);
      const int ni[4] = {i + 1, i - 1, i, i}, nj[4] = {j, j, j + 1, j - 1};
      for (int k = 0; k < 4; ++k) {
        if (ni[k] < 0 || nj[k] < 0 || ni[k] >= w || nj[k] >= h) continue;
        const int32_t q = nj[k] * w + ni[k];
        if (out.label[std::size_t(q)] >= 0 || grid.inside[std::size_t(q)]) continue;
        out.label[std::size_t(q)] = id;
        stack.push_back(q);
      }
    }
  };
  for (int32_t k = 0; k < int32_t(out.label.size()); ++k) {
    if (out.label[std::size_t(k)] >= 0 || grid.inside[std::size_t(k)]) continue;
    RegionHoles::Hole hole;
    hole.i0 = hole.j0 = INT_MAX;
    flood(k, int32_t(out.holes.size()) + 1, hole);
    out.holes.push_back(hole);
  }
  if (out.holes.empty()) return out;
  // Band: over the inside cells, by the hole their nearest outside cell is in.
  const DistanceTransform dt = distance_transform(grid.inside, w, h, true);
  for (std::size_t c = 0; c < grid.inside.size(); ++c) {
    if (!grid.inside[c] || dt.feature[c] < 0) continue;
    const int32_t id = out.label[std::size_t(dt.feature[c])];
    if (id > 0) {
      float& band = out.holes[std::size_t(id - 1)].band;
      band = std::max(band, std::sqrt(float(dt.sq[c])));
    }
  }
  // Radius: the distance transform of the complement, read on the hole cells.
  std::vector<uint8_t> outside(grid.inside.size());
  for (std::size_t c = 0; c < outside.size(); ++c) outside[c] = grid.inside[c] ? 0 : 1;
  const DistanceTransform ct = distance_transform(outside, w, h, false);
  for (std::size_t c = 0; c < outside.size(); ++c) {
    const int32_t id = out.label[c];
    if (id <= 0 || ct.sq[c] == DistanceTransform::kInfiniteSq) continue;
    float& radius = out.holes[std::size_t(id - 1)].radius;
    radius = std::max(radius, std::sqrt(float(ct.sq[c])));
  }
  return out;
}

std::vector<uint8_t> fill_narrow_holes(RegionGrid& grid, RegionHoles& holes, float min_fraction) {
  std::vector<uint8_t> mask;
  if (holes.holes.empty()) return mask;
  std::vector<int32_t> renumber(holes.holes.size() + 1, 0);
  std::vector<RegionHoles::Hole> kept;
  for (std::size_t k = 0; k < holes.holes.size(); ++k) {
    const RegionHoles::Hole& hole = holes.holes[k];
    if (hole.radius < min_fraction * hole.band) {
      renumber[k + 1] = -1;
    } else {
      kept.push_back(hole);
      renumber[k + 1] = int32_t(kept.size());
    }
  }
  if (kept.size() == holes.holes.size()) return mask;
  const int w = grid.w, h = grid.h;
  mask.assign(grid.inside.size(), 0);
  for (std::size_t c = 0; c < grid.inside.size(); ++c) {
    int32_t& l = holes.label[c];
    if (l <= 0) continue;
    l = renumber[std::size_t(l)];
    if (l >= 0) continue;
    grid.inside[c] = 1;
    const int i = int(c % std::size_t(w)), j = int(c / std::size_t(w));
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di)
        if (i + di >= 0 && j + dj >= 0 && i + di < w && j + dj < h) mask[std::size_t(j + dj) * w + std::size_t(i + di)] = 1;
  }
  holes.holes = std::move(kept);
  return mask;
}

RegionGrid hole_grid(const RegionGrid& grid, const RegionHoles& holes, std::size_t k) {
  RegionGrid out;
  if (k >= holes.holes.size()) return out;
  const RegionHoles::Hole& hole = holes.holes[k];
  const int32_t id = int32_t(k) + 1;
  out.w = hole.i1 - hole.i0 + 3;
  out.h = hole.j1 - hole.j0 + 3;
  out.cell = grid.cell;
  out.origin = grid.origin + glm::vec2(float(hole.i0 - 1), float(hole.j0 - 1)) * grid.cell;
  out.inside.assign(std::size_t(out.w) * out.h, 0);
  for (int j = hole.j0; j <= hole.j1; ++j)
    for (int i = hole.i0; i <= hole.i1; ++i)
      if (holes.label[std::size_t(j) * grid.w + i] == id)
        out.inside[std::size_t(j - hole.j0 + 1) * out.w + std::size_t(i - hole.i0 + 1)] = 1;
  return out;
}

}  // namespace bs
