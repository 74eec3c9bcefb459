#include "input/libinput_translate.hpp"

#include <cmath>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "input/palm_filter.hpp"

namespace bs {
namespace {

RawTabletTool tool(RawTabletKind kind, std::uint64_t usec, double x, double y, double pressure = 0.5) {
  RawTabletTool r;
  r.kind = kind;
  r.x = x;
  r.y = y;
  r.has_pressure = true;
  r.pressure = pressure;
  r.time_usec = usec;
  r.tool_serial = 0x1234;
  return r;
}

RawTouch touch(RawTouchKind kind, std::uint64_t usec, std::int32_t slot, double x = 0, double y = 0) {
  RawTouch r;
  r.kind = kind;
  r.slot = slot;
  r.x = x;
  r.y = y;
  r.time_usec = usec;
  return r;
}

const double kT0 = 5'000'000;  // libinput times are from an arbitrary epoch

TEST(LibinputTranslator, PenStrokeWithHover) {
  LibinputTranslator tr;
  auto out = tr.translate(tool(RawTabletKind::proximity_in, kT0, 0.3, 0.4, 0.0));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].source, PointerSource::pen);
  EXPECT_EQ(out[0].phase, PointerPhase::move);  // hover
  EXPECT_EQ(out[0].id, kFirstPenId);
  EXPECT_EQ(out[0].time, 0.0);
  EXPECT_EQ(out[0].pressure, 0.0f);
  EXPECT_EQ(out[0].pos, glm::vec2(0.3f, 0.4f));

  EXPECT_EQ(tr.translate(tool(RawTabletKind::axis, kT0 + 8000, 0.31, 0.4, 0.0))[0].phase, PointerPhase::move);
  out = tr.translate(tool(RawTabletKind::tip_down, kT0 + 16000, 0.32, 0.4, 0.2));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].phase, PointerPhase::down);
  EXPECT_DOUBLE_EQ(out[0].time, 0.016);
  EXPECT_FLOAT_EQ(out[0].pressure, 0.2f);
  out = tr.translate(tool(RawTabletKind::axis, kT0 + 24000, 0.35, 0.45, 0.7));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].phase, PointerPhase::move);
  EXPECT_FLOAT_EQ(out[0].pressure, 0.7f);
  out = tr.translate(tool(RawTabletKind::tip_up, kT0 + 32000, 0.36, 0.45, 0.0));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].phase, PointerPhase::up);
  EXPECT_EQ(out[0].id, kFirstPenId);
  EXPECT_TRUE(tr.translate(tool(RawTabletKind::proximity_out, kT0 + 40000, 0.36, 0.45)).empty());
  EXPECT_EQ(tr.rejected_samples(), 0u);
  EXPECT_TRUE(tr.take_warnings().empty());
}

TEST(LibinputTranslator, ClampsPressureTiltAndPosition) {
  LibinputTranslator tr;
  RawTabletTool r = tool(RawTabletKind::tip_down, kT0, 1.02, -0.01, 1.7);
  r.has_tilt = true;
  r.tilt_x = 120.0;
  r.tilt_y = -30.0;
  auto out = tr.translate(r);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].pos, glm::vec2(1.0f, 0.0f));
  EXPECT_EQ(out[0].pressure, 1.0f);
  EXPECT_EQ(out[0].tilt, glm::vec2(90.0f, -30.0f));
  EXPECT_EQ(tr.translate(tool(RawTabletKind::axis, kT0 + 1000, 0.5, 0.5, -0.3))[0].pressure, 0.0f);
}

TEST(LibinputTranslator, ToolWithoutPressureReportsOneWhenDown) {
  LibinputTranslator tr;
  RawTabletTool r = tool(RawTabletKind::proximity_in, kT0, 0.5, 0.5);
  r.has_pressure = false;
  EXPECT_EQ(tr.translate(r)[0].pressure, 0.0f);
  r.kind = RawTabletKind::tip_down;
  EXPECT_EQ(tr.translate(r)[0].pressure, 1.0f);
}

