#include "ui/ui.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "core/json_error.hpp"
#include "core/number_text.hpp"
#include "core/read_file.hpp"

namespace bs::ui {
namespace {

bool inside(glm::vec2 p, glm::vec2 lo, glm::vec2 hi) {
  return p.x >= lo.x && p.x < hi.x && p.y >= lo.y && p.y < hi.y;
}

// Far above any hand-written layout or theme.
constexpr std::uintmax_t kMaxUiFileBytes = 1u << 20;

std::expected<std::string, std::string> read_file(const std::string& path) {
  auto text = read_file_capped(path, kMaxUiFileBytes);
  if (!text) return std::unexpected(JsonError{path, {}, std::move(text.error())}.message());
  return text;
}

// Revisions are unique across every Ui, so a renderer that caches by (list address,
// revision) never mistakes a new Ui at a reused address for the old one.
std::uint64_t next_revision() {
  static std::atomic<std::uint64_t> counter{0};
  return ++counter;
}

// Tick steps in seconds, from fine to coarse; the first at least tick_min_spacing apart wins.
constexpr double kTickSteps[] = {0.1, 0.2, 0.5, 1, 2, 5, 10, 15, 30, 60, 120, 300, 600, 1800, 3600};

}  // namespace

Ui::Ui(const ToolTable& tools, const ActionRegistry& actions)
    : m_tools(&tools),
      m_actions(&actions),
      m_layout(&tools == &builtin_tools() ? builtin_layout() : builtin_layout(tools, actions)),
      m_theme(builtin_theme()),
      m_icons(builtin_icons()) {
  relayout();
}

std::expected<void, std::string> Ui::load(const std::string& layout_path, const std::string& theme_path) {
  auto layout_text = read_file(layout_path);
  if (!layout_text) return std::unexpected(layout_text.error());
  auto theme_text = read_file(theme_path);
  if (!theme_text) return std::unexpected(theme_text.error());
  auto layout = parse_layout(*layout_text, layout_path, *m_tools, *m_actions);
  if (!layout) return std::unexpected(layout.error());
  auto theme = parse_theme(*theme_text, theme_path);
  if (!theme) return std::unexpected(theme.error());
  const auto& groups = layout->toolbox.groups;
  for (std::size_t g = 0; g < groups.size(); ++g)
    for (std::size_t b = 0; b < groups[g].buttons.size(); ++b)
      if (const ButtonSpec& button = groups[g].buttons[b]; !m_icons.contains(button.icon))
        return std::unexpected(JsonError{layout_path,
                                         "toolbox.groups[" + std::to_string(g) + "].buttons[" + std::to_string(b) +
                                             "].icon",
                                         quoted_excerpt(button.icon) + " is not a known icon (ui/icons.json)"}
                                   .message());
  m_layout = std::move(*layout);
  m_theme = std::move(*theme);
  m_captures.clear();
  relayout();
  return {};
}

void Ui::layout(glm::ivec2 view_px) {
  if (view_px == m_view && !m_buttons.empty()) return;
  m_view = view_px;
  relayout();
}

void Ui::set_px_per_mm(float px_per_mm) {
  m_px_per_mm_override = (std::isfinite(px_per_mm) && px_per_mm > 0.0f) ? px_per_mm : 0.0f;
  relayout();
}

void Ui::relayout() {
  const glm::vec2 view{std::max(m_view.x, 1), std::max(m_view.y, 1)};
  m_px_per_mm = m_px_per_mm_override > 0.0f ? m_px_per_mm_override : view.x / m_layout.table_width_mm;
  const float k = m_px_per_mm;
  const ToolboxSpec& tb = m_layout.toolbox;
  const TimelineSpec& tl = m_layout.timeline;

  // Timeline bar along the bottom.
  m_bar_min = {tl.margin_mm * k, view.y - (tl.margin_mm + tl.height_mm) * k};
  m_bar_max = {view.x - tl.margin_mm * k, view.y - tl.margin_mm * k};
  const float bar_h = m_bar_max.y - m_bar_min.y;
  const float play = tl.button_mm * k;
  m_play = {};
  m_play.action = "timeline.toggle";
  m_play.icon = "play";
  m_play.min = {m_bar_min.x + tl.padding_mm * k, m_bar_min.y + 0.5f * (bar_h - play)};
  m_play.max = m_play.min + glm::vec2(play);
  // The event button beside it, in creation mode (its action follows the playhead: see set_state).
  m_event = {};
  m_event.icon = "event_add";
  m_event.action = "timeline.add_event";
  float track_start = m_play.max.x;
  if (!m_state.play_mode) {
    m_event.min = {m_play.max.x + tl.padding_mm * k, m_play.min.y};
    m_event.max = m_event.min + glm::vec2(play);
    track_start = m_event.max.x;
  }
  m_laid_out_play_mode = m_state.play_mode;
  m_track_min = {track_start + 2.0f * tl.padding_mm * k + 0.5f * tl.marker_mm * k, m_bar_min.y};
  m_track_max = {m_bar_max.x - 2.0f * tl.padding_mm * k - 0.5f * tl.marker_mm * k, m_bar_max.y};

  // Toolbox: the groups of the current mode, in as many columns as it takes to fit above
  // the timeline.
  std::vector<const GroupSpec*> groups;
  for (const GroupSpec& g : tb.groups)
    if (m_state.play_mode ? g.in_play : g.in_create) groups.push_back(&g);
  const float avail_h = m_bar_min.y - 2.0f * tb.margin_mm * k;
  auto height_for = [&](int columns) {
    float h = 2.0f * tb.padding_mm;
    for (std::size_t g = 0; g < groups.size(); ++g) {
      const int rows = int((groups[g]->buttons.size() + std::size_t(columns) - 1) / std::size_t(columns));
      h += float(rows) * tb.button_mm + float(std::max(rows - 1, 0)) * tb.gap_mm;
      if (g + 1 < groups.size()) h += tb.group_gap_mm;
    }
    return h * k;
  };
  int columns = std::max(tb.columns, 1);
  while (columns < 8 && height_for(columns) > avail_h) ++columns;
  const float width = (2.0f * tb.padding_mm + float(columns) * tb.button_mm + float(columns - 1) * tb.gap_mm) * k;
  m_toolbox_min = glm::vec2(tb.margin_mm * k);
  m_toolbox_max = m_toolbox_min + glm::vec2(width, height_for(columns));

  m_buttons.clear();
  float y = m_toolbox_min.y + tb.padding_mm * k;
  const float step = (tb.button_mm + tb.gap_mm) * k;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const auto& buttons = groups[g]->buttons;
    for (std::size_t i = 0; i < buttons.size(); ++i) {
      ButtonView v;
      v.action = buttons[i].action;
      v.value = buttons[i].value;
      v.icon = buttons[i].icon;
      v.swatch = buttons[i].swatch;
      v.min = {m_toolbox_min.x + tb.padding_mm * k + float(i % std::size_t(columns)) * step,
               y + float(i / std::size_t(columns)) * step};
      v.max = v.min + glm::vec2(tb.button_mm * k);
      m_buttons.push_back(std::move(v));
    }
    const int rows = int((buttons.size() + std::size_t(columns) - 1) / std::size_t(columns));
    y += float(rows) * tb.button_mm * k + float(rows - 1) * tb.gap_mm * k + tb.group_gap_mm * k;
  }

