// SDL events -> device-neutral input. The events are built by hand: the mapping needs
// no video subsystem, so this runs anywhere.
#include "platform/sdl_input.hpp"

#include <SDL.h>
#include <gtest/gtest.h>

#include <cmath>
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

SDL_Event press(Uint8 button, int x = 500, int y = 250) { return mouse_button(SDL_MOUSEBUTTONDOWN, x, y, button); }
SDL_Event release(Uint8 button, int x = 500, int y = 250) { return mouse_button(SDL_MOUSEBUTTONUP, x, y, button); }

SDL_Event motion(int x, int y, Uint32 which = 0) {
  SDL_Event e{};
  e.type = SDL_MOUSEMOTION;
  e.motion.x = x;
  e.motion.y = y;
  e.motion.which = which;
  return e;
}

SDL_Event key(Uint32 type, SDL_Keycode sym, Uint16 mod) {
  SDL_Event e{};
  e.type = type;
  e.key.keysym.sym = sym;
  e.key.keysym.mod = mod;
  return e;
}

SDL_Event wheel(float precise_y, Uint32 direction = SDL_MOUSEWHEEL_NORMAL, Sint32 y = 0) {
  SDL_Event e{};
  e.type = SDL_MOUSEWHEEL;
  e.wheel.preciseY = precise_y;
  e.wheel.y = y;
  e.wheel.direction = direction;
  return e;
}

// The pointer event a translation holds; fails the test when it holds something else.
PointerEvent pointer(const SdlTranslation& t) {
  const auto* p = std::get_if<PointerEvent>(&t);
  EXPECT_NE(p, nullptr);
  return p ? *p : PointerEvent{};
}

bool nothing(const SdlTranslation& t) { return std::holds_alternative<std::monostate>(t); }

double zoom_factor(const SdlTranslation& t) {
  const auto* a = std::get_if<ActionEvent>(&t);
  EXPECT_NE(a, nullptr);
  if (!a) return 0.0;
  EXPECT_EQ(a->name, "camera.zoom");
  return std::stod(a->value);
}

TEST(SdlInput, MouseButtonsBecomeMousePointerEventsNormalisedToTheView) {
  SdlInput in;
  const PointerEvent down = pointer(in.translate(mouse_button(SDL_MOUSEBUTTONDOWN, 250, 125), kWindow, 1.5, false));
  EXPECT_EQ(down.source, PointerSource::mouse);
  EXPECT_EQ(down.phase, PointerPhase::down);
  EXPECT_FLOAT_EQ(down.pos.x, 0.25f);
  EXPECT_FLOAT_EQ(down.pos.y, 0.25f);
  EXPECT_DOUBLE_EQ(down.time, 1.5);
  const PointerEvent up = pointer(in.translate(mouse_button(SDL_MOUSEBUTTONUP, 2000, -5), kWindow, 2.0, false));
  EXPECT_EQ(up.phase, PointerPhase::up);
  EXPECT_EQ(up.pos, glm::vec2(1.0f, 0.0f)) << "clamped to the view";
}

// One press-drag-release per button: each is a contact of its own with that button.
TEST(SdlInput, EachButtonDragsAsAContactCarryingItsButton) {
  const std::pair<Uint8, std::uint8_t> buttons[] = {
      {SDL_BUTTON_LEFT, kButtonPrimary}, {SDL_BUTTON_RIGHT, kButtonSecondary}, {SDL_BUTTON_MIDDLE, kButtonMiddle}};
  for (const auto& [sdl, bit] : buttons) {
    SdlInput in;
    const PointerEvent down = pointer(in.translate(press(sdl, 100, 100), kWindow, 0, false));
    EXPECT_EQ(down.phase, PointerPhase::down);
    EXPECT_EQ(down.buttons, bit);
    EXPECT_EQ(in.mouse_buttons(), bit);
    const PointerEvent move = pointer(in.translate(motion(300, 200), kWindow, 0.1, false));
    EXPECT_EQ(move.phase, PointerPhase::move);
    EXPECT_EQ(move.buttons, bit);
    EXPECT_FLOAT_EQ(move.pos.x, 0.3f);
    EXPECT_FLOAT_EQ(move.pos.y, 0.4f);
    const PointerEvent up = pointer(in.translate(release(sdl, 300, 200), kWindow, 0.2, false));
    EXPECT_EQ(up.phase, PointerPhase::up);
    EXPECT_EQ(up.buttons, bit) << "up reports the buttons held just before";
    EXPECT_EQ(up.id, down.id);
    EXPECT_EQ(in.mouse_buttons(), 0);
  }
}

