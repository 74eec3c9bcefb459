#pragma once
// The fill tool (paper 4.2): fills a container shape with clones of sub-shapes drawn in it.
//
// While no container is chosen, a pen tap (down) picks the nearest painted shape under the
// pen as the container and opens a see-through window in its wall there: a sphere of
// kWindowRadius view heights at the tapped depth (the paper makes "a small part of the
// container" fully transparent, so the exemplar can be drawn inside it). Once it is
// chosen, pen strokes paint sub-shapes with the shared region brush, in the current
// category (the editor places them; over the container they nest in its middle plane).
// fill.run takes every other shape whose centre lies inside the container (painted cells,
// imported glTF shapes) as the exemplar and records the filling in the document (one undo
// step); the FillService derives the clones, which stream in.
#include <cstdint>
#include <span>

#include <glm/vec4.hpp>

#include "edit/tool.hpp"

namespace bs {

class FillTool final : public Tool {
public:
  static constexpr float kWindowRadius = 0.16f;  // view heights at the tapped depth
  // fill.run (the tool table lists it).
  static std::span<const ActionInfo> actions();

  void select(EditContext& ctx) override { m_container = 0; }
  void pointer(EditContext& ctx, const PointerEvent& e) override;
  bool action(EditContext& ctx, std::string_view name, const ActionValue& value) override;
  void forget_elements(EditContext& ctx) override { m_container = 0; }
  void overlay(const EditContext& ctx, ToolOverlay& out) const override;
  bool handles_eraser_end() const override { return true; }

  // The chosen container's shape id (0: none) and its window: world centre (xyz), radius (w).
  std::uint32_t container() const { return m_container; }
  glm::vec4 window() const { return m_window; }

private:
  bool run(EditContext& ctx);

  std::uint32_t m_container = 0;
  glm::vec4 m_window{0.0f};
};

}  // namespace bs