TEST(LibinputTranslator, NanSamplesAreRejectedWithAWarning) {
  LibinputTranslator tr;
  tr.translate(tool(RawTabletKind::tip_down, kT0, 0.5, 0.5));
  EXPECT_TRUE(tr.translate(tool(RawTabletKind::axis, kT0 + 1000, std::nan(""), 0.5)).empty());
  EXPECT_EQ(tr.rejected_samples(), 1u);
  auto warnings = tr.take_warnings();
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("non-finite position"), std::string::npos);
  EXPECT_TRUE(tr.take_warnings().empty());
  // NaN pressure keeps the last pressure.
  auto out = tr.translate(tool(RawTabletKind::axis, kT0 + 2000, 0.6, 0.5, std::nan("")));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_FLOAT_EQ(out[0].pressure, 0.5f);
  // A tip-up with a bad position still ends the stroke, at the last good position.
  out = tr.translate(tool(RawTabletKind::tip_up, kT0 + 3000, INFINITY, std::nan("")));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].phase, PointerPhase::up);
  EXPECT_EQ(out[0].pos, glm::vec2(0.6f, 0.5f));
  // With no position ever known there is nothing to put down.
  LibinputTranslator fresh;
  EXPECT_TRUE(fresh.translate(tool(RawTabletKind::tip_down, kT0, std::nan(""), 0.5)).empty());
  EXPECT_TRUE(fresh.translate(tool(RawTabletKind::tip_up, kT0, 0.5, 0.5)).empty());  // was never down
}

TEST(LibinputTranslator, ProximityOutWhileDownEndsTheStroke) {
  LibinputTranslator tr;
  tr.translate(tool(RawTabletKind::tip_down, kT0, 0.5, 0.5));
  auto out = tr.translate(tool(RawTabletKind::proximity_out, kT0 + 5000, 0.55, 0.5));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].phase, PointerPhase::up);
  EXPECT_EQ(out[0].pos, glm::vec2(0.55f, 0.5f));
  EXPECT_TRUE(tr.translate(tool(RawTabletKind::tip_up, kT0 + 6000, 0.55, 0.5)).empty());
}

TEST(LibinputTranslator, OneIdPerPhysicalTool) {
  LibinputTranslator tr;
  RawTabletTool a = tool(RawTabletKind::axis, kT0, 0.5, 0.5);
  RawTabletTool b = a;
  b.tool_serial = 0x9999;
  RawTabletTool eraser = a;
  eraser.eraser = true;
  RawTabletTool anon1 = a, anon2 = a;
  anon1.tool_serial = anon2.tool_serial = 0;
  anon1.device = 1;
  anon2.device = 2;
  const std::int32_t ia = tr.translate(a)[0].id;
  const std::int32_t ib = tr.translate(b)[0].id;
  const auto e = tr.translate(eraser);
  const std::int32_t i1 = tr.translate(anon1)[0].id;
  const std::int32_t i2 = tr.translate(anon2)[0].id;
  EXPECT_TRUE(e[0].eraser);
  const std::set<std::int32_t> ids = {ia, ib, e[0].id, i1, i2};
  EXPECT_EQ(ids.size(), 5u);
  for (std::int32_t id : ids) EXPECT_LT(id, kTouchIdBase);
  EXPECT_EQ(tr.translate(a)[0].id, ia);  // stable
  // The same serial on another tablet is the same pen.
  RawTabletTool moved = a;
  moved.device = 7;
  EXPECT_EQ(tr.translate(moved)[0].id, ia);
}

RawTabletTool button(std::uint64_t usec, std::uint32_t code, bool pressed, double x = 0.5, double y = 0.5) {
  RawTabletTool r = tool(RawTabletKind::button, usec, x, y, 0.0);
  r.button = code;
  r.button_pressed = pressed;
  return r;
}