TEST(SdlInput, ChordsStayOneContactWhoseButtonsChange) {
  SdlInput in;
  EXPECT_EQ(pointer(in.translate(press(SDL_BUTTON_LEFT), kWindow, 0, false)).phase, PointerPhase::down);
  PointerEvent p = pointer(in.translate(press(SDL_BUTTON_RIGHT), kWindow, 0, false));
  EXPECT_EQ(p.phase, PointerPhase::move) << "a second button does not start a second contact";
  EXPECT_EQ(p.buttons, kButtonPrimary | kButtonSecondary);
  p = pointer(in.translate(motion(600, 250), kWindow, 0, false));
  EXPECT_EQ(p.buttons, kButtonPrimary | kButtonSecondary);
  EXPECT_TRUE(nothing(in.translate(press(SDL_BUTTON_RIGHT), kWindow, 0, false))) << "a repeated press";
  p = pointer(in.translate(release(SDL_BUTTON_LEFT), kWindow, 0, false));
  EXPECT_EQ(p.phase, PointerPhase::move);
  EXPECT_EQ(p.buttons, kButtonSecondary);
  p = pointer(in.translate(press(SDL_BUTTON_MIDDLE), kWindow, 0, false));
  EXPECT_EQ(p.phase, PointerPhase::move);
  EXPECT_EQ(p.buttons, kButtonSecondary | kButtonMiddle);
  EXPECT_EQ(pointer(in.translate(release(SDL_BUTTON_RIGHT), kWindow, 0, false)).buttons, kButtonMiddle);
  p = pointer(in.translate(release(SDL_BUTTON_MIDDLE), kWindow, 0, false));
  EXPECT_EQ(p.phase, PointerPhase::up);
  EXPECT_EQ(p.buttons, kButtonMiddle);
  EXPECT_TRUE(nothing(in.translate(release(SDL_BUTTON_LEFT), kWindow, 0, false))) << "nothing held";
}

TEST(SdlInput, MotionWithNoButtonIsAHover) {
  SdlInput in;
  const PointerEvent p = pointer(in.translate(motion(100, 50), kWindow, 0, false));
  EXPECT_EQ(p.phase, PointerPhase::move);
  EXPECT_EQ(p.source, PointerSource::mouse);
  EXPECT_EQ(p.buttons, 0);
  EXPECT_FLOAT_EQ(p.pos.x, 0.1f);
}

TEST(SdlInput, TouchSynthesisedMouseAndOtherButtonsAreIgnored) {
  SdlInput in;
  EXPECT_TRUE(nothing(in.translate(mouse_button(SDL_MOUSEBUTTONDOWN, 10, 10, SDL_BUTTON_LEFT, SDL_TOUCH_MOUSEID),
                                   kWindow, 0, false)));
  EXPECT_TRUE(nothing(in.translate(mouse_button(SDL_MOUSEBUTTONDOWN, 10, 10, SDL_BUTTON_RIGHT, SDL_TOUCH_MOUSEID),
                                   kWindow, 0, false)));
  EXPECT_TRUE(nothing(in.translate(motion(10, 10, SDL_TOUCH_MOUSEID), kWindow, 0, false)));
  EXPECT_EQ(in.mouse_buttons(), 0) << "a finger never opens a mouse contact";
  EXPECT_TRUE(nothing(in.translate(press(SDL_BUTTON_X1), kWindow, 0, false)));
  EXPECT_TRUE(nothing(in.translate(press(SDL_BUTTON_X2), kWindow, 0, false)));
  EXPECT_EQ(in.mouse_buttons(), 0);
  SDL_Event w = wheel(1.0f);
  w.wheel.which = SDL_TOUCH_MOUSEID;
  EXPECT_TRUE(nothing(in.translate(w, kWindow, 0, false)));
}

TEST(SdlInput, ModifiersFollowTheKeyEventsInOrder) {
  SdlInput in;
  EXPECT_EQ(pointer(in.translate(motion(10, 10), kWindow, 0, false)).modifiers, 0);
  in.translate(key(SDL_KEYDOWN, SDLK_LSHIFT, KMOD_LSHIFT), kWindow, 0, false);
  PointerEvent p = pointer(in.translate(press(SDL_BUTTON_LEFT), kWindow, 0, false));
  EXPECT_EQ(p.modifiers, kModShift);
  in.translate(key(SDL_KEYDOWN, SDLK_RCTRL, KMOD_LSHIFT | KMOD_RCTRL), kWindow, 0, false);
  EXPECT_EQ(pointer(in.translate(motion(20, 20), kWindow, 0, false)).modifiers, kModShift | kModCtrl);
  in.translate(key(SDL_KEYUP, SDLK_LSHIFT, KMOD_RCTRL), kWindow, 0, false);
  EXPECT_EQ(pointer(in.translate(motion(30, 30), kWindow, 0, false)).modifiers, kModCtrl);
  in.translate(key(SDL_KEYDOWN, SDLK_LALT, KMOD_RCTRL | KMOD_LALT | KMOD_NUM), kWindow, 0, false);
  EXPECT_EQ(in.modifiers(), kModCtrl | kModAlt) << "locks are not modifiers";
  p = pointer(in.translate(release(SDL_BUTTON_LEFT), kWindow, 0, false));
  EXPECT_EQ(p.phase, PointerPhase::up);
  EXPECT_EQ(p.modifiers, kModCtrl | kModAlt);
  in.translate(key(SDL_KEYUP, SDLK_LALT, KMOD_RCTRL), kWindow, 0, false);
  in.translate(key(SDL_KEYUP, SDLK_RCTRL, KMOD_NONE), kWindow, 0, false);
  EXPECT_EQ(in.modifiers(), 0);
  EXPECT_EQ(modifiers_from_sdl(KMOD_RSHIFT | KMOD_LALT | KMOD_CAPS | KMOD_GUI), kModShift | kModAlt);
}

