#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "edit/region_brush.hpp"
#include "util/shape_test_helpers.hpp"

namespace bs {
namespace {

constexpr float kAspect = 1.6f;
const float kNaN = std::numeric_limits<float>::quiet_NaN();

float max_radius(const BrushRegion& r) {
  float m = 0.0f;
  for (const BrushStamp& s : r.stamps()) m = std::max(m, s.radius);
  return m;
}

TEST(RegionBrush, StampsAreInViewHeightUnitsAndRound) {
  test::Painter p(kAspect);
  p.tool.apply(p.event(PointerPhase::down, {0.25f, 0.75f}, 1.0f, false));
  ASSERT_EQ(p.tool.live_region().stamps().size(), 1u);
  const BrushStamp s = p.tool.live_region().stamps()[0];
  EXPECT_FLOAT_EQ(s.center.x, 0.25f * kAspect);
  EXPECT_FLOAT_EQ(s.center.y, 0.75f);
  EXPECT_FLOAT_EQ(s.radius, RegionBrush::kDefaultBaseRadius);
  EXPECT_FALSE(s.erase);
  EXPECT_TRUE(p.tool.painting());
  EXPECT_TRUE(p.tool.has_live_region());
}

TEST(RegionBrush, PressureScalesTheBrush) {
  EXPECT_FLOAT_EQ(RegionBrush::pressure_scale(1.0f), 1.0f);
  EXPECT_FLOAT_EQ(RegionBrush::pressure_scale(0.0f), RegionBrush::kMinPressureScale);
  EXPECT_FLOAT_EQ(RegionBrush::pressure_scale(0.5f), 0.5f * (1.0f + RegionBrush::kMinPressureScale));
  EXPECT_FLOAT_EQ(RegionBrush::pressure_scale(7.0f), 1.0f);  // clamped
  for (float pr : {0.2f, 0.5f, 1.0f}) {
    test::Painter p(kAspect);
    ASSERT_TRUE(p.tool.set_base_radius(0.04f));
    p.stroke(test::polyline({{0.2f, 0.5f}, {0.6f, 0.5f}}, kAspect), pr);
    for (const BrushStamp& s : p.tool.live_region().stamps())
      EXPECT_FLOAT_EQ(s.radius, 0.04f * RegionBrush::pressure_scale(pr));
    // The band is gap-free: consecutive stamps overlap.
    const auto& st = p.tool.live_region().stamps();
    for (std::size_t i = 1; i < st.size(); ++i)
      EXPECT_LE(glm::distance(st[i].center, st[i - 1].center), 0.26f * st[i].radius);
  }
  // Pressing harder on the spot paints a larger stamp there.
  test::Painter p(kAspect);
  p.tool.apply(p.event(PointerPhase::down, {0.5f, 0.5f}, 0.1f, false));
  p.tool.apply(p.event(PointerPhase::move, {0.5f, 0.5f}, 1.0f, false));
  EXPECT_FLOAT_EQ(max_radius(p.tool.live_region()), RegionBrush::kDefaultBaseRadius);
  EXPECT_FALSE(p.tool.set_base_radius(kNaN));
  EXPECT_FALSE(p.tool.set_base_radius(-1.0f));
}

TEST(RegionBrush, CommitsAfterTheDelayAndNotBefore) {
  test::Painter p(kAspect);
  p.stroke(test::polyline({{0.2f, 0.5f}, {0.6f, 0.5f}}, kAspect));
  const double lifted = p.t - 1.0 / 120.0;  // time of the up event
  ASSERT_TRUE(p.tool.commit_deadline().has_value());
  EXPECT_NEAR(*p.tool.commit_deadline(), lifted + RegionBrush::kCommitDelay, 1e-12);
  EXPECT_FALSE(p.tool.step(lifted + 0.5 * RegionBrush::kCommitDelay));
  EXPECT_FALSE(p.tool.step(lifted + RegionBrush::kCommitDelay - 0.01));
  EXPECT_FALSE(p.tool.has_committed());
  EXPECT_TRUE(p.tool.has_live_region());
  EXPECT_TRUE(p.tool.step(lifted + RegionBrush::kCommitDelay));
  auto c = p.tool.take_committed();
  ASSERT_TRUE(c.has_value());
  EXPECT_FLOAT_EQ(c->aspect, kAspect);
  EXPECT_GT(c->region.stamps().size(), 10u);
  EXPECT_FALSE(p.tool.has_live_region());
  EXPECT_FALSE(p.tool.take_committed().has_value());
  // Nothing left to commit.
  EXPECT_FALSE(p.tool.step(lifted + 10.0));
}

TEST(RegionBrush, NewStrokeBeforeTheDelayAddsToTheSameRegion) {
  test::Painter p(kAspect);
  p.stroke(test::polyline({{0.2f, 0.3f}, {0.6f, 0.3f}}, kAspect));
  const std::size_t first = p.tool.live_region().stamps().size();
  p.t += 0.4;  // lift shorter than the delay
  EXPECT_FALSE(p.tool.step(p.t));
  p.tool.apply(p.event(PointerPhase::down, {0.4f, 0.3f}, 1.0f, false));
  // While the pen is down nothing commits, however long.
  EXPECT_FALSE(p.tool.step(p.t + 5.0));
  p.t += 5.0;
  p.tool.apply(p.event(PointerPhase::move, {0.4f, 0.7f}, 1.0f, false));
  p.tool.apply(p.event(PointerPhase::up, {0.4f, 0.7f}, 1.0f, false));
  EXPECT_GT(p.tool.live_region().stamps().size(), first);
  auto c = p.commit();
  ASSERT_TRUE(c.has_value());
  EXPECT_GT(c->region.stamps().size(), first);
  EXPECT_FALSE(p.tool.has_committed());  // one region, not two
}

TEST(RegionBrush, CommitNowCommitsAtOnceEvenMidStroke) {
  test::Painter p(kAspect);
  p.tool.apply(p.event(PointerPhase::down, {0.5f, 0.5f}, 1.0f, false));
  p.tool.apply(p.event(PointerPhase::move, {0.6f, 0.5f}, 1.0f, false));
  EXPECT_TRUE(p.tool.commit_now());
  EXPECT_FALSE(p.tool.painting());
  // The rest of that contact's stroke is ignored: it was ended by the commit.
  p.tool.apply(p.event(PointerPhase::move, {0.7f, 0.5f}, 1.0f, false));
  EXPECT_FALSE(p.tool.has_live_region());
  ASSERT_TRUE(p.tool.take_committed().has_value());
  EXPECT_FALSE(p.tool.commit_now());  // nothing to commit
}

TEST(RegionBrush, EraserRemovesFromTheLiveRegion) {
  test::Painter p(kAspect);
  p.stroke(test::polyline({{0.2f, 0.5f}, {0.8f, 0.5f}}, kAspect));
  const std::size_t painted = p.tool.live_region().stamps().size();
  // Erase across the middle with a wide eraser.
  p.tool.set_base_radius(0.06f);
  p.stroke(test::polyline({{0.5f, 0.3f}, {0.5f, 0.7f}}, kAspect), 1.0f, /*eraser=*/true);
  const auto& st = p.tool.live_region().stamps();
  ASSERT_GT(st.size(), painted);
  for (std::size_t i = painted; i < st.size(); ++i) EXPECT_TRUE(st[i].erase);
  auto c = p.commit();
  ASSERT_TRUE(c.has_value());
  // The raster of the committed region has two pieces now: the middle is gone.
  const RegionGrid g = rasterize_region(c->region, RegionRasterSettings{});
  const glm::vec2 mid(0.5f * kAspect, 0.5f);
  const int i = int((mid.x - g.origin.x) / g.cell), j = int((mid.y - g.origin.y) / g.cell);
  ASSERT_TRUE(i >= 0 && i < g.w && j >= 0 && j < g.h);
  EXPECT_EQ(g.inside[std::size_t(j) * g.w + i], 0);
  const glm::vec2 left(0.3f * kAspect, 0.5f);
  const int li = int((left.x - g.origin.x) / g.cell), lj = int((left.y - g.origin.y) / g.cell);
  EXPECT_EQ(g.inside[std::size_t(lj) * g.w + li], 1);

  // Everything erased: nothing is committed.
  test::Painter q(kAspect);
  q.stroke({{0.5f, 0.5f}});
  q.tool.set_base_radius(0.1f);
  q.stroke({{0.5f, 0.5f}}, 1.0f, true);
  EXPECT_FALSE(q.commit().has_value());
  // The eraser on an empty region does nothing and arms no commit.
  test::Painter e(kAspect);
  e.stroke(test::polyline({{0.2f, 0.5f}, {0.8f, 0.5f}}, kAspect), 1.0f, true);
  EXPECT_TRUE(e.tool.live_region().stamps().empty());
  EXPECT_FALSE(e.tool.commit_deadline().has_value());
  EXPECT_FALSE(e.commit().has_value());
}

TEST(RegionBrush, CancelDropsOnlyThatStroke) {
  test::Painter p(kAspect);
  p.stroke(test::polyline({{0.2f, 0.3f}, {0.6f, 0.3f}}, kAspect));
  const auto before = p.tool.live_region().stamps();
  p.tool.apply(p.event(PointerPhase::down, {0.2f, 0.7f}, 1.0f, false));
  p.tool.apply(p.event(PointerPhase::move, {0.6f, 0.7f}, 1.0f, false));
  EXPECT_GT(p.tool.live_region().stamps().size(), before.size());
  p.tool.apply(p.event(PointerPhase::cancel, {0.6f, 0.7f}, 1.0f, false));
  const auto& after = p.tool.live_region().stamps();
  ASSERT_EQ(after.size(), before.size());
  for (std::size_t i = 0; i < after.size(); ++i) EXPECT_EQ(after[i].center, before[i].center);
  EXPECT_FALSE(p.tool.painting());
  EXPECT_TRUE(p.tool.commit_deadline().has_value());
  // Cancelling the only stroke leaves nothing to commit.
  test::Painter q(kAspect);
  q.tool.apply(q.event(PointerPhase::down, {0.2f, 0.7f}, 1.0f, false));
  q.tool.apply(q.event(PointerPhase::move, {0.6f, 0.7f}, 1.0f, false));
  q.tool.apply(q.event(PointerPhase::cancel, {0.6f, 0.7f}, 1.0f, false));
  EXPECT_FALSE(q.tool.has_live_region());
  EXPECT_FALSE(q.tool.commit_deadline().has_value());
  EXPECT_FALSE(q.commit().has_value());
}

TEST(RegionBrush, TouchIsNotTheBrushAndHoverIsIgnored) {
  test::Painter p(kAspect);
  EXPECT_FALSE(p.tool.apply(p.event(PointerPhase::down, {0.5f, 0.5f}, 1.0f, false, PointerSource::touch)));
  EXPECT_TRUE(p.tool.apply(p.event(PointerPhase::move, {0.5f, 0.5f}, 1.0f, false)));  // hover
  EXPECT_FALSE(p.tool.has_live_region());
  EXPECT_TRUE(p.tool.apply(p.event(PointerPhase::down, {0.5f, 0.5f}, 1.0f, false, PointerSource::mouse)));
  EXPECT_TRUE(p.tool.has_live_region());
}

TEST(RegionBrush, NaNInputHasADefinedOutcome) {
  // NaN position on down: no stroke; on move: the sample is skipped.
  test::Painter p(kAspect);
  p.tool.apply(p.event(PointerPhase::down, {kNaN, 0.5f}, 1.0f, false));
  EXPECT_FALSE(p.tool.painting());
  EXPECT_FALSE(p.tool.has_live_region());
  p.tool.apply(p.event(PointerPhase::down, {0.2f, 0.5f}, 1.0f, false));
  p.tool.apply(p.event(PointerPhase::move, {0.3f, kNaN}, 1.0f, false));
  p.tool.apply(p.event(PointerPhase::move, {0.4f, 0.5f}, 1.0f, false));
  for (const BrushStamp& s : p.tool.live_region().stamps()) {
    EXPECT_TRUE(std::isfinite(s.center.x) && std::isfinite(s.center.y));
    EXPECT_NEAR(s.center.y, 0.5f, 1e-6f);
  }
  // NaN pressure: the stroke's last valid pressure, or full pressure from the start.
  test::Painter q(kAspect);
  q.stroke(test::polyline({{0.2f, 0.5f}, {0.6f, 0.5f}}, kAspect), kNaN);
  ASSERT_FALSE(q.tool.live_region().stamps().empty());
  for (const BrushStamp& s : q.tool.live_region().stamps()) EXPECT_FLOAT_EQ(s.radius, RegionBrush::kDefaultBaseRadius);
  test::Painter r(kAspect);
  r.tool.apply(r.event(PointerPhase::down, {0.2f, 0.5f}, 0.0f, false));
  r.tool.apply(r.event(PointerPhase::move, {0.4f, 0.5f}, kNaN, false));
  for (const BrushStamp& s : r.tool.live_region().stamps())
    EXPECT_FLOAT_EQ(s.radius, RegionBrush::kDefaultBaseRadius * RegionBrush::kMinPressureScale);
  // NaN times: the latest finite time stands in, so the commit still happens on time.
  test::Painter t(kAspect);
  t.tool.apply(t.event(PointerPhase::down, {0.5f, 0.5f}, 1.0f, false));
  PointerEvent up = t.event(PointerPhase::up, {0.5f, 0.5f}, 1.0f, false);
  up.time = std::numeric_limits<double>::quiet_NaN();
  t.tool.apply(up);
  ASSERT_TRUE(t.tool.commit_deadline().has_value());
  EXPECT_NEAR(*t.tool.commit_deadline(), RegionBrush::kCommitDelay, 1e-9);
  EXPECT_FALSE(t.tool.step(std::numeric_limits<double>::quiet_NaN()));
  EXPECT_TRUE(t.tool.step(1.0));
}

TEST(RegionBrush, StrokeLeavingTheScreenIsClampedToItsEdge) {
  test::Painter p(kAspect);
  p.stroke(test::polyline({{0.7f, 0.5f}, {1.4f, 0.5f}, {1.4f, -0.3f}}, kAspect));
  float max_u = 0.0f, min_v = 1.0f;
  for (const BrushStamp& s : p.tool.live_region().stamps()) {
    max_u = std::max(max_u, s.center.x);
    min_v = std::min(min_v, s.center.y);
  }
  EXPECT_FLOAT_EQ(max_u, kAspect);
  EXPECT_FLOAT_EQ(min_v, 0.0f);
}

TEST(RegionBrush, AspectChangeKeepsStampsOverTheSameScenePoints) {
  test::Painter p(kAspect);
  p.tool.apply(p.event(PointerPhase::down, {0.25f, 0.5f}, 1.0f, false));
  ASSERT_TRUE(p.tool.set_aspect(2.0f));
  // u - aspect / 2 is invariant: (0.25 * 1.6 - 0.8) = -0.4 -> u = 0.6 at aspect 2.
  EXPECT_NEAR(p.tool.live_region().stamps()[0].center.x, 0.6f, 1e-6f);
  EXPECT_FALSE(p.tool.set_aspect(0.0f));
  EXPECT_FALSE(p.tool.set_aspect(kNaN));
  EXPECT_FLOAT_EQ(p.tool.aspect(), 2.0f);
}

TEST(RegionBrush, SameEventsGiveTheSameStamps) {
  auto run = [] {
    test::Painter p(kAspect);
    p.stroke(test::circle({0.5f, 0.5f}, 0.2f, kAspect), 0.7f);
    p.stroke(test::polyline({{0.3f, 0.2f}, {0.7f, 0.8f}}, kAspect), 0.4f, true);
    return p.commit();
  };
  const auto a = run(), b = run();
  ASSERT_TRUE(a && b);
  ASSERT_EQ(a->region.stamps().size(), b->region.stamps().size());
  for (std::size_t i = 0; i < a->region.stamps().size(); ++i) {
    EXPECT_EQ(a->region.stamps()[i].center, b->region.stamps()[i].center);
    EXPECT_EQ(a->region.stamps()[i].radius, b->region.stamps()[i].radius);
    EXPECT_EQ(a->region.stamps()[i].erase, b->region.stamps()[i].erase);
  }
}

}  // namespace
}  // namespace bs
