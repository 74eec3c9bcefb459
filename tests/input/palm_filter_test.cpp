#include "input/palm_filter.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace bs {
namespace {

PointerEvent ev(PointerSource s, PointerPhase phase, double t, glm::vec2 pos, std::int32_t id = 0,
                float size = 0.0f) {
  PointerEvent e;
  e.source = s;
  e.phase = phase;
  e.pos = pos;
  e.time = t;
  e.id = id;
  e.size = size;
  return e;
}
PointerEvent pen(PointerPhase phase, double t, glm::vec2 pos) {
  return ev(PointerSource::pen, phase, t, pos, 1);
}
PointerEvent touch(PointerPhase phase, double t, glm::vec2 pos, std::int32_t id, float size = 0.0f) {
  return ev(PointerSource::touch, phase, t, pos, id, size);
}

bool same(const PointerEvent& a, const PointerEvent& b) {
  return a.id == b.id && a.source == b.source && a.phase == b.phase && a.pos == b.pos &&
         a.pressure == b.pressure && a.time == b.time && a.tilt == b.tilt && a.eraser == b.eraser &&
         a.size == b.size;
}

TEST(PalmFilter, PalmNearTheDownPenIsRejectedUntilItLifts) {
  PalmFilter f;
  ASSERT_EQ(f.process(pen(PointerPhase::down, 0.0, {0.5f, 0.5f})).size(), 1u);
  EXPECT_TRUE(f.process(touch(PointerPhase::down, 0.1, {0.56f, 0.58f}, 10)).empty());
  EXPECT_TRUE(f.process(touch(PointerPhase::move, 0.2, {0.9f, 0.9f}, 10)).empty());  // even far away
  EXPECT_EQ(f.rejected_touches(), 1u);
  // The pen lifts; the palm stays rejected until its own up.
  EXPECT_EQ(f.process(pen(PointerPhase::up, 0.3, {0.5f, 0.5f})).size(), 1u);
  EXPECT_TRUE(f.process(touch(PointerPhase::move, 2.0, {0.6f, 0.6f}, 10)).empty());
  EXPECT_TRUE(f.process(touch(PointerPhase::up, 2.1, {0.6f, 0.6f}, 10)).empty());
  EXPECT_EQ(f.rejected_touches(), 0u);
  // Long after the pen: the same place is an ordinary touch.
  EXPECT_EQ(f.process(touch(PointerPhase::down, 3.0, {0.56f, 0.58f}, 10)).size(), 1u);
}

TEST(PalmFilter, HoveringPenCountsAsNearForHalfASecond) {
  PalmFilter f;
  f.process(pen(PointerPhase::move, 1.0, {0.3f, 0.3f}));  // hover
  EXPECT_TRUE(f.pen_near(1.4));
  EXPECT_FALSE(f.pen_near(1.6));
  EXPECT_TRUE(f.process(touch(PointerPhase::down, 1.4, {0.35f, 0.35f}, 1)).empty());
  EXPECT_EQ(f.process(touch(PointerPhase::down, 1.6, {0.35f, 0.36f}, 2)).size(), 1u);
}

TEST(PalmFilter, LargeContactIsAPalmAnywhereWhileThePenIsNear) {
  PalmFilter f;
  f.process(pen(PointerPhase::down, 0.0, {0.1f, 0.1f}));
  EXPECT_TRUE(f.process(touch(PointerPhase::down, 0.1, {0.9f, 0.9f}, 1, 0.05f)).empty());
  // Small known size near the pen: a finger, accepted.
  EXPECT_EQ(f.process(touch(PointerPhase::down, 0.1, {0.12f, 0.12f}, 2, 0.01f)).size(), 1u);
  // Without a pen nearby a large contact is just a touch.
  PalmFilter g;
  EXPECT_EQ(g.process(touch(PointerPhase::down, 0.0, {0.9f, 0.9f}, 1, 0.05f)).size(), 1u);
}

TEST(PalmFilter, FingerFarFromThePenPasses) {
  PalmFilter f;
  f.process(pen(PointerPhase::down, 0.0, {0.2f, 0.5f}));
  const auto down = touch(PointerPhase::down, 0.1, {0.8f, 0.5f}, 4);
  auto out = f.process(down);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_TRUE(same(out[0], down));
  EXPECT_EQ(f.process(touch(PointerPhase::move, 0.2, {0.7f, 0.5f}, 4)).size(), 1u);
  EXPECT_EQ(f.process(touch(PointerPhase::up, 0.3, {0.7f, 0.5f}, 4)).size(), 1u);
}

TEST(PalmFilter, DistanceIsMeasuredInViewWidths) {
  // 0.2 of the height is 0.125 view widths on a 16:10 view: inside the palm radius.
  PalmFilter wide(PalmFilterSettings{.view_aspect = 1.6f});
  wide.process(pen(PointerPhase::down, 0.0, {0.5f, 0.5f}));
  EXPECT_TRUE(wide.process(touch(PointerPhase::down, 0.1, {0.5f, 0.7f}, 1)).empty());
  PalmFilter square(PalmFilterSettings{.view_aspect = 1.0f});
  square.process(pen(PointerPhase::down, 0.0, {0.5f, 0.5f}));
  EXPECT_EQ(square.process(touch(PointerPhase::down, 0.1, {0.5f, 0.7f}, 1)).size(), 1u);
}

TEST(PalmFilter, PenDownCancelsActiveTouches) {
  PalmFilter f;
  f.process(touch(PointerPhase::down, 0.0, {0.6f, 0.6f}, 1));
  f.process(touch(PointerPhase::move, 0.1, {0.62f, 0.6f}, 1));
  f.process(touch(PointerPhase::down, 0.1, {0.1f, 0.9f}, 2));
  const auto pdown = pen(PointerPhase::down, 0.2, {0.5f, 0.5f});
  const auto out = f.process(pdown);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].phase, PointerPhase::cancel);
  EXPECT_EQ(out[0].id, 1);
  EXPECT_EQ(out[0].source, PointerSource::touch);
  EXPECT_EQ(out[0].pos, glm::vec2(0.62f, 0.6f));  // its last position
  EXPECT_EQ(out[0].time, 0.2);
  EXPECT_EQ(out[1].phase, PointerPhase::cancel);
  EXPECT_EQ(out[1].id, 2);
  EXPECT_TRUE(same(out[2], pdown));
  // What the cancelled contacts still send is swallowed.
  EXPECT_TRUE(f.process(touch(PointerPhase::move, 0.3, {0.63f, 0.6f}, 1)).empty());
  EXPECT_TRUE(f.process(touch(PointerPhase::up, 0.4, {0.63f, 0.6f}, 1)).empty());
  EXPECT_TRUE(f.process(touch(PointerPhase::up, 0.4, {0.1f, 0.9f}, 2)).empty());
  EXPECT_EQ(f.active_touches(), 0u);
  EXPECT_EQ(f.rejected_touches(), 0u);
}

