#pragma once
// The UI as data: the layout (ui/layout.json), the theme (ui/theme.json) and the icons
// (ui/icons.json), parsed and checked. Sizes are millimetres on the table; colours are
// "#rrggbb" or "#rrggbbaa" (sRGB). Icons are polylines in a unit box, y down.
//
// layout.json
//   { "format": "bio-sketch-layout", "version": 1,
//     "table_width_mm": 531.4,                 // physical width of the view (metric)
//     "min_touch_mm": 10,                      // every button must be at least this
//     "toolbox": { "margin_mm", "padding_mm", "button_mm", "gap_mm", "group_gap_mm",
//                  "corner_mm", "columns",
//                  "groups": [ { "name": "...", "buttons": [
//                      { "action": "edit.undo", "value": "", "icon": "undo" }, ... ] },
//                              { "name": "tools", "tools": true }, ... ] },
//                  a group may say which story modes it shows in: "modes": ["create"]
//                  (the default), ["play"] or both - play mode shows only what play needs;
//                  a group with "tools": true (and no "buttons") holds one button per row
//                  of the tool table (edit/tool_table.hpp), in table order, with the row's
//                  icon: the tools are listed there, not here;
//                  a button may add "swatch": "#rrggbb": a disc of that colour drawn in it
//                  (the texture tool's colours),
//     "timeline": { "height_mm", "margin_mm", "padding_mm", "button_mm", "corner_mm",
//                   "tick_min_spacing_mm", "tick_mm", "marker_mm",
//                   "default_duration_s" },
//     "hint": { "gap_mm", "padding_mm", "corner_mm", "max_line_chars", "max_lines" } }
//     (optional) the hint panel sits gap_mm above the timeline bar; its lines hold at
//     most max_line_chars characters (the kiosk guideline: 55, DESIGN.md section 5); a
//     longer hint than max_lines lines ends in an ellipsis
// theme.json
//   { "format": "bio-sketch-theme", "version": 1,
//     "colors": { name: "#rrggbb[aa]", ... }, "line_mm": { name: mm, ... },
//     "cap_height_mm": { name: mm, ... } }
//   colour names: panel panel_border button button_border button_active button_pressed
//                 button_disabled icon icon_active icon_disabled track tick event_marker
//                 time_marker progress text hint_panel
//   line names: border icon track tick marker time_marker
//   cap height names (the height of the text's capital letters): hint
// icons.json
//   { "format": "bio-sketch-icons", "version": 1,
//     "icons": { name: [ {"line": [[x,y],...], "closed": false} | {"circle": [cx,cy,r]} ] } }
#include <expected>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "edit/tool_table.hpp"
#include "input/actions.hpp"

namespace bs::ui {

struct ButtonSpec {
  std::string action;
  std::string value;
  std::string icon;
  std::optional<glm::vec4> swatch;  // display-encoded colour shown in the button
};

struct GroupSpec {
  std::string name;
  std::vector<ButtonSpec> buttons;
  // The story modes it shows in ("modes": ["create", "play"]; default creation only).
  bool in_create = true;
  bool in_play = false;
};

struct ToolboxSpec {
  float margin_mm = 5.0f, padding_mm = 2.5f, button_mm = 13.0f, gap_mm = 2.0f, group_gap_mm = 4.0f;
  float corner_mm = 2.5f;
  int columns = 2;
  std::vector<GroupSpec> groups;
};

struct TimelineSpec {
  float height_mm = 17.0f, margin_mm = 5.0f, padding_mm = 2.0f, button_mm = 13.0f, corner_mm = 2.5f;
  float tick_min_spacing_mm = 14.0f, tick_mm = 2.5f, marker_mm = 3.5f;
  double default_duration_s = 10.0;
};

struct HintSpec {
  float gap_mm = 3.0f, padding_mm = 3.0f, corner_mm = 2.5f;
  int max_line_chars = 55;
  int max_lines = 3;
};

struct LayoutSpec {
  float table_width_mm = 531.4f;
  float min_touch_mm = 10.0f;
  ToolboxSpec toolbox;
  TimelineSpec timeline;
  HintSpec hint;
};

struct ThemeSpec {
  std::map<std::string, glm::vec4, std::less<>> colors;
  std::map<std::string, float, std::less<>> line_mm;
  std::map<std::string, float, std::less<>> cap_height_mm;
  glm::vec4 color(std::string_view name) const;  // magenta when missing (visible, not fatal)
  float line(std::string_view name) const;       // 0.5 mm when missing
  float cap_height(std::string_view name) const;  // 4 mm when missing
};

struct IconPolyline {
  std::vector<glm::vec2> points;  // unit box [0,1]^2, y down
  bool closed = false;
};
using IconSet = std::map<std::string, std::vector<IconPolyline>, std::less<>>;

// `origin` names the file in messages ("ui/layout.json"). Reading is strict (unknown
// fields, wrong types and values out of range are refused; theme colour and line names
// and icon names are open) and goes through core/json_reader.hpp, so errors read
// "<origin>: <place>: <reason>", e.g.
// "ui/layout.json: toolbox.groups[1].buttons[2].action: "tool.x" is not a known action".
// A layout's buttons are checked against `actions`, and its tools group is made from `tools`.
std::expected<LayoutSpec, std::string> parse_layout(std::string_view json_text, std::string_view origin,
                                                    const ToolTable& tools, const ActionRegistry& actions);
std::expected<ThemeSpec, std::string> parse_theme(std::string_view json_text, std::string_view origin);
std::expected<IconSet, std::string> parse_icons(std::string_view json_text, std::string_view origin);

// The copies of ui/layout.json, theme.json and icons.json built into the binary (the
// layout with the builtin tools, and with any other tool table).
const LayoutSpec& builtin_layout();
LayoutSpec builtin_layout(const ToolTable& tools, const ActionRegistry& actions);
const ThemeSpec& builtin_theme();
const IconSet& builtin_icons();

}  // namespace bs::ui