  m_fits = height_for(columns) <= avail_h && m_toolbox_max.x <= view.x && m_track_max.x - m_track_min.x > play;
  layout_hint();
  m_dirty = true;
  set_state(m_state);  // recompute enabled/active flags
  m_dirty = true;
}

void Ui::set_font(const FontLookup& lookup) {
  m_font_lookup = lookup;
  m_text.reset();
  layout_hint();
  m_dirty = true;
}

void Ui::layout_hint() {
  m_hint = {};
  if (m_state.hint.empty()) return;
  if (!m_text) m_text = std::make_unique<TextEngine>(m_font_lookup);
  if (!m_text->has_font()) return;
  const float k = m_px_per_mm;
  const HintSpec& hs = m_layout.hint;
  const float pad = std::round(hs.padding_mm * k);
  // Centred on the view and clear of the toolbox on both sides, so it never covers a button.
  const float clear = m_toolbox_max.x + m_layout.toolbox.margin_mm * k;
  const float max_text_w = std::max(float(m_view.x) - 2.0f * clear - 2.0f * pad, 20.0f * k);
  TextStyle style;
  style.font_px = m_text->font_px_for_cap_height(m_theme.cap_height("hint") * k);
  style.max_width_px = max_text_w;
  style.max_line_chars = hs.max_line_chars;
  style.max_lines = hs.max_lines;
  style.align = TextAlign::centre;
  auto text = m_text->layout(m_state.hint, style);
  if (text->lines.empty() || text->quads.empty()) return;  // nothing visible (e.g. only spaces)
  const glm::vec2 panel = text->size + glm::vec2(2.0f * pad);
  m_hint.shown = true;
  m_hint.min = {std::round(0.5f * (float(m_view.x) - panel.x)), std::round(m_bar_min.y - hs.gap_mm * k - panel.y)};
  m_hint.max = m_hint.min + panel;
  m_hint.text_min = m_hint.min + glm::vec2(pad);
  m_hint.text_max = m_hint.text_min + text->size;
  m_hint.text = std::move(text);
}

