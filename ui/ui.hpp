#pragma once
// Touch widgets of the kiosk: the toolbox on the left (one button per tool, undo / redo /
// clear, the category picker), the timeline bar at the bottom (play/pause, a track
// with time ticks, event markers and the current time marker) and the hint (a line or
// two of text in a rounded panel centred above the timeline bar). GL-free: it turns
// pointer events into ActionEvents and produces a DrawList the renderer draws.
//
// Everything is laid out from data (ui/layout.json, ui/theme.json, ui/icons.json; see
// ui/ui_spec.hpp) in millimetres, converted with px_per_mm. The default metric treats
// the view as the kiosk's table, whatever its pixel count: px_per_mm =
// width_px / table_width_mm (531.4 mm, a 24" 16:9 panel). When the toolbox does not fit
// the height, it gets more columns; buttons never shrink below min_touch_mm.
//
// Input: a `down` inside a widget (a button, a panel, the timeline bar) starts a UI
// capture for that pointer id: its moves and its up/cancel belong to the UI too
// (wants() says so), so a finger that slides off a button never draws on the canvas.
//   button:  the action fires on `up` inside the same button (slide off to abort);
//            disabled (unimplemented) tools swallow the tap and fire nothing.
//   track:   down and every move fire "timeline.seek" with the time under the finger
//            (scrubbing the playhead);
//   marker:  an event marker (a down within a touch target's half width of it): released
//            without moving fires "timeline.goto_event <id>"; dragged further than
//            kMarkerDragMm, it follows the finger and fires "timeline.move_event "<id> <t>""
//            when released (in creation mode only; in play mode it is a tap);
//   event:   the timeline's event button adds an event at the playhead
//            ("timeline.add_event"), or removes the one there ("timeline.remove_event <id>");
//            creation mode only.
// The toolbox shows the groups of the current mode (GroupSpec::modes): in play mode only
// what play needs.
//   hint:    passive: touches on it go through to the canvas (a hint that comes and goes
//            must not change where a stroke lands).
// Several pointers may be captured at once (multi-touch).
//
// Text (ui/text.hpp) is laid out by a TextEngine the Ui makes on the first non-empty
// hint, so a Ui that shows no text never looks for a font. Without a font the hint is
// not shown at all (no empty panel) and everything else works as before.
#include <cstdint>
#include <expected>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "edit/action_vocabulary.hpp"
#include "edit/tool_table.hpp"
#include "input/pointer_event.hpp"
#include "draw/overlay_list.hpp"
#include "ui/text.hpp"
#include "ui/ui_spec.hpp"

namespace bs::ui {

struct UiState {
  std::string active_tool;       // action name, e.g. "tool.ink"
  std::string category;          // e.g. "vessel"
  bool playing = false;
  double time = 0.0;             // seconds
  double duration = 0.0;         // seconds; <= 0 uses the layout's default_duration_s
  struct EventMarker {
    std::uint32_t id = 0;
    double time = 0.0;  // seconds
    bool operator==(const EventMarker&) const = default;
  };
  std::vector<EventMarker> events;
  bool play_mode = false;        // the story's play mode: editing widgets hidden
  // Tool actions that do something; other tool.* buttons are shown greyed. Empty means
  // every tool is available.
  std::vector<std::string> implemented_tools;
  // A long computation in progress (meshing, synthesis), shown as a bar; nullopt: none.
  std::optional<float> progress;
  // A short instruction shown above the timeline ("Start the arrow on a cell"), UTF-8;
  // empty: none. Wrapped to the layout's max_line_chars (55) and the space beside the
  // toolbox; past the layout's max_lines (3) it ends in an ellipsis.
  std::string hint;
  bool operator==(const UiState&) const = default;
};

// Where the hint is drawn (all zero when none is shown).
struct HintView {
  bool shown = false;
  glm::vec2 min{0.0f}, max{0.0f};            // the panel, px
  glm::vec2 text_min{0.0f}, text_max{0.0f};  // the text block inside it, px
  std::shared_ptr<const TextLayout> text;     // its layout (quads relative to text_min)
};

struct ButtonView {
  std::string action;
  std::string value;
  std::string icon;
  std::optional<glm::vec4> swatch;  // a colour disc drawn in the button
  glm::vec2 min{0.0f}, max{0.0f};  // hit rect, px
  bool enabled = true;
  bool active = false;
};

class Ui {
public:
  // The built-in layout (its tools group made from `tools`), theme and icons; buttons are
  // checked against `actions`. Both must outlive the Ui.
  explicit Ui(const ToolTable& tools = builtin_tools(), const ActionRegistry& actions = builtin_actions());

