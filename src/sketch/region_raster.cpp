#include "sketch/region_raster.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <glm/common.hpp>

namespace bs {

std::size_t RegionGrid::inside_count() const {
  return std::size_t(std::count(inside.begin(), inside.end(), uint8_t(1)));
}

namespace {

float median_paint_radius(const BrushRegion& region) {
  std::vector<float> r;
  r.reserve(region.stamps().size());
  for (const BrushStamp& s : region.stamps())
    if (!s.erase) r.push_back(s.radius);
  if (r.empty()) return 0.0f;
  std::nth_element(r.begin(), r.begin() + std::ptrdiff_t(r.size() / 2), r.end());
  return r[r.size() / 2];
}

void paint_stamp(RegionGrid& g, const BrushStamp& s) {
  // Rows whose centre line crosses the disc, then the span of centres inside per row.
  const float inv = 1.0f / g.cell;
  const float cy = (s.center.y - g.origin.y) * inv - 0.5f;  // disc centre in cell-index units
  const float cx = (s.center.x - g.origin.x) * inv - 0.5f;
  const float r = s.radius * inv;
  // Range tests and clamps in float: a stamp (an erase one, or one far away) may lie far
  // outside the grid, where converting to int first would overflow.
  const float fj0 = std::ceil(cy - r), fj1 = std::floor(cy + r);
  if (!(fj0 <= fj1) || fj1 < 1.0f || fj0 > float(g.h - 2)) return;
  const int j0 = int(std::max(fj0, 1.0f));
  const int j1 = int(std::min(fj1, float(g.h - 2)));
  const uint8_t value = s.erase ? 0 : 1;
  for (int j = j0; j <= j1; ++j) {
    // Factored and in double so that a stamp far larger than the grid neither overflows
    // nor cancels away the grid-sized difference.
    const double dy = std::abs(double(j) - double(cy));
    const double half2 = (double(r) - dy) * (double(r) + dy);
    if (!(half2 >= 0.0)) continue;
    const float half = float(std::sqrt(half2));
    const float fi0 = std::ceil(cx - half), fi1 = std::floor(cx + half);
    if (!(fi0 <= fi1) || fi1 < 1.0f || fi0 > float(g.w - 2)) continue;
    const int i0 = int(std::max(fi0, 1.0f));
    const int i1 = int(std::min(fi1, float(g.w - 2)));
    std::memset(&g.inside[std::size_t(j) * g.w + i0], value, std::size_t(i1 - i0 + 1));
  }
}

void apply_clip(RegionGrid& g, const RegionBounds& clip) {
  for (int j = 1; j < g.h - 1; ++j)
    for (int i = 1; i < g.w - 1; ++i) {
      const glm::vec2 c = g.cell_center(i, j);
      if (c.x < clip.lo.x || c.x > clip.hi.x || c.y < clip.lo.y || c.y > clip.hi.y)
        g.inside[std::size_t(j) * g.w + i] = 0;
    }
}

// 3x3 square dilation or erosion, border kept empty.
void morph(RegionGrid& g, bool dilate) {
  thread_local std::vector<uint8_t> src;
  src = g.inside;
  for (int j = 1; j < g.h - 1; ++j)
    for (int i = 1; i < g.w - 1; ++i) {
      bool any = false, all = true;
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const bool v = src[std::size_t(j + dj) * g.w + (i + di)] != 0;
          any |= v;
          all &= v;
        }
      g.inside[std::size_t(j) * g.w + i] = uint8_t(dilate ? any : all);
    }
}

// Flood fill of the component of `value` cells holding `start` (8- or 4-connected),
// marking `seen` and listing its cells in `cells`.
void flood(const RegionGrid& g, uint8_t value, bool eight, int32_t start, std::vector<uint8_t>& seen,
           std::vector<int32_t>& cells) {
  cells.clear();
  seen[start] = 1;
  cells.push_back(start);
  for (std::size_t n = 0; n < cells.size(); ++n) {
    const int32_t k = cells[n];
    const int i = k % g.w, j = k / g.w;
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        if ((di == 0 && dj == 0) || (!eight && di != 0 && dj != 0)) continue;
        const int ni = i + di, nj = j + dj;
        if (ni < 0 || nj < 0 || ni >= g.w || nj >= g.h) continue;
        const int32_t q = nj * g.w + ni;
        if (seen[q] || g.inside[q] != value) continue;
        seen[q] = 1;
        cells.push_back(q);
      }
  }
}

