#include "platform/sdl_input.hpp"

#include <SDL.h>

#include <algorithm>

namespace bs {

namespace {

constexpr std::int32_t kTouchIdBase = 1 << 20;  // keeps finger ids clear of pen and mouse ids

glm::vec2 normalise(int x, int y, glm::ivec2 size) {
  const float w = float(std::max(size.x, 1)), h = float(std::max(size.y, 1));
  return {std::clamp(float(x) / w, 0.0f, 1.0f), std::clamp(float(y) / h, 0.0f, 1.0f)};
}

}  // namespace

SdlTranslation translate_sdl_event(const SDL_Event& e, glm::ivec2 window_size, double time, bool kiosk) {
  switch (e.type) {
    case SDL_QUIT:
      return QuitRequest{};
    case SDL_MOUSEBUTTONDOWN:
    case SDL_MOUSEBUTTONUP: {
      if (e.button.which == SDL_TOUCH_MOUSEID || e.button.button != SDL_BUTTON_LEFT) return {};
      PointerEvent p;
      p.id = 0;
      p.source = PointerSource::mouse;
      p.phase = e.type == SDL_MOUSEBUTTONDOWN ? PointerPhase::down : PointerPhase::up;
      p.pos = normalise(e.button.x, e.button.y, window_size);
      p.time = time;
      return p;
    }
    case SDL_MOUSEMOTION: {
      if (e.motion.which == SDL_TOUCH_MOUSEID) return {};
      PointerEvent p;
      p.id = 0;
      p.source = PointerSource::mouse;
      p.phase = PointerPhase::move;
      p.pos = normalise(e.motion.x, e.motion.y, window_size);
      p.time = time;
      return p;
    }
    case SDL_MOUSEWHEEL: {
      const float y = e.wheel.preciseY;
      if (y == 0) return {};
      return ActionEvent{"camera.zoom", std::to_string(y > 0 ? 1.1 : 1.0 / 1.1), time};
    }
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
      return p;
    }
    case SDL_KEYDOWN: {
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