void Ui::set_state(const UiState& state) {
  const bool same = state == m_state;
  const bool new_hint = state.hint != m_state.hint;
  if (!same) m_state = state;
  if (new_hint) layout_hint();
  if (m_state.play_mode != m_laid_out_play_mode && !m_buttons.empty()) {
    m_captures.clear();  // the widgets under the fingers change
    relayout();          // calls set_state again with the layout of this mode
    return;
  }
  for (ButtonView& b : m_buttons) {
    const bool is_tool = b.action.starts_with("tool.");
    b.enabled = !is_tool || m_state.implemented_tools.empty() ||
                std::find(m_state.implemented_tools.begin(), m_state.implemented_tools.end(), b.action) !=
                    m_state.implemented_tools.end();
    b.active = (is_tool && b.action == m_state.active_tool) ||
               (b.action == "shape.category" && b.value == m_state.category);
  }
  m_play.icon = m_state.playing ? "pause" : "play";
  m_play.active = m_state.playing;
  if (const UiState::EventMarker* at = event_at_playhead()) {
    m_event.icon = "event_remove";
    m_event.action = "timeline.remove_event";
    m_event.value = std::to_string(at->id);
  } else {
    m_event.icon = "event_add";
    m_event.action = "timeline.add_event";
    m_event.value.clear();
  }
  if (!same) m_dirty = true;
}

const UiState::EventMarker* Ui::event_at_playhead() const {
  // Times are on the simulation clock: within half a step is "here".
  for (const UiState::EventMarker& e : m_state.events)
    if (std::abs(e.time - m_state.time) < 0.5 / 60.0) return &e;
  return nullptr;
}

int Ui::marker_at(glm::vec2 px) const {
  if (!inside(px, m_bar_min, m_bar_max) || px.x < m_track_min.x - m_layout.min_touch_mm * m_px_per_mm) return -1;
  // A touch target's half width around each marker (markers are small; fingers are not).
  const float reach = 0.5f * std::max(m_layout.timeline.marker_mm, m_layout.min_touch_mm) * m_px_per_mm;
  int best = -1;
  float best_d = reach;
  for (std::size_t i = 0; i < m_state.events.size(); ++i) {
    const float d = std::abs(px.x - x_at(m_state.events[i].time));
    if (d <= best_d) best = int(i), best_d = d;
  }
  return best;
}

double Ui::duration() const {
  return m_state.duration > 0.0 && std::isfinite(m_state.duration) ? m_state.duration
                                                                  : m_layout.timeline.default_duration_s;
}

double Ui::time_at(float x_px) const {
  const float w = m_track_max.x - m_track_min.x;
  if (!(w > 0.0f) || !std::isfinite(x_px)) return 0.0;
  return double(std::clamp((x_px - m_track_min.x) / w, 0.0f, 1.0f)) * duration();
}

float Ui::x_at(double seconds) const {
  const double f = std::isfinite(seconds) ? std::clamp(seconds / duration(), 0.0, 1.0) : 0.0;
  return m_track_min.x + float(f) * (m_track_max.x - m_track_min.x);
}

Ui::Target Ui::hit(glm::vec2 px, int& button) const {
  button = -1;
  for (std::size_t i = 0; i < m_buttons.size(); ++i)
    if (inside(px, m_buttons[i].min, m_buttons[i].max)) {
      button = int(i);
      return Target::button;
    }
  if (inside(px, m_play.min, m_play.max)) return Target::play;
  if (!m_state.play_mode && inside(px, m_event.min, m_event.max)) return Target::event;
  if (const int m = marker_at(px); m >= 0) {
    button = m;
    return Target::marker;
  }
  const float track_start = m_state.play_mode ? m_play.max.x : m_event.max.x;
  if (inside(px, m_bar_min, m_bar_max)) return px.x >= track_start ? Target::track : Target::panel;
  if (inside(px, m_toolbox_min, m_toolbox_max)) return Target::panel;
  return Target::none;
}

Ui::Capture* Ui::find_capture(std::int32_t id) {
  for (Capture& c : m_captures)
    if (c.id == id) return &c;
  return nullptr;
}

