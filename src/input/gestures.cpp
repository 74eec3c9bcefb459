#include "input/gestures.hpp"

#include <algorithm>
#include <cmath>

#include "core/number_text.hpp"
#include "input/view_units.hpp"

namespace bs {

namespace {

bool finite(glm::vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

}  // namespace

void GestureRecognizer::reset() {
  m_touches.clear();
  m_mode = Mode::idle;
  m_have_tap = false;
}

GestureRecognizer::Touch* GestureRecognizer::find(std::int32_t id) {
  for (Touch& t : m_touches)
    if (t.id == id) return &t;
  return nullptr;
}

void GestureRecognizer::begin_pair() {
  for (int k = 0; k < 2; ++k) {
    m_pair[k] = m_touches[std::size_t(k)].id;
    m_pair_ref[k] = m_touches[std::size_t(k)].pos;
  }
}

void GestureRecognizer::emit_pair(glm::vec2 delta, const char* name, double time,
                                  std::vector<ActionEvent>& out) const {
  const glm::vec2 d = to_view_widths(delta, m_settings.view_aspect);
  if (d == glm::vec2(0.0f)) return;
  out.push_back(ActionEvent{name, format_double(d.x) + " " + format_double(d.y), time});
}

void GestureRecognizer::on_down(const PointerEvent& e, std::vector<ActionEvent>& out) {
  if (find(e.id)) on_end(PointerEvent{e.id, e.source, PointerPhase::cancel, e.pos, 1.0f, e.time}, out);
  m_touches.push_back(Touch{e.id, e.pos, e.pos, e.time});
  if (m_touches.size() == 1) {
    m_mode = Mode::pressed;
  } else if (m_mode != Mode::two_finger) {
    // From a press, an orbit, or the leftover finger of a pinch: a new two-finger
    // gesture on the two oldest contacts, referenced where they are now.
    m_mode = Mode::two_finger;
    begin_pair();
  }
}

void GestureRecognizer::on_move(const PointerEvent& e, std::vector<ActionEvent>& out) {
  Touch* t = find(e.id);
  if (!t) return;
  t->pos = e.pos;
  switch (m_mode) {
    case Mode::pressed:
      if (view_distance(t->start, t->pos, m_settings.view_aspect) > m_settings.drag_slop) {
        m_mode = Mode::orbit;
        emit_pair(t->pos - t->start, "camera.orbit", e.time, out);
        m_orbit_ref = t->pos;
      }
      return;
    case Mode::orbit:
      emit_pair(t->pos - m_orbit_ref, "camera.orbit", e.time, out);
      m_orbit_ref = t->pos;
      return;
    case Mode::two_finger: {
      if (e.id != m_pair[0] && e.id != m_pair[1]) return;
      const glm::vec2 now[2] = {find(m_pair[0])->pos, find(m_pair[1])->pos};
      const float aspect = m_settings.view_aspect;
      const float d_old = view_distance(m_pair_ref[0], m_pair_ref[1], aspect);
      const float d_new = view_distance(now[0], now[1], aspect);
      if (d_old > m_settings.min_pinch_distance && d_new > m_settings.min_pinch_distance) {
        const double f = double(d_new) / double(d_old);
        if (f != 1.0) out.push_back(ActionEvent{"camera.zoom", format_double(f), e.time});
      }
      emit_pair(0.5f * (now[0] + now[1]) - 0.5f * (m_pair_ref[0] + m_pair_ref[1]), "camera.pan",
                e.time, out);
      m_pair_ref[0] = now[0];
      m_pair_ref[1] = now[1];
      return;
    }
    case Mode::idle:
    case Mode::after_two:
      return;
  }
}

void GestureRecognizer::on_end(const PointerEvent& e, std::vector<ActionEvent>& out) {
  const auto it = std::find_if(m_touches.begin(), m_touches.end(),
                               [&](const Touch& t) { return t.id == e.id; });
  if (it == m_touches.end()) return;
  const Touch ended = *it;
  m_touches.erase(it);

  if (m_mode == Mode::pressed) {
    const bool tap = e.phase == PointerPhase::up &&
                     e.time - ended.start_time <= m_settings.tap_max_duration &&
                     (!finite(e.pos) || view_distance(ended.start, e.pos, m_settings.view_aspect) <=
                                            m_settings.drag_slop);
    if (!tap) {
      m_have_tap = false;
    } else if (m_have_tap && ended.start_time - m_tap_up_time <= m_settings.double_tap_interval &&
               view_distance(m_tap_pos, ended.start, m_settings.view_aspect) <=
                   m_settings.tap_distance) {
      out.push_back(ActionEvent{"camera.reset", "", e.time});
      m_have_tap = false;  // a third tap starts a new pair
    } else {
      m_have_tap = true;
      m_tap_up_time = e.time;
      m_tap_pos = ended.start;
    }
  } else {
    m_have_tap = false;
  }

  if (m_touches.empty()) {
    m_mode = Mode::idle;
  } else if (m_mode == Mode::two_finger) {
    if (m_touches.size() >= 2) {
      if (ended.id == m_pair[0] || ended.id == m_pair[1]) begin_pair();
    } else {
      m_mode = Mode::after_two;
    }
  }
}

void GestureRecognizer::process(const PointerEvent& e, std::vector<ActionEvent>& out) {
  if (e.source != PointerSource::touch) return;
  switch (e.phase) {
    case PointerPhase::down:
      if (finite(e.pos)) on_down(e, out);
      return;
    case PointerPhase::move:
      if (finite(e.pos)) on_move(e, out);
      return;
    case PointerPhase::up:
    case PointerPhase::cancel:
      on_end(e, out);
      return;
  }
}

std::vector<ActionEvent> GestureRecognizer::process(const PointerEvent& e) {
  std::vector<ActionEvent> out;
  process(e, out);
  return out;
}

}  // namespace bs
