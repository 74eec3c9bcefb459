#pragma once
// The arrow tool (paper 5.1): a stroke that starts on an element is that element's
// trajectory. The stroke is sampled by drawing time, so the speed of the gesture is the
// speed of the motion; each sample's view position is taken to the plane through the
// element's centre facing the view, so the element keeps its depth. The displacement is
// inserted on the timeline from the playhead (attached to the event there, if the playhead
// is on one, so it moves with the event); a second arrow on the same element continues
// after the first one ends. While editing, trajectories show as arrows (edit/arrow_drawing.hpp).
//
// A stroke that starts on no element is refused with a hint. A tap (shorter than kTapMove
// view widths and kTapSeconds) on an element switches its random motion on or off (for a
// shape and its clones alike); a tap on an arrow selects it (drawn highlighted), and
// arrow.delete or the pen's eraser end over it removes it. One undo step per arrow, tap or
// removal.
#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "edit/tool.hpp"
#include "model/story.hpp"

namespace bs {

class ArrowTool final : public Tool {
public:
  static constexpr float kTapMove = 0.01f;     // view widths
  static constexpr double kTapSeconds = 0.35;
  static constexpr float kPickDistance = 0.015f;  // view widths from an arrow's path
  // arrow.delete (the tool table lists it).
  static std::span<const ActionInfo> actions();

  void deselect(EditContext& ctx) override;
  void pointer(EditContext& ctx, const PointerEvent& e) override;
  bool action(EditContext& ctx, std::string_view name, const ActionValue& value) override;
  void forget_elements(EditContext& ctx) override { m_selected = 0; }
  void overlay(const EditContext& ctx, ToolOverlay& out) const override;
  bool handles_eraser_end() const override { return true; }

  std::uint32_t selected() const { return m_selected; }

private:
  struct Stroke {
    ElementRef element;
    glm::vec3 centre{0.0f};   // the element's centre when the stroke started (world)
    std::vector<std::pair<glm::vec2, double>> samples;  // view position, simulation time
  };
  void finish(EditContext& ctx, const Stroke& s);
  std::uint32_t arrow_at(const EditContext& ctx, glm::vec2 pos) const;

  std::map<std::int32_t, Stroke> m_strokes;  // contact id -> stroke in progress
  std::map<std::int32_t, bool> m_erasing;    // eraser contact -> it took its undo step
  std::uint32_t m_selected = 0;              // trajectory id (0: none)
};

}  // namespace bs