TEST(PalmFilter, ContactGrowingToPalmSizeIsCancelled) {
  PalmFilter f;
  f.process(pen(PointerPhase::move, 0.0, {0.1f, 0.1f}));  // hovering
  ASSERT_EQ(f.process(touch(PointerPhase::down, 0.1, {0.9f, 0.9f}, 1, 0.01f)).size(), 1u);
  const auto out = f.process(touch(PointerPhase::move, 0.15, {0.9f, 0.9f}, 1, 0.04f));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].phase, PointerPhase::cancel);
  EXPECT_TRUE(f.process(touch(PointerPhase::up, 0.3, {0.9f, 0.9f}, 1)).empty());
}

TEST(PalmFilter, TenFingersAtOnce) {
  PalmFilter f;
  std::size_t passed = 0;
  for (int i = 0; i < 10; ++i) passed += f.process(touch(PointerPhase::down, 0.0, {0.05f + 0.1f * i, 0.5f}, i)).size();
  for (int step = 1; step <= 20; ++step)
    for (int i = 0; i < 10; ++i)
      passed += f.process(touch(PointerPhase::move, step * 0.01, {0.05f + 0.1f * i, 0.5f + 0.01f * step}, i)).size();
  for (int i = 0; i < 10; ++i) passed += f.process(touch(PointerPhase::up, 0.3, {0.05f + 0.1f * i, 0.7f}, i)).size();
  EXPECT_EQ(passed, 10u + 200u + 10u);
  EXPECT_EQ(f.active_touches(), 0u);

  // Ten fingers while the pen is down at the left: those within the palm radius go.
  PalmFilter g;
  g.process(pen(PointerPhase::down, 0.0, {0.0f, 0.5f}));
  std::size_t accepted = 0;
  for (int i = 0; i < 10; ++i) accepted += g.process(touch(PointerPhase::down, 0.1, {0.04f + 0.1f * i, 0.5f}, i)).size();
  EXPECT_EQ(accepted, 8u);  // x = 0.04 and 0.14 are within 0.15 of the pen
  EXPECT_EQ(g.active_touches(), 8u);
  EXPECT_EQ(g.rejected_touches(), 2u);
}

TEST(PalmFilter, PenAndMousePassUntouched) {
  PalmFilter f;
  f.process(touch(PointerPhase::down, 0.0, {0.5f, 0.5f}, 3, 0.2f));
  PointerEvent p = pen(PointerPhase::down, 0.1, {0.5f, 0.5f});
  p.pressure = 0.3f;
  p.tilt = {12.0f, -4.0f};
  p.eraser = true;
  auto out = f.process(p);
  ASSERT_EQ(out.size(), 2u);  // the touch's cancel, then the pen
  EXPECT_TRUE(same(out[1], p));
  const PointerEvent m = ev(PointerSource::mouse, PointerPhase::down, 0.2, {0.5f, 0.5f}, 0, 0.5f);
  out = f.process(m);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_TRUE(same(out[0], m));
}

TEST(PalmFilter, UnknownContactsAndNanPassWithoutCrashing) {
  PalmFilter f;
  EXPECT_EQ(f.process(touch(PointerPhase::move, 0.0, {0.5f, 0.5f}, 42)).size(), 1u);
  EXPECT_EQ(f.process(touch(PointerPhase::up, 0.0, {0.5f, 0.5f}, 42)).size(), 1u);
  f.process(pen(PointerPhase::down, 0.1, {0.5f, 0.5f}));
  const float nan = std::nanf("");
  // A NaN position is never within the radius and a NaN size is not large: accepted.
  EXPECT_EQ(f.process(touch(PointerPhase::down, 0.2, {nan, nan}, 7)).size(), 1u);
  EXPECT_EQ(f.process(touch(PointerPhase::down, 0.2, {0.9f, 0.9f}, 8, nan)).size(), 1u);
}

}  // namespace
}  // namespace bs