TEST(SdlInput, FingersBecomeTouchEventsWithIdsApartFromMouseAndPen) {
  SdlInput in;
  SDL_Event e{};
  e.type = SDL_FINGERDOWN;
  e.tfinger.fingerId = 3;
  e.tfinger.touchId = 1;
  e.tfinger.x = 0.3f;
  e.tfinger.y = 0.6f;
  e.tfinger.pressure = 0.8f;
  const PointerEvent p = pointer(in.translate(e, kWindow, 0, false));
  EXPECT_EQ(p.source, PointerSource::touch);
  EXPECT_EQ(p.phase, PointerPhase::down);
  EXPECT_GE(p.id, 1 << 20);
  EXPECT_FLOAT_EQ(p.pos.x, 0.3f);
  EXPECT_FLOAT_EQ(p.pressure, 0.8f);
  // Ten fingers at once: ten distinct ids.
  std::set<std::int32_t> ids;
  for (int f = 0; f < 10; ++f) {
    e.tfinger.fingerId = f;
    ids.insert(pointer(in.translate(e, kWindow, 0, false)).id);
  }
  EXPECT_EQ(ids.size(), 10u);
}

TEST(SdlInput, KeysMapToActionsAndEscapeQuitsOnlyOutsideTheKiosk) {
  SdlInput in;
  auto t = in.translate(key(SDL_KEYDOWN, SDLK_z, KMOD_LCTRL), kWindow, 0, true);
  ASSERT_TRUE(std::holds_alternative<ActionEvent>(t));
  EXPECT_EQ(std::get<ActionEvent>(t).name, "edit.undo");
  EXPECT_EQ(std::get<ActionEvent>(in.translate(key(SDL_KEYDOWN, SDLK_z, KMOD_LCTRL | KMOD_LSHIFT), kWindow, 0, true)).name,
            "edit.redo");
  EXPECT_TRUE(nothing(in.translate(key(SDL_KEYDOWN, SDLK_ESCAPE, 0), kWindow, 0, true)));
  EXPECT_TRUE(std::holds_alternative<QuitRequest>(in.translate(key(SDL_KEYDOWN, SDLK_ESCAPE, 0), kWindow, 0, false)));
}

TEST(SdlInput, WheelAwayFromTheUserZoomsInByATenthPerNotch) {
  SdlInput in;
  EXPECT_DOUBLE_EQ(zoom_factor(in.translate(wheel(1.0f), kWindow, 0, false)), 1.1);
  EXPECT_NEAR(zoom_factor(in.translate(wheel(-1.0f), kWindow, 0, false)), 1.0 / 1.1, 1e-12);
  EXPECT_NEAR(zoom_factor(in.translate(wheel(3.0f), kWindow, 0, false)), 1.1 * 1.1 * 1.1, 1e-12);
  // Three notches in one event zoom as much as three events of one notch.
  double product = 1.0;
  for (int i = 0; i < 3; ++i) product *= zoom_factor(in.translate(wheel(1.0f), kWindow, 0, false));
  EXPECT_NEAR(product, zoom_factor(in.translate(wheel(3.0f), kWindow, 0, false)), 1e-12);
  // An event without preciseY (built by older code) still zooms by its whole notches.
  EXPECT_NEAR(zoom_factor(in.translate(wheel(0.0f, SDL_MOUSEWHEEL_NORMAL, -2), kWindow, 0, false)), 1.0 / 1.21, 1e-12);
}

TEST(SdlInput, FlippedWheelsAreTurnedBackToThePhysicalDirection) {
  SdlInput in;
  // "Natural scrolling" reports rolling away from the user as negative, with the flag.
  EXPECT_DOUBLE_EQ(zoom_factor(in.translate(wheel(-1.0f, SDL_MOUSEWHEEL_FLIPPED), kWindow, 0, false)), 1.1);
  EXPECT_NEAR(zoom_factor(in.translate(wheel(2.0f, SDL_MOUSEWHEEL_FLIPPED), kWindow, 0, false)), 1.0 / 1.21, 1e-12);
}

