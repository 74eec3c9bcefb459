#pragma once
// The ink pen: plain 2D strokes on the view plane (annotations), drawn over the 3D scene.
// A contact's samples (position, pressure clamped to [0, 1], non-finite pressure as 1,
// simulation time) become a stroke on `up`, one undo step each; a cancelled contact (a
// palm) leaves no ink. Several contacts draw at once.
#include <cstdint>
#include <map>

#include "edit/tool.hpp"

namespace bs {

class InkTool final : public Tool {
public:
  void deselect(EditContext& ctx) override { m_live.clear(); }
  void pointer(EditContext& ctx, const PointerEvent& e) override;
  void overlay(const EditContext& ctx, ToolOverlay& out) const override;

private:
  std::map<std::int32_t, Stroke> m_live;  // contact id -> stroke in progress
};

}  // namespace bs
