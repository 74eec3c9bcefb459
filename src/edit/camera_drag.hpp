#pragma once
// Camera navigation with a mouse or a pen: a drag orbits or pans the camera by the pointer's
// motion, in view widths (input/view_units.hpp), the units of camera.orbit / camera.pan, so
// a mouse drag and a finger drag of the same length move the camera alike.
//
// Per move, from the buttons and modifiers held then: the middle button, the primary and
// secondary buttons together, or Shift with either pans; otherwise a drag orbits. The
// editor uses it for right and middle drags with any tool and for every drag in play
// mode; the navigate tool for its primary-button drags. Several contacts may drag at once
// (each by its own motion). Deterministic: the same events give the same camera.
#include <cstdint>
#include <map>

#include <glm/vec2.hpp>

#include "input/pointer_event.hpp"
#include "model/camera.hpp"

namespace bs {

class CameraDrag {
public:
  // Applies the event of a dragging contact (down starts it, up/cancel ends it; moves of a
  // contact that is not down are ignored). `aspect`: the view's width / height.
  void apply(Camera& camera, const PointerEvent& e, float aspect);
  bool dragging(std::int32_t id) const { return m_last.count(id) != 0; }
  void clear() { m_last.clear(); }

  static bool pans(const PointerEvent& e);

private:
  std::map<std::int32_t, glm::vec2> m_last;  // contact id -> its last position
};

}  // namespace bs
