#pragma once
// A region being painted with the brush, drawn in screen space over everything but the UI:
// a translucent wash of one colour with a thin darker edge (render/region_preview.hpp).
// The stamps are the region's own record (sketch/brush_region.hpp): paint stamps add, erase
// stamps carve, the last stamp covering a point decides.
#include <span>

#include <glm/vec4.hpp>

#include "sketch/brush_region.hpp"

namespace bs::draw {

struct RegionWash {
  // In order; centres and radii in view-height units (u = x_norm * aspect, v = y_norm,
  // origin top left). Empty: no wash.
  std::span<const BrushStamp> stamps{};
  float aspect = 0.0f;                        // the view's width / height they were recorded with; <= 0: the frame's
  glm::vec4 color{0.8f, 0.3f, 0.3f, 0.35f};  // linear RGB, a = wash opacity
};

}  // namespace bs::draw
