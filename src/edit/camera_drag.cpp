#include "edit/camera_drag.hpp"

#include "input/view_units.hpp"

namespace bs {

bool CameraDrag::pans(const PointerEvent& e) {
  if (e.buttons & kButtonMiddle) return true;
  const bool both = (e.buttons & kButtonPrimary) && (e.buttons & kButtonSecondary);
  return both || (e.modifiers & kModShift);
}

void CameraDrag::apply(Camera& camera, const PointerEvent& e, float aspect) {
  switch (e.phase) {
    case PointerPhase::down:
      m_last[e.id] = e.pos;
      return;
    case PointerPhase::move:
    case PointerPhase::up: {
      auto it = m_last.find(e.id);
      if (it == m_last.end()) return;
      const glm::vec2 d = to_view_widths(e.pos - it->second, aspect);
      it->second = e.pos;
      if (d != glm::vec2(0.0f)) {
        if (pans(e)) camera.pan(d);
        else camera.orbit(d);
      }
      if (e.phase == PointerPhase::up) m_last.erase(it);
      return;
    }
    case PointerPhase::cancel:
      m_last.erase(e.id);
      return;
  }
}

}  // namespace bs
