#pragma once
// The Editor applies input to the Document: the tool state machine, commands and undo.
// It is GL-free so that a replayed trace can be checked in the core alone: feed it the
// same events at the same simulation steps and it reaches the same document, bit for bit.
//
// Input contract:
//  - pointer events are canvas input, already past palm rejection and UI routing;
//  - action events come from UI controls or a trace (names in input/actions.hpp);
//  - step() is called once per fixed simulation step (core/sim_clock.hpp), after the
//    events of that step.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "input/pointer_event.hpp"
#include "scene/camera.hpp"
#include "scene/document.hpp"
#include "scene/shape.hpp"

namespace bs {

enum class Tool { ink, brush, eraser, texture, arrow, flow, gradient, cut, cells, navigate };

const char* tool_name(Tool t);                          // "ink", "brush", ...
std::optional<Tool> tool_from_action(std::string_view action);  // "tool.ink" -> Tool::ink
bool tool_is_implemented(Tool t);

class Editor {
public:
  Editor();

  void apply(const PointerEvent& e);
  // Returns false (and logs) for an action that is known but does nothing yet, or whose
  // value is unusable; the event is otherwise ignored, never fatal.
  bool apply(const ActionEvent& a);
  // camera.* actions; false for a value that is not usable.
  bool apply_camera(const ActionEvent& a);
  void step(double dt);

  const Document& document() const { return m_doc; }
  // Strokes being drawn right now (one per pen/mouse contact), for the renderer.
  std::vector<Stroke> live_strokes() const;

  Tool tool() const { return m_tool; }
  const Camera& camera() const { return m_camera; }
  void set_view_aspect(float aspect);
  ShapeCategory category() const { return m_category; }
  bool playing() const { return m_playing; }
  double play_time() const { return m_play_time; }
  std::size_t undo_depth() const { return m_undo.size(); }
  std::size_t redo_depth() const { return m_redo.size(); }

  // The eraser's radius as a fraction of the view height.
  static constexpr float kEraserRadius = 0.02f;
  static constexpr std::size_t kUndoLimit = 200;

private:
  void begin_edit();  // snapshot for undo before a change
  // Removes the ink strokes under the eraser; returns how many.
  std::size_t erase_at(glm::vec2 pos, bool snapshot_first);

  Document m_doc;
  Tool m_tool = Tool::ink;
  std::map<std::int32_t, Stroke> m_live;    // contact id -> stroke in progress
  std::map<std::int32_t, bool> m_erasing;   // eraser contact id -> it has already taken its undo snapshot
  std::vector<Document> m_undo, m_redo;     // snapshots of user input (small: no geometry)
  Camera m_camera;
  ShapeCategory m_category = ShapeCategory::vessel;
  bool m_playing = false;
  double m_play_time = 0.0;
};

}  // namespace bs
