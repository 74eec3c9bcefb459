#pragma once
// SDL events -> device-neutral input. Mouse buttons and motion become mouse pointer
// events, fingers become touch pointer events (SDL gives them normalised already), and a
// few keys become actions for desktop use. SDL2 has no pen API: on boards, pens come
// through LibinputSource instead.
#include <optional>
#include <variant>

#include <glm/vec2.hpp>

#include "input/pointer_event.hpp"

union SDL_Event;

namespace bs {

struct QuitRequest {};
using SdlTranslation = std::variant<std::monostate, PointerEvent, ActionEvent, QuitRequest>;

// `window_size` in window coordinates (mouse positions are in those); `time` is the
// simulation time the event is stamped with; `kiosk` ignores keys that would quit.
SdlTranslation translate_sdl_event(const SDL_Event& e, glm::ivec2 window_size, double time, bool kiosk);

}  // namespace bs