TEST(LibinputTranslator, BarrelButtonsDragLikeRightAndMiddleMouseButtons) {
  LibinputTranslator tr;
  ASSERT_EQ(tr.translate(tool(RawTabletKind::proximity_in, kT0, 0.5, 0.5, 0.0))[0].buttons, 0)
      << "a hover holds nothing";
  // Lower barrel button while hovering: a contact starts, with no tip pressure.
  auto out = tr.translate(button(kT0 + 1000, kEvdevBtnStylus, true));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].phase, PointerPhase::down);
  EXPECT_EQ(out[0].buttons, kButtonSecondary);
  EXPECT_EQ(out[0].pressure, 0.0f);
  const std::int32_t id = out[0].id;
  out = tr.translate(tool(RawTabletKind::axis, kT0 + 2000, 0.55, 0.5, 0.0));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].phase, PointerPhase::move);
  EXPECT_EQ(out[0].buttons, kButtonSecondary);
  // The upper one joins, then the lower one is let go: moves with the new set.
  out = tr.translate(button(kT0 + 3000, kEvdevBtnStylus2, true, 0.56, 0.5));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].phase, PointerPhase::move);
  EXPECT_EQ(out[0].buttons, kButtonSecondary | kButtonMiddle);
  out = tr.translate(button(kT0 + 4000, kEvdevBtnStylus, false, 0.57, 0.5));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].phase, PointerPhase::move);
  EXPECT_EQ(out[0].buttons, kButtonMiddle);
  // The last release ends the contact and reports what was held just before.
  out = tr.translate(button(kT0 + 5000, kEvdevBtnStylus2, false, 0.58, 0.5));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].phase, PointerPhase::up);
  EXPECT_EQ(out[0].buttons, kButtonMiddle);
  EXPECT_EQ(out[0].id, id);
  EXPECT_FLOAT_EQ(out[0].pos.x, 0.58f);
  EXPECT_EQ(tr.translate(tool(RawTabletKind::axis, kT0 + 6000, 0.6, 0.5, 0.0))[0].phase, PointerPhase::move);
}

TEST(LibinputTranslator, TipAndBarrelButtonMakeOneContact) {
  LibinputTranslator tr;
  auto out = tr.translate(tool(RawTabletKind::tip_down, kT0, 0.5, 0.5, 0.4));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].phase, PointerPhase::down);
  EXPECT_EQ(out[0].buttons, kButtonPrimary);
  out = tr.translate(button(kT0 + 1000, kEvdevBtnStylus, true));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].phase, PointerPhase::move);
  EXPECT_EQ(out[0].buttons, kButtonPrimary | kButtonSecondary);
  out = tr.translate(tool(RawTabletKind::tip_up, kT0 + 2000, 0.5, 0.5, 0.0));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].phase, PointerPhase::move) << "the barrel button still holds the contact";
  EXPECT_EQ(out[0].buttons, kButtonSecondary);
  // Leaving proximity with a button held ends the contact.
  out = tr.translate(tool(RawTabletKind::proximity_out, kT0 + 3000, 0.5, 0.5, 0.0));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].phase, PointerPhase::up);
  EXPECT_EQ(out[0].buttons, kButtonSecondary);
}

TEST(LibinputTranslator, UnmappedButtonsAreIgnored) {
  LibinputTranslator tr;
  for (std::uint32_t code : {0x149u /* BTN_STYLUS3 */, 0x113u /* BTN_SIDE */, 0x100u /* BTN_0 */, 0u}) {
    EXPECT_TRUE(tr.translate(button(kT0, code, true)).empty()) << code;
    EXPECT_EQ(tablet_button_bit(code), 0) << code;
  }
  EXPECT_EQ(tablet_button_bit(kEvdevBtnLeft), kButtonPrimary);  // a puck's buttons map like a mouse's
  EXPECT_EQ(tablet_button_bit(kEvdevBtnRight), kButtonSecondary);
  EXPECT_EQ(tablet_button_bit(kEvdevBtnMiddle), kButtonMiddle);
  EXPECT_TRUE(tr.translate(button(kT0, kEvdevBtnStylus, false)).empty()) << "a release of nothing held";
}

// A desktop with two monitors side by side (1920 x 1080 each) that the tablet spans, and
// an 800 x 600 window on the right one.
TabletPlacement two_monitors() {
  TabletPlacement p;
  p.tablet_area = {0, 0, 3840, 1080};
  p.view = {2120, 100, 800, 600};
  return p;
}

