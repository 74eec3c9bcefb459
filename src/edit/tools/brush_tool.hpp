#pragma once
// The brush tool (paper 4): paints a region with the shared region brush
// (edit/region_brush.hpp: pressure widens it, the eraser end carves it); when the region
// commits (a pause, or shape.commit) the editor places it in 3D as a new shape of the
// current category or as a part that extends the shape under it (edit/shape_placement.hpp).
#include "edit/tool.hpp"

namespace bs {

class BrushTool final : public Tool {
public:
  void pointer(EditContext& ctx, const PointerEvent& e) override;
  void overlay(const EditContext& ctx, ToolOverlay& out) const override;
  bool handles_eraser_end() const override { return true; }
  bool keeps_live_region() const override { return true; }
};

}  // namespace bs
