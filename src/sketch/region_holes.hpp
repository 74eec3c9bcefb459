#pragma once
// The holes of a rasterised region (region_raster.hpp): 4-connected outside components
// that do not reach the grid's border (the dual of the 8-connected inside). region_raster
// has already filled pinholes of a few cells; here holes are judged against the band
// around them:
//   - radius: the hole's own inscribed radius (largest distance from a hole cell to the
//     nearest inside cell);
//   - band: the half-width of the band around it (largest distance to the outside among
//     the inside cells whose nearest outside cell is one of the hole's: the hole's side
//     of the band reaches that far before the band's other side is nearer).
// A hole whose radius is under min_fraction of its band is a gap left between strokes
// (passes painted side by side, the crossing of two strokes): fill_narrow_holes paints
// it over. Wider holes are meant: the region's skeleton loops around them, and
// hole_grid gives each one as a region of its own, for its medial axis.
#include <cstdint>
#include <vector>

#include "sketch/region_raster.hpp"

namespace bs {

struct RegionHoles {
  struct Hole {
    int i0 = 0, j0 = 0, i1 = -1, j1 = -1;  // cell bounds, inclusive
    float radius = 0.0f, band = 0.0f;      // cells (see above)
  };
  // Per cell: -1 inside, 0 outside (reaching the border), k > 0 the cell is in holes[k - 1].
  std::vector<int32_t> label;
  std::vector<Hole> holes;
};

RegionHoles find_holes(const RegionGrid& grid);

// Fills (in `grid`) the holes of `holes` whose radius < min_fraction * band and drops
// them from `holes` (labels included). Returns a mask (w x h, 1 on the cells filled, and
// on their neighbours, so a sub-cell test near a filled hole sees paint); empty when
// nothing was filled.
std::vector<uint8_t> fill_narrow_holes(RegionGrid& grid, RegionHoles& holes, float min_fraction);

// Hole k as a grid of its own: its cells inside, one cell of border, same cell size.
RegionGrid hole_grid(const RegionGrid& grid, const RegionHoles& holes, std::size_t k);

}  // namespace bs
