#include "input/libinput_translate.hpp"

#include <cmath>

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

TEST(LibinputTranslator, ButtonsAreIgnored) {
  LibinputTranslator tr;
  RawTabletTool r = tool(RawTabletKind::button, kT0, 0.5, 0.5);
  r.button = 0x14b;
  r.button_pressed = true;
  EXPECT_TRUE(tr.translate(r).empty());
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
