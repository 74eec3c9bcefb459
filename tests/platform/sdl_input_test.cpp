// SDL events -> device-neutral input. The events are built by hand: the mapping needs
// no video subsystem, so this runs anywhere.
#include "platform/sdl_input.hpp"

#include <SDL.h>
#include <gtest/gtest.h>

#include <set>

namespace bs {
namespace {

const glm::ivec2 kWindow{1000, 500};

SDL_Event mouse_button(Uint32 type, int x, int y, Uint8 button = SDL_BUTTON_LEFT, Uint32 which = 0) {
  SDL_Event e{};
  e.type = type;
  e.button.x = x;
  e.button.y = y;
  e.button.button = button;
  e.button.which = which;
  return e;
}

TEST(SdlInput, MouseButtonsBecomeMousePointerEventsNormalisedToTheView) {
  const auto t = translate_sdl_event(mouse_button(SDL_MOUSEBUTTONDOWN, 250, 125), kWindow, 1.5, false);
  const auto* p = std::get_if<PointerEvent>(&t);
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->source, PointerSource::mouse);
  EXPECT_EQ(p->phase, PointerPhase::down);
  EXPECT_FLOAT_EQ(p->pos.x, 0.25f);
  EXPECT_FLOAT_EQ(p->pos.y, 0.25f);
  EXPECT_DOUBLE_EQ(p->time, 1.5);
  const auto up = translate_sdl_event(mouse_button(SDL_MOUSEBUTTONUP, 2000, -5), kWindow, 2.0, false);
  ASSERT_TRUE(std::holds_alternative<PointerEvent>(up));
  EXPECT_EQ(std::get<PointerEvent>(up).phase, PointerPhase::up);
  EXPECT_EQ(std::get<PointerEvent>(up).pos, glm::vec2(1.0f, 0.0f)) << "clamped to the view";
}

TEST(SdlInput, TouchSynthesisedMouseAndOtherButtonsAreIgnored) {
  EXPECT_TRUE(std::holds_alternative<std::monostate>(
      translate_sdl_event(mouse_button(SDL_MOUSEBUTTONDOWN, 10, 10, SDL_BUTTON_LEFT, SDL_TOUCH_MOUSEID), kWindow, 0, false)));
  EXPECT_TRUE(std::holds_alternative<std::monostate>(
      translate_sdl_event(mouse_button(SDL_MOUSEBUTTONDOWN, 10, 10, SDL_BUTTON_RIGHT), kWindow, 0, false)));
}

TEST(SdlInput, FingersBecomeTouchEventsWithIdsApartFromMouseAndPen) {
  SDL_Event e{};
  e.type = SDL_FINGERDOWN;
  e.tfinger.fingerId = 3;
  e.tfinger.touchId = 1;
  e.tfinger.x = 0.3f;
  e.tfinger.y = 0.6f;
  e.tfinger.pressure = 0.8f;
  const auto t = translate_sdl_event(e, kWindow, 0, false);
  const auto* p = std::get_if<PointerEvent>(&t);
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->source, PointerSource::touch);
  EXPECT_EQ(p->phase, PointerPhase::down);
  EXPECT_GE(p->id, 1 << 20);
  EXPECT_FLOAT_EQ(p->pos.x, 0.3f);
  EXPECT_FLOAT_EQ(p->pressure, 0.8f);
  // Ten fingers at once: ten distinct ids.
  std::set<std::int32_t> ids;
  for (int f = 0; f < 10; ++f) {
    e.tfinger.fingerId = f;
    ids.insert(std::get<PointerEvent>(translate_sdl_event(e, kWindow, 0, false)).id);
  }
  EXPECT_EQ(ids.size(), 10u);
}

TEST(SdlInput, KeysMapToActionsAndEscapeQuitsOnlyOutsideTheKiosk) {
  SDL_Event e{};
  e.type = SDL_KEYDOWN;
  e.key.keysym.sym = SDLK_z;
  e.key.keysym.mod = KMOD_LCTRL;
  auto t = translate_sdl_event(e, kWindow, 0, true);
  ASSERT_TRUE(std::holds_alternative<ActionEvent>(t));
  EXPECT_EQ(std::get<ActionEvent>(t).name, "edit.undo");
  e.key.keysym.mod = KMOD_LCTRL | KMOD_LSHIFT;
  EXPECT_EQ(std::get<ActionEvent>(translate_sdl_event(e, kWindow, 0, true)).name, "edit.redo");
  e.key.keysym.sym = SDLK_ESCAPE;
  e.key.keysym.mod = 0;
  EXPECT_TRUE(std::holds_alternative<std::monostate>(translate_sdl_event(e, kWindow, 0, true)));
  EXPECT_TRUE(std::holds_alternative<QuitRequest>(translate_sdl_event(e, kWindow, 0, false)));
}

TEST(SdlInput, WheelZoomsTheCamera) {
  SDL_Event e{};
  e.type = SDL_MOUSEWHEEL;
  e.wheel.preciseY = 1.0f;
  const auto t = translate_sdl_event(e, kWindow, 0, false);
  ASSERT_TRUE(std::holds_alternative<ActionEvent>(t));
  EXPECT_EQ(std::get<ActionEvent>(t).name, "camera.zoom");
  EXPECT_GT(std::stod(std::get<ActionEvent>(t).value), 1.0);
}

}  // namespace
}  // namespace bs
