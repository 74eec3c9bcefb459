#include "ui/ui_spec.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>

#include <nlohmann/json.hpp>

#include "edit/action_vocabulary.hpp"
#include "input/actions.hpp"
#include "ui/embedded_ui.hpp"

namespace bs::ui {
namespace {

using nlohmann::json;

struct SpecError {
  std::string path;
  std::string reason;
};

// Reading helpers that carry the JSON path for messages.
const json& member(const json& obj, const std::string& path, const char* key) {
  if (!obj.is_object()) throw SpecError{path, "expected an object"};
  auto it = obj.find(key);
  if (it == obj.end()) throw SpecError{path, std::string("missing \"") + key + "\""};
  return *it;
}

float read_mm(const json& obj, const std::string& path, const char* key, float fallback, float lo, float hi) {
  if (!obj.contains(key)) return fallback;
  const json& v = obj[key];
  const std::string p = path + "." + key;
  if (!v.is_number()) throw SpecError{p, "expected a number"};
  const double d = v.get<double>();
  if (!std::isfinite(d) || d < lo || d > hi)
    throw SpecError{p, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]"};
  return float(d);
}

std::string read_string(const json& obj, const std::string& path, const char* key, bool required) {
  if (!obj.contains(key)) {
    if (required) throw SpecError{path, std::string("missing \"") + key + "\""};
    return {};
  }
  if (!obj[key].is_string()) throw SpecError{path + "." + key, "expected a string"};
  return obj[key].get<std::string>();
}

void check_header(const json& doc, const char* format) {
  if (!doc.is_object()) throw SpecError{"$", "expected an object"};
  if (read_string(doc, "$", "format", true) != format)
    throw SpecError{"$.format", std::string("expected \"") + format + "\""};
  const json& v = member(doc, "$", "version");
  if (!v.is_number_integer() || v.get<int>() != 1) throw SpecError{"$.version", "unsupported version (expected 1)"};
}

json parse_json(std::string_view text) {
  try {
    return json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    throw SpecError{"$", std::string("not valid JSON: ") + e.what()};
  }
}

template <class T, class F>
std::expected<T, std::string> guarded(std::string_view origin, F&& f) {
  try {
    return f();
  } catch (const SpecError& e) {
    return std::unexpected(std::string(origin) + ": " + e.path + ": " + e.reason);
  } catch (const json::exception& e) {
    return std::unexpected(std::string(origin) + ": " + e.what());
  }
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

glm::vec2 read_point(const json& v, const std::string& path) {
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
    throw SpecError{path, "expected [x, y]"};
  const glm::vec2 p{v[0].get<float>(), v[1].get<float>()};
  if (!(p.x >= -0.5f && p.x <= 1.5f && p.y >= -0.5f && p.y <= 1.5f))
    throw SpecError{path, "icon coordinates are in the unit box"};
  return p;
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
  return guarded<LayoutSpec>(origin, [&] {
    const json doc = parse_json(text);
    check_header(doc, "bio-sketch-layout");
    LayoutSpec spec;
    spec.table_width_mm = read_mm(doc, "$", "table_width_mm", spec.table_width_mm, 50.0f, 5000.0f);
    spec.min_touch_mm = read_mm(doc, "$", "min_touch_mm", spec.min_touch_mm, 1.0f, 50.0f);

    const json& tb = member(doc, "$", "toolbox");
    ToolboxSpec& t = spec.toolbox;
    const std::string tp = "$.toolbox";
    t.margin_mm = read_mm(tb, tp, "margin_mm", t.margin_mm, 0.0f, 100.0f);
    t.padding_mm = read_mm(tb, tp, "padding_mm", t.padding_mm, 0.0f, 50.0f);
    t.button_mm = read_mm(tb, tp, "button_mm", t.button_mm, 1.0f, 100.0f);
    t.gap_mm = read_mm(tb, tp, "gap_mm", t.gap_mm, 0.0f, 50.0f);
    t.group_gap_mm = read_mm(tb, tp, "group_gap_mm", t.group_gap_mm, 0.0f, 100.0f);
    t.corner_mm = read_mm(tb, tp, "corner_mm", t.corner_mm, 0.0f, 50.0f);
    t.columns = int(read_mm(tb, tp, "columns", float(t.columns), 1.0f, 8.0f));
    if (t.button_mm < spec.min_touch_mm)
      throw SpecError{tp + ".button_mm", "smaller than min_touch_mm (" + std::to_string(spec.min_touch_mm) + ")"};
    const json& groups = member(tb, tp, "groups");
    if (!groups.is_array() || groups.empty()) throw SpecError{tp + ".groups", "expected a non-empty array"};
    for (std::size_t g = 0; g < groups.size(); ++g) {
      const std::string gp = tp + ".groups[" + std::to_string(g) + "]";
      GroupSpec group;
      group.name = read_string(groups[g], gp, "name", false);
      if (groups[g].is_object() && groups[g].contains("tools")) {
        if (!groups[g]["tools"].is_boolean() || !groups[g]["tools"].get<bool>())
          throw SpecError{gp + ".tools", "expected true"};
        if (groups[g].contains("buttons")) throw SpecError{gp + ".buttons", "a tools group lists no buttons"};
        for (const ToolInfo& row : tools.rows())
          group.buttons.push_back({"tool." + std::string(row.name), "", std::string(row.icon), std::nullopt});
        if (group.buttons.empty()) throw SpecError{gp + ".tools", "the tool table is empty"};
        t.groups.push_back(std::move(group));
        continue;
      }
      const json& buttons = member(groups[g], gp, "buttons");
      if (!buttons.is_array() || buttons.empty()) throw SpecError{gp + ".buttons", "expected a non-empty array"};
      for (std::size_t b = 0; b < buttons.size(); ++b) {
        const std::string bp = gp + ".buttons[" + std::to_string(b) + "]";
        ButtonSpec btn;
        btn.action = read_string(buttons[b], bp, "action", true);
        btn.value = read_string(buttons[b], bp, "value", false);
        btn.icon = read_string(buttons[b], bp, "icon", true);
        if (const std::string sw = read_string(buttons[b], bp, "swatch", false); !sw.empty()) {
          btn.swatch = parse_color(sw);
          if (!btn.swatch) throw SpecError{bp + ".swatch", "expected a colour \"#rrggbb[aa]\", got \"" + sw + "\""};
        }
        const ActionInfo* info = actions.find(btn.action);
        if (!info) throw SpecError{bp + ".action", "unknown action \"" + btn.action + "\""};
        if (auto ok = validate_action_value(*info, btn.value); !ok)
          throw SpecError{bp + ".value", ok.error()};
        group.buttons.push_back(std::move(btn));
      }
      t.groups.push_back(std::move(group));
    }

    const json& tl = member(doc, "$", "timeline");
    TimelineSpec& l = spec.timeline;
    const std::string lp = "$.timeline";
    l.height_mm = read_mm(tl, lp, "height_mm", l.height_mm, 5.0f, 100.0f);
    l.margin_mm = read_mm(tl, lp, "margin_mm", l.margin_mm, 0.0f, 100.0f);
    l.padding_mm = read_mm(tl, lp, "padding_mm", l.padding_mm, 0.0f, 50.0f);
    l.button_mm = read_mm(tl, lp, "button_mm", l.button_mm, 1.0f, 100.0f);
    l.corner_mm = read_mm(tl, lp, "corner_mm", l.corner_mm, 0.0f, 50.0f);
    l.tick_min_spacing_mm = read_mm(tl, lp, "tick_min_spacing_mm", l.tick_min_spacing_mm, 1.0f, 200.0f);
    l.tick_mm = read_mm(tl, lp, "tick_mm", l.tick_mm, 0.0f, 50.0f);
    l.marker_mm = read_mm(tl, lp, "marker_mm", l.marker_mm, 0.0f, 50.0f);
    l.default_duration_s = read_mm(tl, lp, "default_duration_s", float(l.default_duration_s), 0.1f, 86400.0f);
    if (l.button_mm < spec.min_touch_mm)
      throw SpecError{lp + ".button_mm", "smaller than min_touch_mm (" + std::to_string(spec.min_touch_mm) + ")"};
    if (l.height_mm < spec.min_touch_mm)
      throw SpecError{lp + ".height_mm", "smaller than min_touch_mm (" + std::to_string(spec.min_touch_mm) + ")"};
    if (l.button_mm > l.height_mm) throw SpecError{lp + ".button_mm", "larger than height_mm"};

    if (doc.contains("hint")) {
      const json& h = doc["hint"];
      const std::string hp = "$.hint";
      if (!h.is_object()) throw SpecError{hp, "expected an object"};
      HintSpec& t = spec.hint;
      t.gap_mm = read_mm(h, hp, "gap_mm", t.gap_mm, 0.0f, 100.0f);
      t.padding_mm = read_mm(h, hp, "padding_mm", t.padding_mm, 0.0f, 50.0f);
      t.corner_mm = read_mm(h, hp, "corner_mm", t.corner_mm, 0.0f, 50.0f);
      t.max_line_chars = int(read_mm(h, hp, "max_line_chars", float(t.max_line_chars), 10.0f, 500.0f));
      t.max_lines = int(read_mm(h, hp, "max_lines", float(t.max_lines), 1.0f, 20.0f));
    }
    return spec;
  });
}

std::expected<ThemeSpec, std::string> parse_theme(std::string_view text, std::string_view origin) {
  return guarded<ThemeSpec>(origin, [&] {
    const json doc = parse_json(text);
    check_header(doc, "bio-sketch-theme");
    ThemeSpec spec;
    const json& colors = member(doc, "$", "colors");
    if (!colors.is_object()) throw SpecError{"$.colors", "expected an object"};
    for (auto it = colors.begin(); it != colors.end(); ++it) {
      const std::string p = "$.colors." + it.key();
      if (!it->is_string()) throw SpecError{p, "expected \"#rrggbb\" or \"#rrggbbaa\""};
      auto c = parse_color(it->get<std::string>());
      if (!c) throw SpecError{p, "expected \"#rrggbb\" or \"#rrggbbaa\""};
      spec.colors[it.key()] = *c;
    }
    if (doc.contains("line_mm")) {
      const json& lines = doc["line_mm"];
      if (!lines.is_object()) throw SpecError{"$.line_mm", "expected an object"};
      for (auto it = lines.begin(); it != lines.end(); ++it)
        spec.line_mm[it.key()] = read_mm(lines, "$.line_mm", it.key().c_str(), 0.5f, 0.01f, 20.0f);
    }
    if (doc.contains("cap_height_mm")) {
      const json& caps = doc["cap_height_mm"];
      if (!caps.is_object()) throw SpecError{"$.cap_height_mm", "expected an object"};
      for (auto it = caps.begin(); it != caps.end(); ++it)
        spec.cap_height_mm[it.key()] = read_mm(caps, "$.cap_height_mm", it.key().c_str(), 4.0f, 0.5f, 100.0f);
    }
    return spec;
  });
}

std::expected<IconSet, std::string> parse_icons(std::string_view text, std::string_view origin) {
  return guarded<IconSet>(origin, [&] {
    const json doc = parse_json(text);
    check_header(doc, "bio-sketch-icons");
    IconSet set;
    const json& icons = member(doc, "$", "icons");
    if (!icons.is_object()) throw SpecError{"$.icons", "expected an object"};
    for (auto it = icons.begin(); it != icons.end(); ++it) {
      const std::string ip = "$.icons." + it.key();
      if (!it->is_array()) throw SpecError{ip, "expected an array of items"};
      std::vector<IconPolyline> lines;
      for (std::size_t k = 0; k < it->size(); ++k) {
        const json& item = (*it)[k];
        const std::string p = ip + "[" + std::to_string(k) + "]";
        IconPolyline line;
        if (item.is_object() && item.contains("line")) {
          const json& pts = item["line"];
          if (!pts.is_array() || pts.empty()) throw SpecError{p + ".line", "expected a non-empty array of points"};
          for (std::size_t q = 0; q < pts.size(); ++q)
            line.points.push_back(read_point(pts[q], p + ".line[" + std::to_string(q) + "]"));
          line.closed = item.value("closed", false);
        } else if (item.is_object() && item.contains("circle")) {
          const json& c = item["circle"];
          if (!c.is_array() || c.size() != 3 || !c[0].is_number() || !c[1].is_number() || !c[2].is_number())
            throw SpecError{p + ".circle", "expected [cx, cy, r]"};
          const glm::vec2 centre = read_point(json::array({c[0], c[1]}), p + ".circle");
          const float r = c[2].get<float>();
          if (!(r > 0.0f && r <= 1.0f)) throw SpecError{p + ".circle", "radius must be in (0, 1]"};
          constexpr int kSegments = 32;
          for (int s = 0; s < kSegments; ++s) {
            const float a = 2.0f * std::numbers::pi_v<float> * float(s) / kSegments;
            line.points.push_back(centre + r * glm::vec2(std::cos(a), std::sin(a)));
          }
          line.closed = true;
        } else {
          throw SpecError{p, "expected {\"line\": [...]} or {\"circle\": [cx, cy, r]}"};
        }
        lines.push_back(std::move(line));
      }
      set[it.key()] = std::move(lines);
    }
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
