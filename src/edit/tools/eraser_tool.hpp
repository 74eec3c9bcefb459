#pragma once
// The eraser (also the pen's eraser end with tools that do not carve a region): while a
// region is being painted it carves that region (the region brush's erase strokes);
// otherwise it removes the ink strokes it crosses, one undo step per contact however many
// strokes it takes. The eraser's radius is kRadius view heights; positions are normalised
// per axis, so on a wide view it is slightly elliptical: fine for whole-stroke erasing.
//
// (Erasing part of a membrane to show the inside, paper 6.1, is the expressive-rendering
// capability's; this tool does not do that yet.)
#include <cstdint>
#include <map>

#include "edit/tool.hpp"

namespace bs {

class EraserTool final : public Tool {
public:
  static constexpr float kRadius = 0.02f;

  void deselect(EditContext& ctx) override { m_contacts.clear(); }
  void pointer(EditContext& ctx, const PointerEvent& e) override;
  void overlay(const EditContext& ctx, ToolOverlay& out) const override;
  bool keeps_live_region() const override { return true; }

private:
  // Eraser contact id -> it has already taken its undo step.
  std::map<std::int32_t, bool> m_contacts;
};

}  // namespace bs
