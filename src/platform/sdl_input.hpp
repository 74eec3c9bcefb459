#pragma once
// SDL events -> device-neutral input. Mouse buttons and motion become mouse pointer
// events, fingers become touch pointer events (SDL gives them normalised already), the
// wheel zooms the camera and a few keys become actions for desktop use. SDL2 has no pen
// API: a pen tablet comes as a plain mouse, so pressure, tilt and the eraser end come
// through LibinputSource instead (platform/libinput_source.hpp).
//
// The mouse, the way desktop tools treat it: a contact (id 0) starts ("down") at the
// first button press, its moves carry the buttons held (`buttons`: left primary, right
// secondary, middle middle), a second button pressed or released while another is held
// is a move with the new `buttons`, and the contact ends ("up", `buttons` those held just
// before) when the last button is released. Motion with no button held is a hover move
// with `buttons` 0. Other buttons (back, forward) are ignored. Every pointer event
// carries the keyboard modifiers held at that point of the event stream.
//
// The wheel is camera.zoom with a factor of kWheelZoomPerNotch per notch, > 1 when the
// wheel rolls away from the user (zoom in, as docs/actions.md defines camera.zoom);
// fractional (precise) wheels zoom by the matching power, and "natural scrolling"
// (SDL_MOUSEWHEEL_FLIPPED) is turned back into the physical direction.
#include <cstdint>
#include <optional>
#include <variant>

#include <glm/vec2.hpp>

#include "input/pointer_event.hpp"

union SDL_Event;

namespace bs {

struct QuitRequest {};
using SdlTranslation = std::variant<std::monostate, PointerEvent, ActionEvent, QuitRequest>;

inline constexpr double kWheelZoomPerNotch = 1.1;
inline constexpr double kMaxWheelNotchesPerEvent = 10.0;  // a runaway wheel cannot fling the camera

// The PointerEvent modifier bits of an SDL modifier state (SDL_Keymod).
std::uint8_t modifiers_from_sdl(unsigned sdl_mod);

class SdlInput {
public:
  // `window_size` in window coordinates (mouse positions are in those); `time` is the
  // simulation time the event is stamped with; `kiosk` ignores keys that would quit.
  SdlTranslation translate(const SDL_Event& e, glm::ivec2 window_size, double time, bool kiosk);

  // While a pen read through libinput owns the system pointer, SDL's mouse events are
  // that pen's duplicates (SDL2 cannot tell a tablet's pointer from a mouse's) and are
  // dropped; the wheel, keys and fingers still pass. A mouse contact open when this
  // starts is cancelled (returned, to be fed like any event): it is most likely the
  // pen's own press that reached SDL before libinput reported the pen in proximity.
  std::optional<PointerEvent> set_mouse_suppressed(bool suppressed, double time);
  bool mouse_suppressed() const { return m_suppressed; }

  // The keyboard modifiers as of the last event translated (for the pen's events, which
  // libinput delivers without them).
  std::uint8_t modifiers() const { return m_modifiers; }
  // The buttons of the open mouse contact; 0 when there is none.
  std::uint8_t mouse_buttons() const { return m_held; }

private:
  SdlTranslation mouse_button(const SDL_Event& e, glm::ivec2 window_size, double time);
  PointerEvent mouse_event(PointerPhase phase, glm::vec2 pos, std::uint8_t buttons, double time) const;

  std::uint8_t m_held = 0;  // buttons of the open mouse contact
  glm::vec2 m_last_pos{0.0f};
  std::uint8_t m_modifiers = 0;
  bool m_suppressed = false;
};

}  // namespace bs