  // Replaces the layout and theme by these files (icons stay built in). On failure
  // nothing changes, and the message names the file and the reason.
  std::expected<void, std::string> load(const std::string& layout_path, const std::string& theme_path);

  void layout(glm::ivec2 view_px);
  // Overrides the table metric (e.g. a display that reports its real size); <= 0 restores it.
  void set_px_per_mm(float px_per_mm);
  float px_per_mm() const { return m_px_per_mm; }
  // Whether the toolbox and the timeline fit the view without overlapping.
  bool fits() const { return m_fits; }
  // Where the text engine looks for its font (the default: DejaVu Sans through
  // fontconfig, then fixed paths); the engine is remade on the next text.
  void set_font(const FontLookup& lookup);

  bool wants(const PointerEvent& e);
  std::optional<ActionEvent> handle(const PointerEvent& e);

  void set_state(const UiState& state);
  const UiState& state() const { return m_state; }
  const DrawList& draw_list();

  // Geometry, for tests and for tools that must avoid the widgets.
  const std::vector<ButtonView>& buttons() const { return m_buttons; }
  const ButtonView& play_button() const { return m_play; }
  // The event button (hidden - zero size - in play mode).
  const ButtonView& event_button() const { return m_event; }
  static constexpr float kMarkerDragMm = 2.0f;
  glm::vec2 track_min() const { return m_track_min; }
  glm::vec2 track_max() const { return m_track_max; }
  double time_at(float x_px) const;  // seconds at a track x position
  float x_at(double seconds) const;  // track x position of a time
  double duration() const;
  const HintView& hint() const { return m_hint; }
  // The text engine, once a text has been laid out (null before).
  const TextEngine* text_engine() const { return m_text.get(); }

private:
  enum class Target : std::uint8_t { none, button, play, event, track, marker, panel };
  struct Capture {
    std::int32_t id = 0;
    Target target = Target::none;
    int button = -1;        // button index; for a marker, its index in the state's events
    bool inside = false;
    float start_x = 0.0f;   // marker drags: where the finger went down, px
    float x = 0.0f;         // and where it is now
    bool dragging = false;
  };

  void relayout();
  void layout_hint();
  void rebuild_draw_list();
  Target hit(glm::vec2 px, int& button) const;
  // The event marker under px on the track (index into the state's events), or -1.
  int marker_at(glm::vec2 px) const;
  // The state's event at the playhead, or null.
  const UiState::EventMarker* event_at_playhead() const;
  Capture* find_capture(std::int32_t id);
  ActionEvent seek_event(glm::vec2 px, double time) const;
  void add_icon(const std::string& name, glm::vec2 min, glm::vec2 max, glm::vec4 color, float width);

  const ToolTable* m_tools;
  const ActionRegistry* m_actions;
  LayoutSpec m_layout;
  ThemeSpec m_theme;
  IconSet m_icons;
  glm::ivec2 m_view{1280, 800};
  float m_px_per_mm_override = 0.0f;
  float m_px_per_mm = 1.0f;
  bool m_fits = true;
  UiState m_state;

  std::vector<ButtonView> m_buttons;
  ButtonView m_play;
  ButtonView m_event;
  bool m_laid_out_play_mode = false;  // which mode's groups the toolbox holds
  glm::vec2 m_toolbox_min{0.0f}, m_toolbox_max{0.0f};
  glm::vec2 m_bar_min{0.0f}, m_bar_max{0.0f};
  glm::vec2 m_track_min{0.0f}, m_track_max{0.0f};
  HintView m_hint;
  FontLookup m_font_lookup;
  std::unique_ptr<TextEngine> m_text;

  std::vector<Capture> m_captures;
  DrawList m_draw;
  bool m_dirty = true;
};

}  // namespace bs::ui
