#pragma once
// The interface every tool implements (one file pair in edit/tools/ and one row of the tool
// table, edit/tool_table.hpp). The editor knows no tool: it routes canvas input to the
// selected one, a tool's own actions to that tool (selected or not), steps them all, and
// asks the selected one what it draws. A tool changes the document only through its
// EditContext, which records the undo step, stamps revisions and syncs derived data.
//
// Contract, per handler:
//   select / deselect  the tool becomes / stops being the selected one (also when it is
//                      picked again: deselect then select, so a re-pick starts afresh);
//   pointer            a pen or mouse event for the canvas, primary button (touch never
//                      reaches tools: fingers navigate; right and middle drags navigate
//                      with any tool; in play mode nothing reaches tools). Positions are
//                      finite. The pen's eraser end goes to the eraser tool unless the
//                      selected tool handles_eraser_end();
//   action             one of the actions listed in this tool's row, value validated and
//                      parsed by the registry; false when it could not be done (logged);
//   step               once per fixed simulation step, for every tool, selected or not
//                      (an animation a tool started outlives its selection);
//   forget_elements    the document was loaded or cleared: forget the elements the tool
//                      was working on (after undo and redo, check ids before use instead);
//   overlay            what the tool draws over the scene while selected.
#include <cstdint>
#include <string_view>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "input/actions.hpp"
#include "input/pointer_event.hpp"
#include "sketch/brush_region.hpp"
#include "sketch/stroke.hpp"
#include "synth/exemplar.hpp"

namespace bs {

class EditContext;

// What a tool draws over the scene (no tool type is visible past this struct: the frame
// builder copies these into the renderer's generic draw lists).
struct ToolOverlay {
  // Strokes being drawn right now, in normalised view coordinates (drawn like ink).
  std::vector<Stroke> live_ink;
  // A region being painted: stamps in view-height units (edit/region_brush.hpp), washed in
  // `region_color` (linear RGB, a = wash opacity). Null: none. Valid until the next event.
  const BrushRegion* region = nullptr;
  float region_aspect = 0.0f;
  glm::vec4 region_color{0.0f};
  // Flat 3D guides (the texture tool's exemplar frame): strokes in their own coordinates,
  // taken to world by `to_world`, drawn once like an exemplar being sketched.
  struct Guide {
    std::uint32_t id = 0;        // unique among guides
    std::uint64_t revision = 0;  // changes whenever `strokes` or `to_world` do
    std::vector<synth::Stroke3D> strokes;
    glm::mat4 to_world{1.0f};
  };
  std::vector<Guide> guides;
  // Shapes drawn differently while the tool works on them (the fill tool's container).
  struct Emphasis {
    std::uint32_t shape = 0;
    bool highlighted = false;
    glm::vec4 window{0.0f};  // see-through window: world centre (xyz), radius (w); w <= 0: none
  };
  std::vector<Emphasis> emphasis;
};

class Tool {
public:
  virtual ~Tool() = default;
  virtual void select(EditContext& ctx) {}
  virtual void deselect(EditContext& ctx) {}
  virtual void pointer(EditContext& ctx, const PointerEvent& e) = 0;
  virtual bool action(EditContext& ctx, std::string_view name, const ActionValue& value) { return false; }
  virtual void step(EditContext& ctx, double now, double dt) {}
  virtual void forget_elements(EditContext& ctx) {}
  virtual void overlay(const EditContext& ctx, ToolOverlay& out) const {}
  // The pen's eraser end is handled by this tool (the region tools carve their region);
  // otherwise the eraser tool takes those contacts.
  virtual bool handles_eraser_end() const { return false; }
  // A region being painted (the shared region brush) survives switching to this tool
  // (the brush continues it, the eraser carves it); any other tool commits it first.
  virtual bool keeps_live_region() const { return false; }
};

}  // namespace bs
