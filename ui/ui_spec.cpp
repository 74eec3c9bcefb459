#include "ui/ui_spec.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>

#include "core/json_reader.hpp"
#include "core/number_text.hpp"
#include "edit/action_vocabulary.hpp"
#include "input/actions.hpp"
#include "ui/embedded_ui.hpp"

namespace bs::ui {
namespace {

// Hand-written files: caps far above any real layout, so a broken file is refused rather
// than laid out.
constexpr std::size_t kMaxGroups = 32;
constexpr std::size_t kMaxButtonsPerGroup = 64;
constexpr std::size_t kMaxIconItems = 64;
constexpr std::size_t kMaxIconPoints = 1024;

// The header every UI file starts with.
void check_header(const JsonCursor& root, std::string_view format) {
  const JsonCursor fmt = root.at("format");
  if (fmt.string() != format) fmt.fail("expected \"" + std::string(format) + "\", got " + describe_json(fmt.value()));
  const JsonCursor version = root.at("version");
  if (const std::int64_t v = version.integer(INT64_MIN, INT64_MAX); v != 1)
    version.fail("version " + std::to_string(v) + " is not supported (this build reads version 1)");
}

// An optional length in millimetres.
float mm(const JsonCursor& obj, std::string_view key, float fallback, float lo, float hi) {
  const auto v = obj.find(key);
  return v ? v->float_in(lo, hi) : fallback;
}

void check_at_least(const JsonCursor& obj, std::string_view key, float value, float min, std::string_view min_name) {
  if (value < min)
    obj.fail_at(key, format_float(value) + " is smaller than " + std::string(min_name) + " (" + format_float(min) + ")");
}

std::optional<glm::vec4> parse_color(std::string_view s) {
  if ((s.size() != 7 && s.size() != 9) || s[0] != '#') return std::nullopt;
  glm::vec4 c{0.0f, 0.0f, 0.0f, 1.0f};
  for (std::size_t i = 0; i < (s.size() - 1) / 2; ++i) {
    unsigned v = 0;
    for (int k = 0; k < 2; ++k) {
      const char ch = s[1 + 2 * i + k];
      v *= 16;
      if (ch >= '0' && ch <= '9') v += unsigned(ch - '0');
      else if (ch >= 'a' && ch <= 'f') v += unsigned(ch - 'a' + 10);
      else if (ch >= 'A' && ch <= 'F') v += unsigned(ch - 'A' + 10);
      else return std::nullopt;
    }
    c[int(i)] = float(v) / 255.0f;
  }
  return c;
}

glm::vec4 color_at(const JsonCursor& v) {
  if (v.value().is_string())
    if (auto c = parse_color(v.string())) return *c;
  v.fail("expected a colour \"#rrggbb\" or \"#rrggbbaa\", got " + describe_json(v.value()));
}

// Icon coordinates: the unit box, with room for strokes that reach a little past it.
float icon_coordinate(const JsonCursor& v) { return v.float_in(-0.5f, 1.5f); }

glm::vec2 icon_point(const JsonCursor& v) {
  v.array(2, 2, "[x, y]");
  return {icon_coordinate(v.at(std::size_t(0))), icon_coordinate(v.at(std::size_t(1)))};
}

ButtonSpec read_button(const JsonCursor& b, const ActionRegistry& actions) {
  b.allow_only({"action", "value", "icon", "swatch"}, "unknown field for a button");
  ButtonSpec btn;
  const JsonCursor action = b.at("action");
  btn.action = action.string();
  if (auto value = b.find("value")) btn.value = value->string();
  btn.icon = b.at("icon").string();
  if (auto swatch = b.find("swatch")) btn.swatch = color_at(*swatch);
  const ActionInfo* info = actions.find(btn.action);
  if (!info) action.fail(quoted_excerpt(btn.action) + " is not a known action (docs/actions.md)");
  if (auto ok = validate_action_value(*info, btn.value); !ok) b.fail_at("value", btn.action + ": " + ok.error());
  return btn;
}

ToolboxSpec read_toolbox(const JsonCursor& tb, float min_touch_mm, const ToolTable& tools,
                         const ActionRegistry& actions) {
  tb.allow_only({"margin_mm", "padding_mm", "button_mm", "gap_mm", "group_gap_mm", "corner_mm", "columns", "groups"},
                "unknown field for the toolbox");
  ToolboxSpec t;
  t.margin_mm = mm(tb, "margin_mm", t.margin_mm, 0.0f, 100.0f);
  t.padding_mm = mm(tb, "padding_mm", t.padding_mm, 0.0f, 50.0f);
  t.button_mm = mm(tb, "button_mm", t.button_mm, 1.0f, 100.0f);
  t.gap_mm = mm(tb, "gap_mm", t.gap_mm, 0.0f, 50.0f);
  t.group_gap_mm = mm(tb, "group_gap_mm", t.group_gap_mm, 0.0f, 100.0f);
  t.corner_mm = mm(tb, "corner_mm", t.corner_mm, 0.0f, 50.0f);
  if (auto columns = tb.find("columns")) t.columns = int(columns->integer(1, 8));
  check_at_least(tb, "button_mm", t.button_mm, min_touch_mm, "min_touch_mm");
  const JsonCursor groups = tb.at("groups");
  const std::size_t n = groups.array(1, kMaxGroups);
  for (std::size_t g = 0; g < n; ++g) {
    const JsonCursor group = groups.at(g);
    group.allow_only({"name", "modes", "tools", "buttons"}, "unknown field for a button group");
    GroupSpec spec;
    if (auto name = group.find("name")) spec.name = name->string();
    if (auto modes = group.find("modes")) {
      const std::size_t k = modes->array(1, 2, "the story modes it shows in: [\"create\"], [\"play\"] or both");
      spec.in_create = spec.in_play = false;
      for (std::size_t i = 0; i < k; ++i)
        (modes->at(i).one_of({"create", "play"}) == 0 ? spec.in_create : spec.in_play) = true;
    }
    if (auto tools_group = group.find("tools")) {
      // The tools are listed once, in the tool table: this group holds one button per row.
      if (!tools_group->boolean()) tools_group->fail("expected true (a group of the tool table's tools)");
      if (group.has("buttons")) group.fail_at("buttons", "a tools group lists no buttons: they come from the tool table");
      if (tools.rows().empty()) tools_group->fail("the tool table is empty");
      for (const ToolInfo& row : tools.rows())
        spec.buttons.push_back({"tool." + std::string(row.name), "", std::string(row.icon), std::nullopt});
      t.groups.push_back(std::move(spec));
      continue;
    }
    const JsonCursor buttons = group.at("buttons");
    const std::size_t m = buttons.array(1, kMaxButtonsPerGroup);
    for (std::size_t b = 0; b < m; ++b) spec.buttons.push_back(read_button(buttons.at(b), actions));
    t.groups.push_back(std::move(spec));
  }
  return t;
}

TimelineSpec read_timeline(const JsonCursor& tl, float min_touch_mm) {
  tl.allow_only({"height_mm", "margin_mm", "padding_mm", "button_mm", "corner_mm", "tick_min_spacing_mm", "tick_mm",
                 "marker_mm", "default_duration_s"},
                "unknown field for the timeline");
  TimelineSpec l;
  l.height_mm = mm(tl, "height_mm", l.height_mm, 5.0f, 100.0f);
  l.margin_mm = mm(tl, "margin_mm", l.margin_mm, 0.0f, 100.0f);
  l.padding_mm = mm(tl, "padding_mm", l.padding_mm, 0.0f, 50.0f);
  l.button_mm = mm(tl, "button_mm", l.button_mm, 1.0f, 100.0f);
  l.corner_mm = mm(tl, "corner_mm", l.corner_mm, 0.0f, 50.0f);
  l.tick_min_spacing_mm = mm(tl, "tick_min_spacing_mm", l.tick_min_spacing_mm, 1.0f, 200.0f);
  l.tick_mm = mm(tl, "tick_mm", l.tick_mm, 0.0f, 50.0f);
  l.marker_mm = mm(tl, "marker_mm", l.marker_mm, 0.0f, 50.0f);
  if (auto d = tl.find("default_duration_s")) l.default_duration_s = d->number_in(0.1, 86400.0);
  check_at_least(tl, "button_mm", l.button_mm, min_touch_mm, "min_touch_mm");
  check_at_least(tl, "height_mm", l.height_mm, min_touch_mm, "min_touch_mm");
  if (l.button_mm > l.height_mm)
    tl.fail_at("button_mm", format_float(l.button_mm) + " is larger than height_mm (" + format_float(l.height_mm) + ")");
  return l;
}

std::vector<IconPolyline> read_icon(const JsonCursor& icon) {
  std::vector<IconPolyline> lines;
  const std::size_t n = icon.array(0, kMaxIconItems);
  for (std::size_t k = 0; k < n; ++k) {
    const JsonCursor item = icon.at(k);
    IconPolyline line;
    if (item.value().is_object() && item.has("line")) {
      item.allow_only({"line", "closed"}, "unknown field for a line (it has line, closed)");
      const JsonCursor points = item.at("line");
      const std::size_t m = points.array(1, kMaxIconPoints);
      for (std::size_t q = 0; q < m; ++q) line.points.push_back(icon_point(points.at(q)));
      if (auto closed = item.find("closed")) line.closed = closed->boolean();
    } else if (item.value().is_object() && item.has("circle")) {
      item.allow_only({"circle"}, "unknown field for a circle (it has circle)");
      const JsonCursor c = item.at("circle");
      c.array(3, 3, "[cx, cy, r]");
      const glm::vec2 centre{icon_coordinate(c.at(std::size_t(0))), icon_coordinate(c.at(std::size_t(1)))};
      const JsonCursor radius = c.at(std::size_t(2));
      const float r = radius.to_float();
      if (!(r > 0.0f && r <= 1.0f)) radius.fail(format_float(r) + " is outside (0,1]");
      constexpr int kSegments = 32;
      for (int s = 0; s < kSegments; ++s) {
        const float a = 2.0f * std::numbers::pi_v<float> * float(s) / kSegments;
        line.points.push_back(centre + r * glm::vec2(std::cos(a), std::sin(a)));
      }
      line.closed = true;
    } else {
      item.fail("expected {\"line\": [...]} or {\"circle\": [cx, cy, r]}, got " + describe_json(item.value()));
    }
    lines.push_back(std::move(line));
  }
  return lines;
}

// Parses `text` and reads it with `read`; the first problem as "origin: place: reason".
template <class T, class F>
std::expected<T, std::string> read_spec(std::string_view text, std::string_view origin, F&& read) {
  auto parsed = parse_json_object(text, origin);
  if (!parsed) return std::unexpected(parsed.error().message());
  auto spec = read_json_guarded<T>(origin, [&] { return read(JsonCursor(parsed->root)); });
  if (!spec) return std::unexpected(spec.error().message());
  return std::move(*spec);
}

}  // namespace

glm::vec4 ThemeSpec::color(std::string_view name) const {
  auto it = colors.find(name);
  return it == colors.end() ? glm::vec4(1.0f, 0.0f, 1.0f, 1.0f) : it->second;
}

float ThemeSpec::line(std::string_view name) const {
  auto it = line_mm.find(name);
  return it == line_mm.end() ? 0.5f : it->second;
}

float ThemeSpec::cap_height(std::string_view name) const {
  auto it = cap_height_mm.find(name);
  return it == cap_height_mm.end() ? 4.0f : it->second;
}

std::expected<LayoutSpec, std::string> parse_layout(std::string_view text, std::string_view origin,
                                                    const ToolTable& tools, const ActionRegistry& actions) {
  return read_spec<LayoutSpec>(text, origin, [&](const JsonCursor& root) {
    check_header(root, "bio-sketch-layout");
    root.allow_only({"format", "version", "table_width_mm", "min_touch_mm", "toolbox", "timeline", "hint"},
                    "unknown field for a layout");
    LayoutSpec spec;
    spec.table_width_mm = mm(root, "table_width_mm", spec.table_width_mm, 50.0f, 5000.0f);
    spec.min_touch_mm = mm(root, "min_touch_mm", spec.min_touch_mm, 1.0f, 50.0f);
    spec.toolbox = read_toolbox(root.at("toolbox"), spec.min_touch_mm, tools, actions);
    spec.timeline = read_timeline(root.at("timeline"), spec.min_touch_mm);
    if (auto h = root.find("hint")) {
      h->allow_only({"gap_mm", "padding_mm", "corner_mm", "max_line_chars", "max_lines"}, "unknown field for the hint");
      HintSpec& t = spec.hint;
      t.gap_mm = mm(*h, "gap_mm", t.gap_mm, 0.0f, 100.0f);
      t.padding_mm = mm(*h, "padding_mm", t.padding_mm, 0.0f, 50.0f);
      t.corner_mm = mm(*h, "corner_mm", t.corner_mm, 0.0f, 50.0f);
      t.max_line_chars = int(mm(*h, "max_line_chars", float(t.max_line_chars), 10.0f, 500.0f));
      t.max_lines = int(mm(*h, "max_lines", float(t.max_lines), 1.0f, 20.0f));
    }
    return spec;
  });
}

std::expected<ThemeSpec, std::string> parse_theme(std::string_view text, std::string_view origin) {
  return read_spec<ThemeSpec>(text, origin, [](const JsonCursor& root) {
    check_header(root, "bio-sketch-theme");
    root.allow_only({"format", "version", "colors", "line_mm", "cap_height_mm"}, "unknown field for a theme");
    ThemeSpec spec;
    // Names are open: a theme may carry colours a newer build draws with.
    root.at("colors").for_each_member(
        [&](const std::string& name, const JsonCursor& c) { spec.colors[name] = color_at(c); });
    if (auto lines = root.find("line_mm"))
      lines->for_each_member(
          [&](const std::string& name, const JsonCursor& v) { spec.line_mm[name] = v.float_in(0.01f, 20.0f); });
    if (auto caps = root.find("cap_height_mm"))
      caps->for_each_member(
          [&](const std::string& name, const JsonCursor& v) { spec.cap_height_mm[name] = v.float_in(0.5f, 100.0f); });
    return spec;
  });
}

std::expected<IconSet, std::string> parse_icons(std::string_view text, std::string_view origin) {
  return read_spec<IconSet>(text, origin, [](const JsonCursor& root) {
    check_header(root, "bio-sketch-icons");
    root.allow_only({"format", "version", "icons"}, "unknown field for an icon set");
    IconSet set;
    root.at("icons").for_each_member(
        [&](const std::string& name, const JsonCursor& icon) { set[name] = read_icon(icon); });
    return set;
  });
}

namespace {
template <class T, class F>
T builtin_or_die(const char* name, F parse) {
  const auto text = embedded_ui_file(name);
  if (!text) std::abort();  // the build embeds it; missing means a broken build
  auto r = parse(*text, std::string("built-in ") + name);
  if (!r) {
    // A built-in file that does not parse is a build defect caught by test_ui; fail loudly.
    std::fputs((r.error() + "\n").c_str(), stderr);
    std::abort();
  }
  return std::move(*r);
}
}  // namespace

LayoutSpec builtin_layout(const ToolTable& tools, const ActionRegistry& actions) {
  return builtin_or_die<LayoutSpec>("layout.json", [&](std::string_view text, std::string_view origin) {
    return parse_layout(text, origin, tools, actions);
  });
}
const LayoutSpec& builtin_layout() {
  static const LayoutSpec s = builtin_layout(builtin_tools(), builtin_actions());
  return s;
}
const ThemeSpec& builtin_theme() {
  static const ThemeSpec s = builtin_or_die<ThemeSpec>("theme.json", parse_theme);
  return s;
}
const IconSet& builtin_icons() {
  static const IconSet s = builtin_or_die<IconSet>("icons.json", parse_icons);
  return s;
}

}  // namespace bs::ui
