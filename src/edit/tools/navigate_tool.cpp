#include "edit/tools/navigate_tool.hpp"

#include "edit/edit_context.hpp"

namespace bs {

void NavigateTool::pointer(EditContext& ctx, const PointerEvent& e) {
  m_drag.apply(ctx.edit_camera(), e, ctx.camera().aspect);
}

}  // namespace bs