void clean_up(RegionGrid& g, const RegionRasterSettings& s) {
  // Kept per thread between calls: fresh memory costs page faults.
  thread_local std::vector<uint8_t> seen;
  thread_local std::vector<int32_t> cells;
  const int32_t n = int32_t(g.inside.size());
  if (s.fill_holes_below > 0) {
    // Background is 4-connected (the dual of 8-connected foreground). Cell 0 is border,
    // so everything not reached from it is a hole.
    seen.assign(g.inside.size(), 0);
    flood(g, 0, false, 0, seen, cells);
    for (int32_t k = 0; k < n; ++k) {
      if (seen[k] || g.inside[k]) continue;
      flood(g, 0, false, k, seen, cells);
      if (cells.size() < std::size_t(s.fill_holes_below))
        for (int32_t c : cells) g.inside[c] = 1;
    }
  }
  if (s.drop_islands_below_fraction > 0.0f) {
    seen.assign(g.inside.size(), 0);
    std::vector<std::pair<int32_t, std::size_t>> islands;  // start cell, size
    std::size_t largest = 0;
    for (int32_t k = 0; k < n; ++k) {
      if (seen[k] || !g.inside[k]) continue;
      flood(g, 1, true, k, seen, cells);
      largest = std::max(largest, cells.size());
      islands.push_back({k, cells.size()});
    }
    const double limit = double(largest) * double(s.drop_islands_below_fraction);
    bool fresh = false;
    for (const auto& [start, size] : islands) {
      if (double(size) >= limit) continue;
      if (!fresh) seen.assign(g.inside.size(), 0), fresh = true;
      flood(g, 1, true, start, seen, cells);
      for (int32_t c : cells) g.inside[c] = 0;
    }
  }
}

}  // namespace

RegionGrid rasterize_region(const BrushRegion& region, const RegionRasterSettings& s) {
  RegionGrid g;
  rasterize_region(region, s, g);
  return g;
}

void rasterize_region(const BrushRegion& region, const RegionRasterSettings& s, RegionGrid& g) {
  g.w = g.h = 0;
  g.cell = 0.0f;
  g.origin = glm::vec2(0.0f);
  g.inside.clear();
  if (region.empty()) return;
  RegionBounds b = region.bounds();
  const bool clipped = !s.clip.empty();
  if (clipped) {
    b.lo = glm::max(b.lo, s.clip.lo);
    b.hi = glm::min(b.hi, s.clip.hi);
    if (b.empty()) return;
  }
  const glm::vec2 ext = b.size();
  const float smaller = std::min(ext.x, ext.y);
  const float larger = std::max(ext.x, ext.y);
  if (!(larger > 0.0f) || !std::isfinite(larger)) return;

  float cell = (smaller > 0.0f ? smaller : larger) / float(std::max(1, s.target_cells_across));
  const float med_r = median_paint_radius(region);
  if (s.min_cells_per_radius > 0.0f && med_r > 0.0f) cell = std::min(cell, med_r / s.min_cells_per_radius);
  if (s.min_cell > 0.0f && std::isfinite(s.min_cell)) cell = std::max(cell, s.min_cell);
  const int max_side = std::max(3, s.max_side);
  const double max_cells = std::max(9.0, double(s.max_cells));
  for (int iter = 0; iter < 8; ++iter) {
    const double w = std::ceil(double(ext.x) / cell) + 2.0, h = std::ceil(double(ext.y) / cell) + 2.0;
    if (w <= max_side && h <= max_side && w * h <= max_cells) break;
    const double grow = std::max({w / max_side, h / max_side, std::sqrt(w * h / max_cells)});
    cell = float(double(cell) * std::max(grow, 1.0001) * 1.001);
  }
  g.cell = cell;
  g.w = int(std::ceil(ext.x / cell)) + 2;
  g.h = int(std::ceil(ext.y / cell)) + 2;
  // Centre the region in the grid so its margin is symmetric.
  const glm::vec2 span = glm::vec2(float(g.w - 2), float(g.h - 2)) * cell;
  g.origin = b.lo - (span - ext) * 0.5f - glm::vec2(cell);
  g.inside.assign(std::size_t(g.w) * std::size_t(g.h), 0);

  for (const BrushStamp& st : region.stamps()) paint_stamp(g, st);
  if (clipped) apply_clip(g, s.clip);
  if (s.close_gaps) {
    morph(g, true);
    morph(g, false);
  }
  clean_up(g, s);
}

}  // namespace bs
