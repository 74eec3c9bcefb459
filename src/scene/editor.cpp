#include "scene/editor.hpp"

#include <cmath>
#include <string>

#include "core/log.hpp"

namespace bs {

namespace {

struct ToolEntry {
  Tool tool;
  const char* name;
  bool implemented;
};

// Tools that later capabilities fill in still select (so the toolbox highlights them),
// but ignore canvas input until they exist.
constexpr ToolEntry kTools[] = {
    {Tool::ink, "ink", true},        {Tool::brush, "brush", false},     {Tool::eraser, "eraser", true},
    {Tool::texture, "texture", false}, {Tool::arrow, "arrow", false},   {Tool::flow, "flow", false},
    {Tool::gradient, "gradient", false}, {Tool::cut, "cut", false},     {Tool::cells, "cells", false},
    {Tool::navigate, "navigate", false},
};

bool finite(glm::vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

float dist_to_segment(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
  const glm::vec2 ab = b - a;
  const float len2 = ab.x * ab.x + ab.y * ab.y;
  float t = len2 > 0 ? ((p.x - a.x) * ab.x + (p.y - a.y) * ab.y) / len2 : 0.0f;
  t = std::fmax(0.0f, std::fmin(1.0f, t));
  const glm::vec2 d = p - (a + t * ab);
  return std::sqrt(d.x * d.x + d.y * d.y);
}

}  // namespace

const char* tool_name(Tool t) {
  for (const auto& e : kTools)
    if (e.tool == t) return e.name;
  return "?";
}

std::optional<Tool> tool_from_action(std::string_view action) {
  if (!action.starts_with("tool.")) return std::nullopt;
  const auto name = action.substr(5);
  for (const auto& e : kTools)
    if (name == e.name) return e.tool;
  return std::nullopt;
}

bool tool_is_implemented(Tool t) {
  for (const auto& e : kTools)
    if (e.tool == t) return e.implemented;
  return false;
}

Editor::Editor() = default;

void Editor::begin_edit() {
  m_undo.push_back(m_doc);
  if (m_undo.size() > kUndoLimit) m_undo.erase(m_undo.begin());
  m_redo.clear();
}

std::vector<Stroke> Editor::live_strokes() const {
  std::vector<Stroke> out;
  out.reserve(m_live.size());
  for (const auto& [id, s] : m_live) out.push_back(s);
  return out;
}

std::size_t Editor::erase_at(glm::vec2 pos, bool snapshot_first) {
  // Positions are normalised per axis and the eraser radius is in view units, so the
  // eraser is slightly elliptical on wide views: fine for whole-stroke erasing.
  auto& ink = m_doc.ink;
  std::size_t removed = 0;
  for (std::size_t i = ink.size(); i-- > 0;) {
    const auto& s = ink[i].samples;
    bool hit = false;
    for (std::size_t k = 0; k < s.size() && !hit; ++k) {
      const glm::vec2 b = s[k].pos, a = k ? s[k - 1].pos : b;
      hit = dist_to_segment(pos, a, b) <= kEraserRadius + 0.5f * ink[i].width;
    }
    if (!hit) continue;
    if (removed == 0 && snapshot_first) begin_edit();
    ++removed;
    ink.erase(ink.begin() + std::ptrdiff_t(i));
  }
  if (removed) ++m_doc.revision;
  return removed;
}

void Editor::apply(const PointerEvent& e) {
  if (!finite(e.pos)) return;  // validated upstream; a NaN must still never reach the document
  // Touch navigates (camera gestures come with the 3D view); only pen and mouse edit.
  if (e.source == PointerSource::touch) return;

  const bool erasing = e.eraser || m_tool == Tool::eraser;
  if (erasing) {
    switch (e.phase) {
      case PointerPhase::down:
        m_erasing[e.id] = false;
        [[fallthrough]];
      case PointerPhase::move: {
        auto it = m_erasing.find(e.id);
        if (it == m_erasing.end()) return;  // hover
        // One undo step per eraser contact, however many strokes it removes.
        if (erase_at(e.pos, !it->second) > 0) it->second = true;
        return;
      }
      case PointerPhase::up:
      case PointerPhase::cancel:
        m_erasing.erase(e.id);
        return;
    }
  }

  if (m_tool != Tool::ink) return;  // other tools arrive with their capabilities
  const float pressure = std::isfinite(e.pressure) ? std::fmax(0.0f, std::fmin(1.0f, e.pressure)) : 1.0f;
  const StrokeSample sample{e.pos, pressure, e.time};
  switch (e.phase) {
    case PointerPhase::down: {
      Stroke s;
      s.samples.push_back(sample);
      m_live[e.id] = std::move(s);
      return;
    }
    case PointerPhase::move: {
      auto it = m_live.find(e.id);
      if (it != m_live.end()) it->second.samples.push_back(sample);
      return;
    }
    case PointerPhase::up: {
      auto it = m_live.find(e.id);
      if (it == m_live.end()) return;
      it->second.samples.push_back(sample);
      begin_edit();
      m_doc.ink.push_back(std::move(it->second));
      ++m_doc.revision;
      m_live.erase(it);
      return;
    }
    case PointerPhase::cancel:
      m_live.erase(e.id);  // a cancelled contact (e.g. a palm) leaves no ink
      return;
  }
}

void Editor::set_view_aspect(float aspect) {
  if (std::isfinite(aspect) && aspect > 0) m_camera.aspect = aspect;
}

namespace {

// "dx dy" as the camera actions carry it.
std::optional<glm::vec2> parse_pair(const std::string& v) {
  char* end = nullptr;
  const float x = std::strtof(v.c_str(), &end);
  if (end == v.c_str()) return std::nullopt;
  char* end2 = nullptr;
  const float y = std::strtof(end, &end2);
  if (end2 == end || !std::isfinite(x) || !std::isfinite(y)) return std::nullopt;
  return glm::vec2{x, y};
}

}  // namespace

bool Editor::apply_camera(const ActionEvent& a) {
  if (a.name == "camera.reset") {
    m_camera.reset();
    return true;
  }
  if (a.name == "camera.preset") return m_camera.preset(a.value.c_str());
  if (a.name == "camera.zoom") {
    char* end = nullptr;
    const float f = std::strtof(a.value.c_str(), &end);
    if (end == a.value.c_str() || !std::isfinite(f) || f <= 0) return false;
    m_camera.zoom(f);
    return true;
  }
  const auto d = parse_pair(a.value);
  if (!d) {
    log::warn(a.name + " needs \"dx dy\", got '" + a.value + "'");
    return false;
  }
  if (a.name == "camera.orbit") {
    m_camera.orbit(*d);
    return true;
  }
  if (a.name == "camera.pan") {
    m_camera.pan(*d);
    return true;
  }
  return false;
}

bool Editor::apply(const ActionEvent& a) {
  if (a.name.starts_with("camera.")) return apply_camera(a);
  if (a.name == "shape.category") {
    auto c = category_from_name(a.value);
    if (!c) {
      log::warn("shape.category: unknown category '" + a.value + "'");
      return false;
    }
    m_category = *c;
    return true;
  }
  if (auto t = tool_from_action(a.name)) {
    m_tool = *t;
    m_live.clear();
    if (!tool_is_implemented(*t)) log::info(std::string("tool '") + tool_name(*t) + "' is not available yet");
    return true;
  }
  if (a.name == "edit.undo") {
    if (m_undo.empty()) return true;
    m_redo.push_back(std::move(m_doc));
    m_doc = std::move(m_undo.back());
    m_undo.pop_back();
    m_doc.revision = m_redo.back().revision + 1;
    return true;
  }
  if (a.name == "edit.redo") {
    if (m_redo.empty()) return true;
    m_undo.push_back(std::move(m_doc));
    m_doc = std::move(m_redo.back());
    m_redo.pop_back();
    m_doc.revision = m_undo.back().revision + 1;
    return true;
  }
  if (a.name == "edit.clear") {
    if (m_doc.ink.empty()) return true;
    begin_edit();
    m_doc.ink.clear();
    ++m_doc.revision;
    return true;
  }
  if (a.name == "timeline.play" || a.name == "mode.play") {
    m_playing = true;
    return true;
  }
  if (a.name == "timeline.pause" || a.name == "mode.create") {
    m_playing = false;
    return true;
  }
  if (a.name == "timeline.toggle") {
    m_playing = !m_playing;
    return true;
  }
  if (a.name == "timeline.seek") {
    char* end = nullptr;
    const double t = std::strtod(a.value.c_str(), &end);
    if (a.value.empty() || end == a.value.c_str() || !std::isfinite(t) || t < 0) {
      log::warn("timeline.seek needs a time in seconds >= 0, got '" + a.value + "'");
      return false;
    }
    m_play_time = t;
    return true;
  }
  log::debug("action '" + a.name + "' does nothing yet");
  return false;
}

void Editor::step(double dt) {
  if (m_playing) m_play_time += dt;
}

}  // namespace bs
