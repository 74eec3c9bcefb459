#include "platform/sdl_input.hpp"

#include <SDL.h>

#include <algorithm>
#include <cmath>

#include "core/number_text.hpp"

namespace bs {

namespace {

constexpr std::int32_t kTouchIdBase = 1 << 20;  // keeps finger ids clear of pen and mouse ids
constexpr std::int32_t kMouseId = 0;

glm::vec2 normalise(int x, int y, glm::ivec2 size) {
  const float w = float(std::max(size.x, 1)), h = float(std::max(size.y, 1));
  return {std::clamp(float(x) / w, 0.0f, 1.0f), std::clamp(float(y) / h, 0.0f, 1.0f)};
}

std::uint8_t button_bit(Uint8 sdl_button) {
  switch (sdl_button) {
    case SDL_BUTTON_LEFT: return kButtonPrimary;
    case SDL_BUTTON_RIGHT: return kButtonSecondary;
    case SDL_BUTTON_MIDDLE: return kButtonMiddle;
    default: return 0;  // back, forward: nothing here
  }
}

std::optional<ActionEvent> wheel_zoom(const SDL_MouseWheelEvent& w, double time) {
  // preciseY (SDL 2.0.18+) carries fractional notches of smooth wheels and touchpads;
  // an event built without it still has the whole notches in y.
  double notches = w.preciseY != 0.0f ? double(w.preciseY) : double(w.y);
  if (!std::isfinite(notches) || notches == 0.0) return std::nullopt;
  if (w.direction == SDL_MOUSEWHEEL_FLIPPED) notches = -notches;  // back to the physical direction
  notches = std::clamp(notches, -kMaxWheelNotchesPerEvent, kMaxWheelNotchesPerEvent);
  return ActionEvent{"camera.zoom", format_double(std::pow(kWheelZoomPerNotch, notches)), time};
}

}  // namespace

std::uint8_t modifiers_from_sdl(unsigned sdl_mod) {
  std::uint8_t m = 0;
  if (sdl_mod & KMOD_SHIFT) m |= kModShift;
  if (sdl_mod & KMOD_CTRL) m |= kModCtrl;
  if (sdl_mod & KMOD_ALT) m |= kModAlt;
  return m;
}

PointerEvent SdlInput::mouse_event(PointerPhase phase, glm::vec2 pos, std::uint8_t buttons, double time) const {
  PointerEvent p;
  p.id = kMouseId;
  p.source = PointerSource::mouse;
  p.phase = phase;
  p.pos = pos;
  p.time = time;
  p.buttons = buttons;
  p.modifiers = m_modifiers;
  return p;
}

std::optional<PointerEvent> SdlInput::set_mouse_suppressed(bool suppressed, double time) {
  const bool starts = suppressed && !m_suppressed;
  m_suppressed = suppressed;
  if (!starts || m_held == 0) return std::nullopt;
  const std::uint8_t held = m_held;
  m_held = 0;
  return mouse_event(PointerPhase::cancel, m_last_pos, held, time);
}

SdlTranslation SdlInput::mouse_button(const SDL_Event& e, glm::ivec2 window_size, double time) {
  // Mouse events that SDL synthesises from touch are the fingers' (they come as finger
  // events too); the window turns that synthesis off, this is the second guard.
  if (e.button.which == SDL_TOUCH_MOUSEID || m_suppressed) return {};
  const std::uint8_t bit = button_bit(e.button.button);
  if (bit == 0) return {};
  const glm::vec2 pos = normalise(e.button.x, e.button.y, window_size);
  const std::uint8_t before = m_held;
  if (e.type == SDL_MOUSEBUTTONDOWN) {
    if (before & bit) return {};  // already held (a repeated press)
    m_held = before | bit;
    m_last_pos = pos;
    return mouse_event(before == 0 ? PointerPhase::down : PointerPhase::move, pos, m_held, time);
  }
  // A release of a button this contact does not hold: pressed before the window had the
  // pointer, or while the pen owned it.
  if (!(before & bit)) return {};
  m_held = before & std::uint8_t(~bit);
  m_last_pos = pos;
  return m_held == 0 ? mouse_event(PointerPhase::up, pos, before, time)
                     : mouse_event(PointerPhase::move, pos, m_held, time);
}

SdlTranslation SdlInput::translate(const SDL_Event& e, glm::ivec2 window_size, double time, bool kiosk) {
  switch (e.type) {
    case SDL_QUIT:
      return QuitRequest{};
    case SDL_MOUSEBUTTONDOWN:
    case SDL_MOUSEBUTTONUP:
      return mouse_button(e, window_size, time);
    case SDL_MOUSEMOTION: {
      if (e.motion.which == SDL_TOUCH_MOUSEID || m_suppressed) return {};
      const glm::vec2 pos = normalise(e.motion.x, e.motion.y, window_size);
      if (m_held != 0) m_last_pos = pos;
      return mouse_event(PointerPhase::move, pos, m_held, time);  // m_held 0: a hover
    }
    case SDL_MOUSEWHEEL: {
      if (e.wheel.which == SDL_TOUCH_MOUSEID) return {};
      if (auto a = wheel_zoom(e.wheel, time)) return *a;
      return {};
    }
    case SDL_WINDOWEVENT:
      if (e.window.event == SDL_WINDOWEVENT_FOCUS_GAINED) {
        // Modifiers pressed or let go while another window had the keyboard.
        m_modifiers = modifiers_from_sdl(unsigned(SDL_GetModState()));
      } else if (e.window.event == SDL_WINDOWEVENT_FOCUS_LOST && m_held != 0) {
        // The button-up may go to another window (a window switch mid-drag): end the
        // contact here rather than leave it open.
        const std::uint8_t held = m_held;
        m_held = 0;
        return mouse_event(PointerPhase::cancel, m_last_pos, held, time);
      }
      return {};
    case SDL_FINGERDOWN:
    case SDL_FINGERMOTION:
    case SDL_FINGERUP: {
      PointerEvent p;
      // SDL finger ids are 64-bit and per device; fold device and finger together.
      p.id = kTouchIdBase + std::int32_t((std::uint64_t(e.tfinger.fingerId) * 31u + std::uint64_t(e.tfinger.touchId)) & 0xfffff);
      p.source = PointerSource::touch;
      p.phase = e.type == SDL_FINGERDOWN ? PointerPhase::down : e.type == SDL_FINGERUP ? PointerPhase::up : PointerPhase::move;
      p.pos = {std::clamp(e.tfinger.x, 0.0f, 1.0f), std::clamp(e.tfinger.y, 0.0f, 1.0f)};
      p.pressure = std::clamp(e.tfinger.pressure, 0.0f, 1.0f);
      p.time = time;
      p.modifiers = m_modifiers;
      return p;
    }
    case SDL_KEYUP:
      // keysym.mod is the state after this key (SDL updates it before queueing), so the
      // modifiers follow the event stream's order, not the time it is read.
      m_modifiers = modifiers_from_sdl(e.key.keysym.mod);
      return {};
    case SDL_KEYDOWN: {
      m_modifiers = modifiers_from_sdl(e.key.keysym.mod);
      const auto key = e.key.keysym.sym;
      const bool ctrl = (e.key.keysym.mod & KMOD_CTRL) != 0;
      const bool shift = (e.key.keysym.mod & KMOD_SHIFT) != 0;
      if (key == SDLK_ESCAPE && !kiosk) return QuitRequest{};
      if (ctrl && key == SDLK_z) return ActionEvent{shift ? "edit.redo" : "edit.undo", "", time};
      if (ctrl && key == SDLK_y) return ActionEvent{"edit.redo", "", time};
      if (key == SDLK_SPACE) return ActionEvent{"timeline.toggle", "", time};
      return {};
    }
    default:
      return {};
  }
}

}  // namespace bs
