#pragma once
// Shared by the region tools (brush, fill, eraser): the live region of the region brush
// as a wash of the current category's colour.
#include "edit/edit_context.hpp"
#include "edit/region_brush.hpp"
#include "edit/tool.hpp"

namespace bs {

inline void show_live_region(const EditContext& ctx, ToolOverlay& out) {
  const RegionBrush& brush = ctx.region();
  if (!brush.has_live_region()) return;
  out.region = &brush.live_region();
  out.region_aspect = brush.aspect();
  const glm::vec4 c = category_info(ctx.category()).color;
  out.region_color = {c.r, c.g, c.b, 0.35f};
}

}  // namespace bs
