#include "app/session.hpp"

#include <cmath>

#include "core/log.hpp"
#include "core/paths.hpp"
#include "derive/geometry_service.hpp"

namespace bs::app {

Session::Session(glm::ivec2 view_px, bool synchronous_geometry, const ToolTable& tools, unsigned worker_threads)
    : m_view(view_px), m_editor(synchronous_geometry, tools, worker_threads), m_ui(tools, m_editor.actions()) {
  // The data files are optional: a kiosk with a broken layout keeps the built-in one.
  const auto layout = ui_path("layout.json"), theme = ui_path("theme.json");
  if (std::filesystem::exists(layout)) {
    if (auto r = m_ui.load(layout.string(), theme.string()); !r) log::warn(r.error() + " (using the built-in layout)");
  }
  resize(view_px);
}

void Session::resize(glm::ivec2 view_px) {
  m_view = view_px;
  m_ui.layout(view_px);
  const float aspect = view_px.y > 0 ? float(view_px.x) / float(view_px.y) : 1.6f;
  PalmFilterSettings ps = m_palm.settings();
  ps.view_aspect = aspect;
  m_palm = PalmFilter(ps);
  GestureSettings gs;
  gs.view_aspect = aspect;
  m_gestures = GestureRecognizer(gs);
  m_editor.set_view_aspect(aspect);
  m_editor.set_view_height_px(float(view_px.y));
}

void Session::start_replay(Trace trace) { m_player.emplace(std::move(trace)); }

double Session::replay_end_time() const { return m_player ? m_player->end_time() : 0.0; }

bool Session::replay_finished() const {
  return m_player && m_player->finished() && now() >= m_player->end_time() + kReplayTail;
}

void Session::start_recording(std::string path) {
  m_record_path = path;
  m_recorder.emplace(std::filesystem::path(path), m_view, 0, m_editor.actions());
}

std::optional<std::string> Session::finish_recording() {
  if (!m_recorder) return std::nullopt;
  auto r = m_recorder->flush();
  m_recorder.reset();
  if (!r) return "cannot save the recording: " + r.error();  // the error names the file
  log::info("recording written to " + m_record_path);
  return std::nullopt;
}

bool Session::export_gltf(const std::string& path) {
  if (auto r = m_editor.export_gltf(path); !r) {
    log::error("glTF export to " + path + " failed: " + r.error());
    return false;
  }
  log::info("scene exported to " + path);
  return true;
}

void Session::apply_to_core(const InputEvent& e) {
  if (m_recorder) m_recorder->record(e);
  if (auto* p = std::get_if<PointerEvent>(&e))
    m_editor.apply(*p);
  else
    m_editor.apply(std::get<ActionEvent>(e));
}

void Session::route_pointer(const PointerEvent& p, bool through_ui) {
  for (const auto& q : m_palm.process(p)) {
    if (through_ui && m_ui.wants(q)) {
      // The UI consumes its contacts; what reaches the core (and the recording) is the
      // action they mean, never the raw positions.
      if (auto a = m_ui.handle(q)) {
        a->time = q.time;
        apply_to_core(*a);
      }
      continue;
    }
    apply_to_core(q);
    if (q.source == PointerSource::touch)
      for (const auto& a : m_gestures.process(q)) m_editor.apply(a);
  }
}

void Session::feed_live(const InputEvent& e) {
  if (auto* p = std::get_if<PointerEvent>(&e)) {
    PointerEvent q = *p;
    q.time = now();
    route_pointer(q, true);
  } else {
    ActionEvent a = std::get<ActionEvent>(e);
    a.time = now();
    apply_to_core(a);
  }
}

void Session::feed_trace(const InputEvent& e) {
  if (auto* p = std::get_if<PointerEvent>(&e))
    route_pointer(*p, false);
  else
    apply_to_core(e);
}

void Session::step() {
  if (m_player)
    for (const auto& e : m_player->due(now())) feed_trace(e);
  m_editor.step(now(), kSimStep);
  if (m_recorder) m_recorder->maybe_flush(now());
  m_clock.advance();
}

void Session::sync_ui() {
  ui::UiState s = m_ui.state();
  s.active_tool = "tool." + std::string(m_editor.tool_name());
  s.category = category_info(m_editor.category()).name;
  const Timeline& tl = m_editor.timeline();
  s.playing = tl.playing();
  s.time = tl.time();
  s.play_mode = !tl.editing();
  s.events.clear();
  double last = tl.time();
  for (const StoryEvent& e : m_editor.document().events) {
    s.events.push_back({e.id, double(e.step) * kSimStep});
    last = std::max(last, double(e.step) * kSimStep);
  }
  for (const anim::SimElement& e : m_editor.story_elements())
    for (const auto& m : e.trajectories) last = std::max(last, double(m.start) * kSimStep + m.trajectory->duration());
  // The bar spans the story with room to spare, in whole 10 s: markers and the playhead
  // stay on it as the story grows.
  s.duration = 10.0 * std::ceil((last + 2.0) / 10.0);
  // The editor's latest hint (a tool's or a refused command's), while it lasts.
  s.hint = now() < m_editor.hint_until() ? m_editor.hint_text() : std::string();
  s.implemented_tools.clear();
  for (const ToolInfo& t : m_editor.tools().rows())
    if (t.available()) s.implemented_tools.push_back("tool." + std::string(t.name));
  // The bar shows while a container is being filled or a shape meshed (live kiosk only:
  // the headless replay waits for both on the step they start).
  s.progress.reset();
  if (m_editor.fill_busy())
    s.progress = m_editor.fill_progress();
  else if (m_editor.geometry().busy())
    s.progress = m_editor.geometry().progress();
  if (!(s == m_ui.state())) m_ui.set_state(s);
}

}  // namespace bs::app