TEST(LibinputTranslator, DesktopPositionsAreMappedFromTheTabletAreaToTheWindow) {
  const TabletPlacement p = two_monitors();
  // The tablet's centre is the desktop's centre (1920, 540), left of the window.
  EXPECT_EQ(tablet_to_view({0.5, 0.5}, p), glm::dvec2((1920.0 - 2120.0) / 800.0, 440.0 / 600.0));
  // The window's corners.
  EXPECT_EQ(tablet_to_view({2120.0 / 3840.0, 100.0 / 1080.0}, p), glm::dvec2(0.0, 0.0));
  const glm::dvec2 far = tablet_to_view({2920.0 / 3840.0, 700.0 / 1080.0}, p);
  EXPECT_NEAR(far.x, 1.0, 1e-12);
  EXPECT_NEAR(far.y, 1.0, 1e-12);

  LibinputTranslator tr;
  ASSERT_TRUE(tr.set_placement(p));
  const double x = (2120.0 + 0.25 * 800.0) / 3840.0, y = (100.0 + 0.75 * 600.0) / 1080.0;
  auto out = tr.translate(tool(RawTabletKind::tip_down, kT0, x, y));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(out[0].pos.x, 0.25f, 1e-5f);
  EXPECT_NEAR(out[0].pos.y, 0.75f, 1e-5f);
}

TEST(LibinputTranslator, TheDesktopTabletAreaIsTheBoundingBoxOfTheDisplays) {
  const ScreenRect fallback{10, 20, 300, 200};
  // Side by side, the right one taller and lower; a display left of the origin.
  const std::vector<ScreenRect> displays = {{0, 0, 1920, 1080}, {1920, 200, 1080, 1920}, {-1280, 0, 1280, 1024}};
  const ScreenRect a = desktop_tablet_area(displays, fallback);
  EXPECT_EQ(a.x, -1280);
  EXPECT_EQ(a.y, 0);
  EXPECT_EQ(a.w, 1280 + 1920 + 1080);
  EXPECT_EQ(a.h, 2120);
  const ScreenRect one = desktop_tablet_area(std::vector<ScreenRect>{{1920, 0, 2560, 1440}}, fallback);
  EXPECT_EQ(one.x, 1920);
  EXPECT_EQ(one.w, 2560);
  // Broken entries are skipped; none left gives the fallback.
  const std::vector<ScreenRect> broken = {{0, 0, 0, 1080}, {std::nan(""), 0, 100, 100}, {5, 5, -3, 4}};
  EXPECT_EQ(desktop_tablet_area(broken, fallback).w, fallback.w);
  EXPECT_EQ(desktop_tablet_area({}, fallback).x, fallback.x);
  std::vector<ScreenRect> mixed = broken;
  mixed.push_back({100, 50, 800, 600});
  const ScreenRect m = desktop_tablet_area(mixed, fallback);
  EXPECT_EQ(m.x, 100);
  EXPECT_EQ(m.h, 600);
}

TEST(LibinputTranslator, OutsideTheWindowThePenIsOnlyInProximity) {
  LibinputTranslator tr;
  tr.set_placement(two_monitors());
  const double left_x = 0.2, inside_x = 2500.0 / 3840.0, y = 0.5;
  EXPECT_TRUE(tr.translate(tool(RawTabletKind::proximity_in, kT0, left_x, y)).empty());
  EXPECT_TRUE(tr.pen_in_proximity());
  EXPECT_TRUE(tr.translate(tool(RawTabletKind::tip_down, kT0 + 1000, left_x, y)).empty())
      << "drawing on another window is not ours";
  // Dragged into the window with the tip down: still nothing, it started elsewhere.
  EXPECT_TRUE(tr.translate(tool(RawTabletKind::axis, kT0 + 2000, inside_x, y)).empty());
  EXPECT_TRUE(tr.translate(tool(RawTabletKind::tip_up, kT0 + 3000, inside_x, y)).empty());
  // Now hovering inside: a hover; the next tip-down starts a contact.
  auto out = tr.translate(tool(RawTabletKind::axis, kT0 + 4000, inside_x, y, 0.0));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].phase, PointerPhase::move);
  ASSERT_EQ(tr.translate(tool(RawTabletKind::tip_down, kT0 + 5000, inside_x, y))[0].phase, PointerPhase::down);
  // A stroke that leaves the window goes on along the window's edge until the tip lifts.
  out = tr.translate(tool(RawTabletKind::axis, kT0 + 6000, left_x, 0.01));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].phase, PointerPhase::move);
  EXPECT_EQ(out[0].pos, glm::vec2(0.0f, 0.0f));
  out = tr.translate(tool(RawTabletKind::tip_up, kT0 + 7000, left_x, 0.01));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].phase, PointerPhase::up);
  EXPECT_TRUE(tr.translate(tool(RawTabletKind::axis, kT0 + 8000, left_x, y)).empty());
}

