#include "sketch/region_raster.hpp"

#include <gtest/gtest.h>

namespace bs {
namespace {

bool border_empty(const RegionGrid& g) {
  for (int i = 0; i < g.w; ++i)
    if (g.inside[std::size_t(i)] || g.inside[std::size_t(g.h - 1) * g.w + i]) return false;
  for (int j = 0; j < g.h; ++j)
    if (g.inside[std::size_t(j) * g.w] || g.inside[std::size_t(j) * g.w + g.w - 1]) return false;
  return true;
}

TEST(RegionRaster, ResolutionFollowsTheRegionSize) {
  for (float scale : {0.01f, 1.0f, 500.0f}) {
    BrushRegion r;
    r.add_stamp({{3.0f * scale, -2.0f * scale}, 1.0f * scale, false});
    RegionRasterSettings s;
    const RegionGrid g = rasterize_region(r, s);
    ASSERT_FALSE(g.empty());
    // Smaller extent = 2 * radius over target_cells_across cells, whatever the unit.
    EXPECT_NEAR(g.cell, 2.0f * scale / float(s.target_cells_across), 1e-5f * scale);
    EXPECT_EQ(g.w, s.target_cells_across + 2);
    EXPECT_TRUE(border_empty(g));
    // Disc area in cells.
    const double expected = 3.14159265 * (s.target_cells_across / 2.0) * (s.target_cells_across / 2.0);
    EXPECT_NEAR(double(g.inside_count()), expected, 0.01 * expected);
  }
}

TEST(RegionRaster, ThinStrokesInALargeBoxAreResolvedAndTotalIsBounded) {
  BrushRegion r;
  const glm::vec2 pts[] = {{0.0f, 0.0f}, {20.0f, 20.0f}};
  r.add_stroke(pts, {}, 1.0f, 0.0f);
  RegionRasterSettings s;
  RegionGrid g = rasterize_region(r, s);
  // 22 / 96 cells across the box would give ~2.9 cells per radius; the stroke gets 8.
  EXPECT_NEAR(g.cell, 1.0f / s.min_cells_per_radius, 1e-6f);
  EXPECT_LE(std::size_t(g.w) * g.h, std::size_t(s.max_cells));
  s.max_cells = 60 * 60;  // now the cap wins
  g = rasterize_region(r, s);
  EXPECT_LE(std::size_t(g.w) * g.h, std::size_t(s.max_cells));
  EXPECT_TRUE(border_empty(g));
  EXPECT_GT(g.inside_count(), 0u);
  s.min_cell = 5.0f;
  g = rasterize_region(r, s);
  EXPECT_GE(g.cell, 5.0f);
}

TEST(RegionRaster, EraseCarvesAndLaterPaintRefills) {
  BrushRegion r;
  r.add_stamp({{0.0f, 0.0f}, 1.0f, false});
  r.add_stamp({{0.0f, 0.0f}, 0.5f, true});
  RegionRasterSettings s;
  const RegionGrid ring = rasterize_region(r, s);
  const std::size_t c = std::size_t(ring.h / 2) * ring.w + std::size_t(ring.w / 2);
  EXPECT_EQ(ring.inside[c], 0);
  r.add_stamp({{0.0f, 0.0f}, 0.2f, false});
  const RegionGrid filled = rasterize_region(r, s);
  EXPECT_EQ(filled.inside[c], 1);
  BrushRegion gone;
  gone.add_stamp({{0.0f, 0.0f}, 1.0f, false});
  gone.add_stamp({{0.0f, 0.0f}, 2.0f, true});
  EXPECT_EQ(rasterize_region(gone, s).inside_count(), 0u);
}

TEST(RegionRaster, PinholesAreFilledAndSpecksDropped) {
  BrushRegion r;
  r.add_stamp({{0.0f, 0.0f}, 1.0f, false});
  r.add_stamp({{0.3f, 0.2f}, 0.02f, true});   // a pinhole of ~3 cells
  r.add_stamp({{0.0f, 0.0f}, 0.3f, true});    // a real hole
  RegionRasterSettings s;
  const RegionGrid g = rasterize_region(r, s);
  const glm::vec2 pin = (glm::vec2(0.3f, 0.2f) - g.origin) / g.cell;
  EXPECT_EQ(g.inside[std::size_t(pin.y) * g.w + std::size_t(pin.x)], 1);
  const glm::vec2 hole = (glm::vec2(0.0f, 0.0f) - g.origin) / g.cell;
  EXPECT_EQ(g.inside[std::size_t(hole.y) * g.w + std::size_t(hole.x)], 0);

  BrushRegion specks;
  specks.add_stamp({{0.0f, 0.0f}, 1.0f, false});
  specks.add_stamp({{1.5f, 0.0f}, 0.01f, false});
  const RegionGrid sg = rasterize_region(specks, s);
  const glm::vec2 sp = (glm::vec2(1.5f, 0.0f) - sg.origin) / sg.cell;
  EXPECT_EQ(sg.inside[std::size_t(sp.y) * sg.w + std::size_t(sp.x)], 0);
}

TEST(RegionRaster, ClipRemovesWhatIsOffScreen) {
  BrushRegion r;
  r.add_stamp({{1.0f, 0.5f}, 0.3f, false});
  RegionRasterSettings s;
  s.clip = {{0.0f, 0.0f}, {1.0f, 1.0f}};
  const RegionGrid g = rasterize_region(r, s);
  ASSERT_FALSE(g.empty());
  for (int j = 0; j < g.h; ++j)
    for (int i = 0; i < g.w; ++i) {
      if (g.inside[std::size_t(j) * g.w + i]) {
        EXPECT_LE(g.cell_center(i, j).x, 1.0f);
      }
    }
  s.clip = {{5.0f, 5.0f}, {6.0f, 6.0f}};
  EXPECT_TRUE(rasterize_region(r, s).empty());
}

TEST(RegionRaster, EmptyRegionGivesEmptyGrid) {
  BrushRegion r;
  EXPECT_TRUE(rasterize_region(r, RegionRasterSettings{}).empty());
}

}  // namespace
}  // namespace bs
