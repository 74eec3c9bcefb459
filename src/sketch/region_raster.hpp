#pragma once
// Rasterises a BrushRegion to a binary grid at a resolution fitted to the region, so the
// later steps (distance transform, medial axis) see a similar number of cells across a
// shape whatever its size on screen, and their cost is bounded.
//
// Cell size, in order (later rules win):
//   1. cell = smaller extent of the region's bounds / target_cells_across;
//   2. cell <= median paint-stamp radius / min_cells_per_radius, so a thin stroke inside a
//      large, sparse bounding box is still resolved;
//   3. cell >= min_cell (caller's unit; 0 = no floor);
//   4. the grid never exceeds max_cells cells in all nor max_side cells along a side
//      (performance bound; a coarser cell is taken instead).
// Grid layout: w x h cells, row-major, inside[j * w + i]; cell (i, j) covers
// [origin + (i, j) * cell, origin + (i + 1, j + 1) * cell] and is inside when its CENTRE
// is inside the region (last stamp covering it paints, see brush_region.hpp) and inside
// the clip rectangle when one is given. The outermost ring of cells is always empty (one
// cell of border), so every inside cell has an outside cell in the grid.
//
// Clean-up after rasterising (both in cells, so independent of the caller's unit):
//   - holes (4-connected outside components not touching the border) with fewer than
//     fill_holes_below cells are filled: a pinhole left between scribbled strokes would
//     otherwise become a loop in the skeleton (thinning keeps topology);
//   - 8-connected inside islands smaller than drop_islands_below_fraction of the largest
//     island are dropped: specks left by an erase stroke. The largest island is never
//     dropped, so a single dot survives.
//   - close_gaps: optional morphological closing by a 3x3 square (dilate, then erode),
//     which fills 1-cell notches and cracks in ragged edges; it can also join two parts
//     that are one cell apart, which is why it is off by default.
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>

#include "sketch/brush_region.hpp"

namespace bs {

struct RegionGrid {
  int w = 0, h = 0;
  float cell = 0.0f;          // cell size in the caller's unit
  glm::vec2 origin{0.0f};     // corner of cell (0, 0)
  std::vector<uint8_t> inside;  // w * h, 1 = inside

  bool empty() const { return w == 0 || h == 0; }
  glm::vec2 cell_center(int i, int j) const {
    return origin + glm::vec2(float(i) + 0.5f, float(j) + 0.5f) * cell;
  }
  std::size_t inside_count() const;
};

struct RegionRasterSettings {
  int target_cells_across = 96;
  float min_cells_per_radius = 8.0f;
  float min_cell = 0.0f;
  int max_cells = 512 * 512;
  int max_side = 1024;
  // Only cells whose centre is inside this rectangle can be inside (e.g. the screen);
  // empty (the default) = no clipping.
  RegionBounds clip;
  int fill_holes_below = 12;
  float drop_islands_below_fraction = 0.005f;
  bool close_gaps = false;
};

// An empty grid (w = h = 0) when the region is empty or clipped away.
RegionGrid rasterize_region(const BrushRegion& region, const RegionRasterSettings& settings);
// The same into `out`, reusing its buffer (fresh memory costs page faults).
void rasterize_region(const BrushRegion& region, const RegionRasterSettings& settings, RegionGrid& out);

}  // namespace bs
