#include "input/palm_filter.hpp"

#include "input/view_units.hpp"

namespace bs {

void PalmFilter::reset() {
  m_pens_down.clear();
  m_seen_pen = false;
  m_last_pen_time = 0.0;
  m_last_pen_pos = glm::vec2(0.0f);
  m_active.clear();
  m_rejected.clear();
}

bool PalmFilter::pen_near(double time) const {
  if (!m_pens_down.empty()) return true;
  // Also near when the pen event is "later" than the touch (clocks of two devices).
  return m_seen_pen && time - m_last_pen_time <= m_settings.pen_near_time;
}

bool PalmFilter::is_palm(const PointerEvent& e) const {
  if (!pen_near(e.time)) return false;
  if (e.size >= m_settings.palm_size) return true;
  return e.size == 0.0f &&
         view_distance(e.pos, m_last_pen_pos, m_settings.view_aspect) <= m_settings.palm_radius;
}

void PalmFilter::cancel(std::int32_t id, glm::vec2 pos, double time, std::vector<PointerEvent>& out) {
  PointerEvent c;
  c.id = id;
  c.source = PointerSource::touch;
  c.phase = PointerPhase::cancel;
  c.pos = pos;
  c.time = time;
  out.push_back(c);
  m_rejected.insert(id);
}

void PalmFilter::on_pen(const PointerEvent& e, std::vector<PointerEvent>& out) {
  if (e.phase == PointerPhase::down) {
    for (const auto& [id, pos] : m_active) cancel(id, pos, e.time, out);
    m_active.clear();
    m_pens_down.insert(e.id);
  } else if (e.phase == PointerPhase::up || e.phase == PointerPhase::cancel) {
    m_pens_down.erase(e.id);
  }
  m_seen_pen = true;
  m_last_pen_time = e.time;
  m_last_pen_pos = e.pos;
  out.push_back(e);
}

void PalmFilter::on_touch(const PointerEvent& e, std::vector<PointerEvent>& out) {
  switch (e.phase) {
    case PointerPhase::down:
      // A second down for a live id means its up was lost; start the contact afresh.
      m_active.erase(e.id);
      m_rejected.erase(e.id);
      if (is_palm(e)) {
        m_rejected.insert(e.id);
        return;
      }
      m_active[e.id] = e.pos;
      out.push_back(e);
      return;
    case PointerPhase::move: {
      if (m_rejected.count(e.id)) return;
      auto it = m_active.find(e.id);
      if (it != m_active.end()) {
        if (e.size >= m_settings.palm_size && pen_near(e.time)) {
          m_active.erase(it);
          cancel(e.id, e.pos, e.time, out);
          return;
        }
        it->second = e.pos;
      }
      out.push_back(e);
      return;
    }
    case PointerPhase::up:
    case PointerPhase::cancel:
      if (m_rejected.erase(e.id)) return;
      m_active.erase(e.id);
      out.push_back(e);
      return;
  }
}

void PalmFilter::process(const PointerEvent& e, std::vector<PointerEvent>& out) {
  switch (e.source) {
    case PointerSource::pen: on_pen(e, out); return;
    case PointerSource::touch: on_touch(e, out); return;
    case PointerSource::mouse: out.push_back(e); return;
  }
}

std::vector<PointerEvent> PalmFilter::process(const PointerEvent& e) {
  std::vector<PointerEvent> out;
  process(e, out);
  return out;
}

}  // namespace bs