TEST(LibinputTranslator, WherePointerIsOverAnotherWindowThePenIsNotOurs) {
  LibinputTranslator tr;
  TabletPlacement p = two_monitors();
  p.view_has_pointer = false;  // another window covers ours there
  tr.set_placement(p);
  const double x = 2500.0 / 3840.0;
  EXPECT_TRUE(tr.translate(tool(RawTabletKind::proximity_in, kT0, x, 0.3)).empty());
  EXPECT_TRUE(tr.translate(tool(RawTabletKind::tip_down, kT0 + 1000, x, 0.3)).empty());
  EXPECT_TRUE(tr.translate(tool(RawTabletKind::tip_up, kT0 + 2000, x, 0.3)).empty());
  // A contact that started over our window keeps going when the pointer leaves it.
  p.view_has_pointer = true;
  tr.set_placement(p);
  ASSERT_EQ(tr.translate(tool(RawTabletKind::tip_down, kT0 + 3000, x, 0.3)).size(), 1u);
  p.view_has_pointer = false;
  tr.set_placement(p);
  auto out = tr.translate(tool(RawTabletKind::axis, kT0 + 4000, x, 0.31));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].phase, PointerPhase::move);
}

TEST(LibinputTranslator, BadPlacementsAreRefused) {
  LibinputTranslator tr;
  const TabletPlacement good = two_monitors();
  ASSERT_TRUE(tr.set_placement(good));
  for (int i = 0; i < 4; ++i) {
    TabletPlacement bad = good;
    if (i == 0) bad.view.w = 0;
    if (i == 1) bad.tablet_area.h = -5;
    if (i == 2) bad.view.x = std::nan("");
    if (i == 3) bad.tablet_area.w = INFINITY;
    EXPECT_FALSE(tr.set_placement(bad)) << i;
    EXPECT_EQ(tr.placement().view.w, good.view.w);
    EXPECT_EQ(tr.placement().tablet_area.h, good.tablet_area.h);
    const auto warnings = tr.take_warnings();
    ASSERT_EQ(warnings.size(), 1u) << i;
    EXPECT_NE(warnings[0].find("placement refused"), std::string::npos);
    // Offered every frame, the same refusal is said once, until a good one comes.
    for (int frame = 0; frame < 100; ++frame) EXPECT_FALSE(tr.set_placement(bad));
    EXPECT_TRUE(tr.take_warnings().empty());
    EXPECT_TRUE(tr.set_placement(good));
  }
  // Positions keep following the good placement.
  const auto out = tr.translate(tool(RawTabletKind::tip_down, kT0, (2120.0 + 400.0) / 3840.0, (100.0 + 300.0) / 1080.0));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(out[0].pos.x, 0.5f, 1e-5f);
  EXPECT_NEAR(out[0].pos.y, 0.5f, 1e-5f);
}