TEST(SdlInput, FractionalWheelsZoomByTheMatchingPower) {
  SdlInput in;
  const double half = zoom_factor(in.translate(wheel(0.5f), kWindow, 0, false));
  EXPECT_NEAR(half, std::sqrt(1.1), 1e-12);
  EXPECT_NEAR(half * half, 1.1, 1e-12);
  const double tiny = zoom_factor(in.translate(wheel(-0.125f), kWindow, 0, false));
  EXPECT_LT(tiny, 1.0);
  EXPECT_GT(tiny, 0.98);
}

TEST(SdlInput, WheelWithoutVerticalMotionOrWithGarbageDoesNothingSilly) {
  SdlInput in;
  SDL_Event sideways = wheel(0.0f);
  sideways.wheel.preciseX = 1.0f;
  sideways.wheel.x = 1;
  EXPECT_TRUE(nothing(in.translate(sideways, kWindow, 0, false)));
  EXPECT_TRUE(nothing(in.translate(wheel(std::nanf("")), kWindow, 0, false)));
  EXPECT_TRUE(nothing(in.translate(wheel(INFINITY), kWindow, 0, false)));
  // A runaway wheel is held to kMaxWheelNotchesPerEvent.
  const double big = zoom_factor(in.translate(wheel(1e6f), kWindow, 0, false));
  EXPECT_NEAR(big, std::pow(1.1, kMaxWheelNotchesPerEvent), 1e-9);
  EXPECT_GT(zoom_factor(in.translate(wheel(-1e6f), kWindow, 0, false)), 0.0);
}

TEST(SdlInput, WhileThePenOwnsThePointerTheMouseIsDroppedAndAnOpenContactCancelled) {
  SdlInput in;
  in.translate(press(SDL_BUTTON_RIGHT, 100, 100), kWindow, 0, false);
  in.translate(motion(200, 100), kWindow, 0.1, false);
  const auto cancel = in.set_mouse_suppressed(true, 0.2);
  ASSERT_TRUE(cancel.has_value());
  EXPECT_EQ(cancel->phase, PointerPhase::cancel);
  EXPECT_EQ(cancel->buttons, kButtonSecondary);
  EXPECT_FLOAT_EQ(cancel->pos.x, 0.2f);
  EXPECT_DOUBLE_EQ(cancel->time, 0.2);
  EXPECT_FALSE(in.set_mouse_suppressed(true, 0.3).has_value()) << "only once";
  // The pen's duplicates.
  EXPECT_TRUE(nothing(in.translate(motion(300, 100), kWindow, 0.3, false)));
  EXPECT_TRUE(nothing(in.translate(press(SDL_BUTTON_LEFT), kWindow, 0.3, false)));
  EXPECT_TRUE(nothing(in.translate(release(SDL_BUTTON_LEFT), kWindow, 0.3, false)));
  // The wheel and fingers are not the pen's.
  EXPECT_DOUBLE_EQ(zoom_factor(in.translate(wheel(1.0f), kWindow, 0.3, false)), 1.1);
  // The pen leaves: the real mouse works again; a release of the button held when the
  // pen came is no contact's.
  EXPECT_FALSE(in.set_mouse_suppressed(false, 0.4).has_value());
  EXPECT_TRUE(nothing(in.translate(release(SDL_BUTTON_RIGHT), kWindow, 0.4, false)));
  EXPECT_EQ(pointer(in.translate(motion(10, 10), kWindow, 0.5, false)).buttons, 0);
  EXPECT_EQ(pointer(in.translate(press(SDL_BUTTON_LEFT), kWindow, 0.5, false)).phase, PointerPhase::down);
  // Suppression starting with no contact open cancels nothing.
  SdlInput idle;
  EXPECT_FALSE(idle.set_mouse_suppressed(true, 0).has_value());
}

TEST(SdlInput, LosingTheKeyboardFocusMidDragCancelsTheContact) {
  SdlInput in;
  in.translate(press(SDL_BUTTON_LEFT, 100, 100), kWindow, 0, false);
  SDL_Event e{};
  e.type = SDL_WINDOWEVENT;
  e.window.event = SDL_WINDOWEVENT_FOCUS_LOST;
  const PointerEvent c = pointer(in.translate(e, kWindow, 1, false));
  EXPECT_EQ(c.phase, PointerPhase::cancel);
  EXPECT_EQ(c.buttons, kButtonPrimary);
  EXPECT_EQ(in.mouse_buttons(), 0);
  EXPECT_TRUE(nothing(in.translate(release(SDL_BUTTON_LEFT), kWindow, 1, false)));
  EXPECT_TRUE(nothing(in.translate(e, kWindow, 1, false))) << "nothing open, nothing to cancel";
}

}  // namespace
}  // namespace bs