bool Ui::wants(const PointerEvent& e) {
  if (e.phase == PointerPhase::down) {
    const glm::vec2 px = e.pos * glm::vec2(m_view);
    int b = -1;
    const Target t = hit(px, b);
    std::erase_if(m_captures, [&](const Capture& c) { return c.id == e.id; });
    if (t == Target::none) return false;
    m_captures.push_back({e.id, t, b, true, px.x, px.x, false});
    m_dirty = true;
    return true;
  }
  return find_capture(e.id) != nullptr;
}

ActionEvent Ui::seek_event(glm::vec2 px, double time) const {
  // Millisecond resolution keeps traces readable; the timeline cannot be read finer.
  const double t = std::round(time_at(px.x) * 1000.0) / 1000.0;
  return ActionEvent{"timeline.seek", format_double(t), time};
}

std::optional<ActionEvent> Ui::handle(const PointerEvent& e) {
  Capture* c = find_capture(e.id);
  if (e.phase == PointerPhase::down && (!c || c->target == Target::none)) {
    if (!wants(e)) return std::nullopt;
    c = find_capture(e.id);
  }
  if (!c) return std::nullopt;
  const glm::vec2 px = e.pos * glm::vec2(m_view);
  std::optional<ActionEvent> out;
  switch (c->target) {
    case Target::track:
      if (e.phase == PointerPhase::down || e.phase == PointerPhase::move) out = seek_event(px, e.time);
      break;
    case Target::marker: {
      if (c->button < 0 || std::size_t(c->button) >= m_state.events.size()) break;  // gone meanwhile
      const UiState::EventMarker marker = m_state.events[std::size_t(c->button)];
      if (std::isfinite(px.x)) c->x = px.x;
      if (!m_state.play_mode && std::abs(c->x - c->start_x) > kMarkerDragMm * m_px_per_mm) c->dragging = true;
      m_dirty = m_dirty || c->dragging;
      if (e.phase == PointerPhase::up) {
        if (c->dragging) {
          const double t = std::round(time_at(c->x) * 1000.0) / 1000.0;
          out = ActionEvent{"timeline.move_event", std::to_string(marker.id) + " " + format_double(t), e.time};
        } else {
          out = ActionEvent{"timeline.goto_event", std::to_string(marker.id), e.time};
        }
      }
      break;
    }
    case Target::button:
    case Target::play:
    case Target::event: {
      const ButtonView& b = c->target == Target::play    ? m_play
                            : c->target == Target::event ? m_event
                                                         : m_buttons[std::size_t(c->button)];
      const bool now_inside = std::isfinite(px.x) && std::isfinite(px.y) && inside(px, b.min, b.max);
      if (now_inside != c->inside) m_dirty = true;
      c->inside = now_inside;
      if (e.phase == PointerPhase::up && now_inside && b.enabled) out = ActionEvent{b.action, b.value, e.time};
      break;
    }
    default:
      break;
  }
  if (e.phase == PointerPhase::up || e.phase == PointerPhase::cancel) {
    std::erase_if(m_captures, [&](const Capture& k) { return k.id == e.id; });
    m_dirty = true;
  }
  return out;
}

void Ui::add_icon(const std::string& name, glm::vec2 min, glm::vec2 max, glm::vec4 color, float width) {
  auto it = m_icons.find(name);
  if (it == m_icons.end()) return;
  const glm::vec2 size = max - min;
  for (const IconPolyline& line : it->second) {
    DrawPolyline p;
    p.width = width;
    p.color = color;
    p.closed = line.closed;
    for (const glm::vec2& q : line.points) p.points.push_back(min + q * size);
    m_draw.lines.push_back(std::move(p));
  }
}