TEST(LibinputTranslator, ProximityIsTheSwitchForTheSdlPointer) {
  LibinputTranslator tr;
  EXPECT_FALSE(tr.pen_owns_pointer(kT0));
  tr.translate(tool(RawTabletKind::proximity_in, kT0, 0.5, 0.5, 0.0));
  EXPECT_TRUE(tr.pen_owns_pointer(kT0 + 10'000));
  EXPECT_TRUE(tr.pen_owns_pointer(kT0 - 10)) << "a clock read just before the event";
  // A pen resting in proximity, sending nothing, hands the pointer back.
  EXPECT_TRUE(tr.pen_owns_pointer(kT0 + LibinputTranslator::kPenQuietUsec - 1));
  EXPECT_FALSE(tr.pen_owns_pointer(kT0 + LibinputTranslator::kPenQuietUsec));
  EXPECT_TRUE(tr.pen_in_proximity());
  // ... unless it has a contact open.
  tr.translate(tool(RawTabletKind::tip_down, kT0 + 2'000'000, 0.5, 0.5));
  EXPECT_TRUE(tr.pen_owns_pointer(kT0 + 60'000'000));
  tr.translate(tool(RawTabletKind::tip_up, kT0 + 3'000'000, 0.5, 0.5));
  // Out of proximity: a short trail for the compositor's events still on their way.
  tr.translate(tool(RawTabletKind::proximity_out, kT0 + 3'100'000, 0.5, 0.5));
  EXPECT_FALSE(tr.pen_in_proximity());
  EXPECT_TRUE(tr.pen_owns_pointer(kT0 + 3'100'000 + LibinputTranslator::kProximityTrailUsec - 1));
  EXPECT_FALSE(tr.pen_owns_pointer(kT0 + 3'100'000 + LibinputTranslator::kProximityTrailUsec));
  // Outside the window the pen still moves the pointer: it still owns it.
  tr.set_placement(two_monitors());
  EXPECT_TRUE(tr.translate(tool(RawTabletKind::proximity_in, kT0 + 4'000'000, 0.1, 0.1)).empty());
  EXPECT_TRUE(tr.pen_owns_pointer(kT0 + 4'000'001));
}

TEST(LibinputTranslator, AnUnpluggedTabletCancelsItsContactAndLeavesProximity) {
  LibinputTranslator tr;
  RawTabletTool a = tool(RawTabletKind::tip_down, kT0, 0.4, 0.4);
  a.tool_serial = 0;  // identified by its tablet
  a.device = 3;
  RawTabletTool b = a;
  b.device = 4;
  b.kind = RawTabletKind::proximity_in;
  const std::int32_t id = tr.translate(a)[0].id;
  tr.translate(b);
  std::vector<PointerEvent> out;
  tr.device_removed(3, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].id, id);
  EXPECT_EQ(out[0].phase, PointerPhase::cancel);
  EXPECT_EQ(out[0].pos, glm::vec2(0.4f, 0.4f));
  EXPECT_TRUE(tr.pen_in_proximity()) << "the other tablet's pen is still there";
  out.clear();
  tr.device_removed(4, out);
  EXPECT_TRUE(out.empty());
  EXPECT_FALSE(tr.pen_in_proximity());
  EXPECT_FALSE(tr.pen_owns_pointer(kT0 + 10'000'000));
  // The pen coming back on a new tablet starts afresh.
  a.device = 5;
  EXPECT_EQ(tr.translate(a)[0].phase, PointerPhase::down);
}

TEST(LibinputTranslator, TimeIsRelativeAndNeverDecreases) {
  LibinputTranslator tr;
  EXPECT_EQ(tr.translate(touch(RawTouchKind::down, 1'000'000, 0, 0.5, 0.5))[0].time, 0.0);
  EXPECT_DOUBLE_EQ(tr.translate(touch(RawTouchKind::motion, 1'250'000, 0, 0.5, 0.5))[0].time, 0.25);
  EXPECT_DOUBLE_EQ(tr.translate(touch(RawTouchKind::motion, 1'200'000, 0, 0.5, 0.5))[0].time, 0.25);
  EXPECT_DOUBLE_EQ(tr.translate(touch(RawTouchKind::motion, 900'000, 0, 0.5, 0.5))[0].time, 0.25);
}

TEST(LibinputTranslator, TouchSlotsBecomeIdsApartFromPens) {
  LibinputTranslator tr;
  auto d0 = tr.translate(touch(RawTouchKind::down, kT0, 0, 0.2, 0.3));
  auto d9 = tr.translate(touch(RawTouchKind::down, kT0, 9, 0.8, 0.3));
  auto single = tr.translate(touch(RawTouchKind::down, kT0, -1, 0.5, 0.5));
  ASSERT_EQ(d0.size(), 1u);
  EXPECT_EQ(d0[0].source, PointerSource::touch);
  EXPECT_EQ(d0[0].phase, PointerPhase::down);
  EXPECT_EQ(d0[0].id, kTouchIdBase + 1);
  EXPECT_EQ(d9[0].id, kTouchIdBase + 10);
  EXPECT_EQ(single[0].id, kTouchIdBase);
  EXPECT_EQ(d0[0].size, 0.0f);
  EXPECT_EQ(d0[0].pressure, 1.0f);
  EXPECT_TRUE(tr.translate(touch(RawTouchKind::frame, kT0, 0)).empty());
  auto m = tr.translate(touch(RawTouchKind::motion, kT0 + 10, 0, 0.25, 0.35));
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].phase, PointerPhase::move);
  // Up carries no coordinates in libinput: the last position is used.
  auto up = tr.translate(touch(RawTouchKind::up, kT0 + 20, 0));
  ASSERT_EQ(up.size(), 1u);
  EXPECT_EQ(up[0].phase, PointerPhase::up);
  EXPECT_EQ(up[0].pos, glm::vec2(0.25f, 0.35f));
  auto cancel = tr.translate(touch(RawTouchKind::cancel, kT0 + 20, 9));
  ASSERT_EQ(cancel.size(), 1u);
  EXPECT_EQ(cancel[0].phase, PointerPhase::cancel);
  EXPECT_EQ(cancel[0].pos, glm::vec2(0.8f, 0.3f));
  EXPECT_EQ(tr.rejected_samples(), 0u);
}

TEST(LibinputTranslator, RejectsInconsistentTouches) {
  LibinputTranslator tr;
  EXPECT_TRUE(tr.translate(touch(RawTouchKind::motion, kT0, 3, 0.5, 0.5)).empty());
  EXPECT_TRUE(tr.translate(touch(RawTouchKind::up, kT0, 3)).empty());
  EXPECT_TRUE(tr.translate(touch(RawTouchKind::down, kT0, 3, std::nan(""), 0.5)).empty());
  EXPECT_TRUE(tr.translate(touch(RawTouchKind::down, kT0, -5, 0.5, 0.5)).empty());
  EXPECT_TRUE(tr.translate(touch(RawTouchKind::down, kT0, kMaxTouchSlot + 1, 0.5, 0.5)).empty());
  EXPECT_EQ(tr.rejected_samples(), 5u);
  EXPECT_EQ(tr.take_warnings().size(), 5u);
  // A slot reused without an up: the old contact is cancelled first.
  tr.translate(touch(RawTouchKind::down, kT0, 2, 0.1, 0.1));
  auto again = tr.translate(touch(RawTouchKind::down, kT0 + 5, 2, 0.9, 0.9));
  ASSERT_EQ(again.size(), 2u);
  EXPECT_EQ(again[0].phase, PointerPhase::cancel);
  EXPECT_EQ(again[0].pos, glm::vec2(0.1f, 0.1f));
  EXPECT_EQ(again[1].phase, PointerPhase::down);
}

TEST(LibinputTranslator, WarningsAreBounded) {
  LibinputTranslator tr;
  for (int i = 0; i < 1000; ++i) tr.translate(touch(RawTouchKind::motion, kT0 + i, 1, 0.5, 0.5));
  EXPECT_EQ(tr.rejected_samples(), 1000u);
  EXPECT_EQ(tr.take_warnings().size(), LibinputTranslator::kMaxPendingWarnings);
}

// The adapter's hover moves are what makes the palm filter see the pen as near.
TEST(LibinputTranslator, HoverFeedsPalmRejection) {
  LibinputTranslator tr;
  PalmFilter palm;
  std::vector<PointerEvent> seen;
  auto feed = [&](const std::vector<PointerEvent>& events) {
    for (const PointerEvent& e : events) palm.process(e, seen);
  };
  feed(tr.translate(tool(RawTabletKind::proximity_in, kT0, 0.5, 0.5, 0.0)));
  feed(tr.translate(tool(RawTabletKind::axis, kT0 + 100'000, 0.5, 0.52, 0.0)));
  // The hand lands next to the hovering pen (no size from libinput): a palm.
  feed(tr.translate(touch(RawTouchKind::down, kT0 + 150'000, 0, 0.58, 0.6)));
  feed(tr.translate(touch(RawTouchKind::motion, kT0 + 160'000, 0, 0.59, 0.6)));
  // A finger at the far side is not.
  feed(tr.translate(touch(RawTouchKind::down, kT0 + 170'000, 1, 0.05, 0.1)));
  ASSERT_EQ(seen.size(), 3u);
  EXPECT_EQ(seen[2].source, PointerSource::touch);
  EXPECT_EQ(seen[2].id, kTouchIdBase + 2);
}

}  // namespace
}  // namespace bs
