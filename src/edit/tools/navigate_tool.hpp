#pragma once
// The navigate tool: for desks with a mouse or a pen tablet and no touchscreen, pointer
// drags move the camera instead of drawing (edit/camera_drag.hpp: a drag orbits; Shift or
// both buttons pan). The wheel zooms with any tool (camera.zoom from the platform layer).
#include "edit/camera_drag.hpp"
#include "edit/tool.hpp"

namespace bs {

class NavigateTool final : public Tool {
public:
  void deselect(EditContext& ctx) override { m_drag.clear(); }
  void pointer(EditContext& ctx, const PointerEvent& e) override;
  // The eraser end navigates too: on this tool there is nothing to erase.
  bool handles_eraser_end() const override { return true; }

private:
  CameraDrag m_drag;
};

}  // namespace bs