void Ui::rebuild_draw_list() {
  const float k = m_px_per_mm;
  const ThemeSpec& th = m_theme;
  m_draw = DrawList{};
  m_draw.revision = next_revision();

  const float border = th.line("border") * k;
  const float corner = m_layout.toolbox.corner_mm * k;
  m_draw.rects.push_back({m_toolbox_min, m_toolbox_max, corner * 1.5f, th.color("panel"), th.color("panel_border"), border});
  m_draw.rects.push_back({m_bar_min, m_bar_max, m_layout.timeline.corner_mm * k * 1.5f, th.color("panel"),
                          th.color("panel_border"), border});

  auto pressed = [&](Target t, int index) {
    for (const Capture& c : m_captures)
      if (c.target == t && c.button == index && c.inside) return true;
    return false;
  };
  auto draw_button = [&](const ButtonView& b, bool is_pressed) {
    glm::vec4 fill = th.color("button");
    glm::vec4 icon = th.color("icon");
    if (!b.enabled) {
      fill = th.color("button_disabled");
      icon = th.color("icon_disabled");
    } else if (is_pressed) {
      fill = th.color("button_pressed");
    } else if (b.active) {
      fill = th.color("button_active");
      icon = th.color("icon_active");
    }
    m_draw.rects.push_back({b.min, b.max, corner, fill, th.color("button_border"), border});
    const glm::vec2 inset = 0.2f * (b.max - b.min);
    if (b.swatch) {
      // One point draws a round dot: the colour itself, greyed like an icon when disabled.
      const glm::vec4 c = b.enabled ? *b.swatch : th.color("icon_disabled");
      m_draw.lines.push_back({{0.5f * (b.min + b.max)}, 0.5f * (b.max.x - b.min.x), c, false});
    }
    add_icon(b.icon, b.min + inset, b.max - inset, icon, th.line("icon") * k);
  };
  for (std::size_t i = 0; i < m_buttons.size(); ++i) draw_button(m_buttons[i], pressed(Target::button, int(i)));
  draw_button(m_play, pressed(Target::play, -1));
  if (!m_state.play_mode) draw_button(m_event, pressed(Target::event, -1));

  // Track, ticks, events, current time.
  const TimelineSpec& tl = m_layout.timeline;
  const float cy = 0.5f * (m_bar_min.y + m_bar_max.y);
  const float x0 = m_track_min.x, x1 = m_track_max.x;
  m_draw.lines.push_back({{{x0, cy}, {x1, cy}}, th.line("track") * k, th.color("track"), false});
  const double dur = duration();
  const double px_per_s = double(x1 - x0) / dur;
  double tick = kTickSteps[std::size(kTickSteps) - 1];
  for (double s : kTickSteps)
    if (s * px_per_s >= double(tl.tick_min_spacing_mm * k)) {
      tick = s;
      break;
    }
  const float half_tick = 0.5f * tl.tick_mm * k;
  for (int i = 0; i * tick <= dur + 1e-9 && i < 1000; ++i) {
    const float x = x_at(i * tick);
    const float h = (i % 5 == 0) ? 2.0f * half_tick : half_tick;  // every fifth tick is longer
    m_draw.lines.push_back({{{x, cy - h}, {x, cy + h}}, th.line("tick") * k, th.color("tick"), false});
  }
  for (std::size_t i = 0; i < m_state.events.size(); ++i) {
    float x = x_at(m_state.events[i].time);
    for (const Capture& c : m_captures)
      if (c.target == Target::marker && c.button == int(i) && c.dragging) x = std::clamp(c.x, x0, x1);  // follows the finger
    if (std::isfinite(x)) m_draw.lines.push_back({{{x, cy}}, tl.marker_mm * k, th.color("event_marker"), false});
  }
  const float pad = tl.padding_mm * k;
  const float xt = x_at(m_state.time);
  m_draw.lines.push_back({{{xt, m_bar_min.y + pad}, {xt, m_bar_max.y - pad}}, th.line("time_marker") * k,
                          th.color("time_marker"), false});
  m_draw.lines.push_back({{{xt, cy}}, 0.8f * tl.marker_mm * k, th.color("time_marker"), false});
  if (m_state.progress && std::isfinite(*m_state.progress)) {
    const float f = std::clamp(*m_state.progress, 0.0f, 1.0f);
    const float y = m_bar_min.y + 0.5f * pad;
    m_draw.lines.push_back({{{x0, y}, {x0 + f * (x1 - x0), y}}, 0.6f * pad, th.color("progress"), false});
  }

  if (m_hint.shown && m_text) {
    m_draw.rects.push_back({m_hint.min, m_hint.max, m_layout.hint.corner_mm * k * 1.5f, th.color("hint_panel"),
                            th.color("panel_border"), border});
    DrawText text;
    text.color = th.color("text");
    text.glyphs.reserve(m_hint.text->quads.size());
    for (const GlyphQuad& q : m_hint.text->quads)
      text.glyphs.push_back({m_hint.text_min + q.min, m_hint.text_min + q.max, q.uv_min, q.uv_max});
    m_draw.texts.push_back(std::move(text));
  }
  if (!m_draw.texts.empty()) {
    const GlyphAtlas& atlas = m_text->atlas();
    m_draw.atlas = {atlas.pixels().data(), atlas.size(), atlas.revision()};
  }
}

const DrawList& Ui::draw_list() {
  if (m_dirty) {
    rebuild_draw_list();
    m_dirty = false;
  }
  return m_draw;
}

}  // namespace bs::ui
