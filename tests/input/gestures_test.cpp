#include "input/gestures.hpp"

#include <cmath>
#include <sstream>

#include <gtest/gtest.h>

#include "input/actions.hpp"

namespace bs {
namespace {

constexpr float kAspect = 1.6f;

PointerEvent finger(PointerPhase phase, double t, glm::vec2 pos, std::int32_t id) {
  PointerEvent e;
  e.source = PointerSource::touch;
  e.phase = phase;
  e.pos = pos;
  e.time = t;
  e.id = id;
  return e;
}

struct Collected {
  std::vector<ActionEvent> all;
  glm::dvec2 orbit{0.0}, pan{0.0};
  double zoom = 1.0;
  int orbits = 0, pans = 0, zooms = 0, resets = 0;
};

glm::dvec2 pair_of(const std::string& v) {
  std::istringstream in(v);
  glm::dvec2 d;
  in >> d.x >> d.y;
  return d;
}

void collect(Collected& c, const std::vector<ActionEvent>& out) {
  for (const ActionEvent& a : out) {
    // Everything emitted must be a valid action, so gestures can be recorded into traces.
    static const ActionRegistry vocabulary(base_actions());  // camera actions belong to no tool
    const ActionInfo* info = vocabulary.find(a.name);
    ASSERT_NE(info, nullptr) << a.name;
    auto canonical = validate_action_value(*info, a.value);
    ASSERT_TRUE(canonical) << a.name << " " << a.value << ": " << canonical.error();
    EXPECT_EQ(*canonical, a.value);
    c.all.push_back(a);
    if (a.name == "camera.orbit") { c.orbit += pair_of(a.value); ++c.orbits; }
    else if (a.name == "camera.pan") { c.pan += pair_of(a.value); ++c.pans; }
    else if (a.name == "camera.zoom") { c.zoom *= std::stod(a.value); ++c.zooms; }
    else if (a.name == "camera.reset") ++c.resets;
    else ADD_FAILURE() << "unexpected " << a.name;
  }
}

struct Session {
  GestureRecognizer g{GestureSettings{.view_aspect = kAspect}};
  Collected c;
  void operator()(const PointerEvent& e) { collect(c, g.process(e)); }
};

TEST(Gestures, OneFingerDragOrbits) {
  Session r;
  r(finger(PointerPhase::down, 0.0, {0.5f, 0.5f}, 1));
  r(finger(PointerPhase::move, 0.02, {0.505f, 0.5f}, 1));  // within the drag slop
  EXPECT_EQ(r.c.orbits, 0);
  for (int i = 1; i <= 10; ++i) r(finger(PointerPhase::move, 0.02 + 0.02 * i, {0.5f + 0.02f * i, 0.5f - 0.016f * i}, 1));
  r(finger(PointerPhase::up, 0.3, {0.7f, 0.34f}, 1));
  EXPECT_GE(r.c.orbits, 10);
  // The orbits add up to the whole drag, measured in view widths (y scaled by 1/aspect).
  EXPECT_NEAR(r.c.orbit.x, 0.2, 1e-6);
  EXPECT_NEAR(r.c.orbit.y, -0.16 / kAspect, 1e-6);
  EXPECT_EQ(r.c.resets, 0);  // a drag is not a tap
  EXPECT_EQ(r.c.zooms + r.c.pans, 0);
}

TEST(Gestures, PinchZoomsByTheDistanceRatio) {
  Session r;
  r(finger(PointerPhase::down, 0.0, {0.4f, 0.5f}, 1));
  r(finger(PointerPhase::down, 0.01, {0.6f, 0.5f}, 2));
  for (int i = 1; i <= 10; ++i) {
    r(finger(PointerPhase::move, 0.01 * i + 0.01, {0.4f - 0.01f * i, 0.5f}, 1));
    r(finger(PointerPhase::move, 0.01 * i + 0.015, {0.6f + 0.01f * i, 0.5f}, 2));
  }
  EXPECT_NEAR(r.c.zoom, 0.4 / 0.2, 1e-5);  // spreading apart: factor > 1
  EXPECT_NEAR(r.c.pan.x, 0.0, 1e-6);
  EXPECT_NEAR(r.c.pan.y, 0.0, 1e-6);
  EXPECT_EQ(r.c.orbits, 0);
}

TEST(Gestures, TwoFingerDragPans) {
  Session r;
  r(finger(PointerPhase::down, 0.0, {0.4f, 0.5f}, 1));
  r(finger(PointerPhase::down, 0.0, {0.4f, 0.6f}, 2));
  for (int i = 1; i <= 8; ++i) {
    r(finger(PointerPhase::move, 0.02 * i, {0.4f + 0.02f * i, 0.5f + 0.01f * i}, 1));
    r(finger(PointerPhase::move, 0.02 * i, {0.4f + 0.02f * i, 0.6f + 0.01f * i}, 2));
  }
  EXPECT_NEAR(r.c.pan.x, 0.16, 1e-5);
  EXPECT_NEAR(r.c.pan.y, 0.08 / kAspect, 1e-5);
  EXPECT_NEAR(r.c.zoom, 1.0, 1e-5);
  EXPECT_EQ(r.c.orbits, 0);
}

TEST(Gestures, DoubleTapResets) {
  Session r;
  r(finger(PointerPhase::down, 0.0, {0.5f, 0.5f}, 1));
  r(finger(PointerPhase::up, 0.08, {0.5f, 0.5f}, 1));
  r(finger(PointerPhase::down, 0.25, {0.51f, 0.505f}, 2));
  r(finger(PointerPhase::up, 0.32, {0.51f, 0.505f}, 2));
  EXPECT_EQ(r.c.resets, 1);
  ASSERT_EQ(r.c.all.size(), 1u);
  EXPECT_EQ(r.c.all[0].time, 0.32);
  // A third tap right after starts a new pair instead of resetting again.
  r(finger(PointerPhase::down, 0.4, {0.51f, 0.505f}, 3));
  r(finger(PointerPhase::up, 0.45, {0.51f, 0.505f}, 3));
  EXPECT_EQ(r.c.resets, 1);
}

TEST(Gestures, NotADoubleTap) {
  auto taps = [](double gap, glm::vec2 second, double hold) {
    Session r;
    r(finger(PointerPhase::down, 0.0, {0.5f, 0.5f}, 1));
    r(finger(PointerPhase::up, hold, {0.5f, 0.5f}, 1));
    r(finger(PointerPhase::down, hold + gap, second, 1));
    r(finger(PointerPhase::up, hold + gap + 0.05, second, 1));
    return r.c.resets;
  };
  EXPECT_EQ(taps(0.2, {0.5f, 0.5f}, 0.05), 1);
  EXPECT_EQ(taps(0.35, {0.5f, 0.5f}, 0.05), 0);   // too slow
  EXPECT_EQ(taps(0.2, {0.56f, 0.5f}, 0.05), 0);   // too far apart
  EXPECT_EQ(taps(0.2, {0.5f, 0.5f}, 0.4), 0);     // the first press was held
  // A cancelled contact (a palm) is no tap.
  Session r;
  r(finger(PointerPhase::down, 0.0, {0.5f, 0.5f}, 1));
  r(finger(PointerPhase::cancel, 0.05, {0.5f, 0.5f}, 1));
  r(finger(PointerPhase::down, 0.1, {0.5f, 0.5f}, 2));
  r(finger(PointerPhase::up, 0.15, {0.5f, 0.5f}, 2));
  EXPECT_EQ(r.c.resets, 0);
}

TEST(Gestures, LeftoverFingerOfAPinchDoesNotOrbit) {
  Session r;
  r(finger(PointerPhase::down, 0.0, {0.4f, 0.5f}, 1));
  r(finger(PointerPhase::down, 0.0, {0.6f, 0.5f}, 2));
  r(finger(PointerPhase::move, 0.1, {0.65f, 0.5f}, 2));
  r(finger(PointerPhase::up, 0.2, {0.65f, 0.5f}, 2));
  const int before = int(r.c.all.size());
  r(finger(PointerPhase::move, 0.3, {0.2f, 0.2f}, 1));
  r(finger(PointerPhase::up, 0.4, {0.2f, 0.2f}, 1));
  EXPECT_EQ(int(r.c.all.size()), before);
  // The next one-finger drag orbits again.
  r(finger(PointerPhase::down, 1.0, {0.5f, 0.5f}, 3));
  r(finger(PointerPhase::move, 1.1, {0.6f, 0.5f}, 3));
  EXPECT_EQ(r.c.orbits, 1);
}

TEST(Gestures, TenFingersUseTheTwoOldest) {
  Session r;
  for (int i = 0; i < 10; ++i) r(finger(PointerPhase::down, 0.01 * i, {0.05f + 0.1f * i, 0.5f}, 100 + i));
  EXPECT_EQ(r.g.touches(), 10u);
  // The eight younger fingers wander: nothing happens.
  for (int i = 2; i < 10; ++i) r(finger(PointerPhase::move, 0.2, {0.05f + 0.1f * i, 0.3f}, 100 + i));
  EXPECT_TRUE(r.c.all.empty());
  // The two oldest spread apart from 0.1 to 0.2: zoom 2.
  r(finger(PointerPhase::move, 0.3, {0.0f, 0.5f}, 100));
  r(finger(PointerPhase::move, 0.3, {0.2f, 0.5f}, 101));
  EXPECT_NEAR(r.c.zoom, 2.0, 1e-5);
  // The oldest lifts: the next two oldest (101, 102) take over from where they are,
  // with no jump.
  r(finger(PointerPhase::up, 0.4, {0.0f, 0.5f}, 100));
  const double zoom_before = r.c.zoom;
  const glm::dvec2 pan_before = r.c.pan;
  r(finger(PointerPhase::move, 0.5, {0.2f, 0.5f}, 101));  // did not move
  EXPECT_EQ(r.c.zoom, zoom_before);
  EXPECT_EQ(r.c.pan, pan_before);
  r(finger(PointerPhase::move, 0.6, {0.25f, 0.3f}, 102));  // from (0.25, 0.3): no motion
  EXPECT_EQ(r.c.zoom, zoom_before);
  for (int i = 1; i < 10; ++i) r(finger(PointerPhase::up, 0.7, {0.5f, 0.5f}, 100 + i));
  EXPECT_EQ(r.g.touches(), 0u);
  EXPECT_EQ(r.c.orbits, 0);
  EXPECT_EQ(r.c.resets, 0);
}

TEST(Gestures, IgnoresPenMouseUnknownIdsAndNan) {
  Session r;
  PointerEvent p = finger(PointerPhase::down, 0.0, {0.5f, 0.5f}, 1);
  p.source = PointerSource::pen;
  r(p);
  p.source = PointerSource::mouse;
  r(p);
  EXPECT_EQ(r.g.touches(), 0u);
  r(finger(PointerPhase::move, 0.1, {0.9f, 0.9f}, 77));
  r(finger(PointerPhase::up, 0.1, {0.9f, 0.9f}, 77));
  const float nan = std::nanf("");
  r(finger(PointerPhase::down, 0.2, {nan, 0.5f}, 3));
  EXPECT_EQ(r.g.touches(), 0u);
  r(finger(PointerPhase::down, 0.3, {0.5f, 0.5f}, 4));
  r(finger(PointerPhase::move, 0.35, {nan, nan}, 4));
  r(finger(PointerPhase::move, 0.4, {0.6f, 0.5f}, 4));
  EXPECT_EQ(r.c.orbits, 1);
  EXPECT_NEAR(r.c.orbit.x, 0.1, 1e-6);
}

}  // namespace
}  // namespace bs
