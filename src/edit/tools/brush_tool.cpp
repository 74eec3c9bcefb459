#include "edit/tools/brush_tool.hpp"

#include "edit/tools/region_overlay.hpp"

namespace bs {

void BrushTool::pointer(EditContext& ctx, const PointerEvent& e) { ctx.edit_region().apply(e); }

void BrushTool::overlay(const EditContext& ctx, ToolOverlay& out) const { show_live_region(ctx, out); }

}  // namespace bs
