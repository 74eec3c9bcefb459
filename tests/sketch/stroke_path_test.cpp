#include "sketch/stroke_path.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace bs {
namespace {

constexpr glm::vec2 kView{1280.0f, 800.0f};

Stroke line_stroke(glm::vec2 a_px, glm::vec2 b_px, int n, float pressure = 1.0f) {
  Stroke s;
  for (int i = 0; i < n; ++i) {
    const float t = float(i) / float(n - 1);
    s.samples.push_back({(a_px + (b_px - a_px) * t) / kView, pressure, 0.01 * i});
  }
  return s;
}

Stroke circle_stroke(glm::vec2 c_px, float r_px, int n) {
  Stroke s;
  for (int i = 0; i < n; ++i) {
    const float a = 1.5f * std::numbers::pi_v<float> * float(i) / float(n - 1);
    s.samples.push_back({(c_px + r_px * glm::vec2(std::cos(a), std::sin(a))) / kView, 0.7f, 0.01 * i});
  }
  return s;
}

StrokePathSettings settings() {
  StrokePathSettings s;
  s.view_px = kView;
  return s;
}

TEST(StrokePath, ResampledSpacingIsUniform) {
  // A curved stroke with irregular raw sample spacing (dense then sparse).
  Stroke s = circle_stroke({600, 400}, 150, 40);
  const StrokePath p = process_stroke(s, settings());
  ASSERT_GT(p.points.size(), 100u);
  const float sp = settings().spacing_px;
  for (std::size_t i = 1; i + 1 < p.points.size(); ++i) {
    const float d = glm::distance(p.points[i - 1].pos, p.points[i].pos);
    EXPECT_NEAR(d, sp, 0.02f * sp) << "at " << i;
  }
  const float tail = glm::distance(p.points[p.points.size() - 2].pos, p.points.back().pos);
  EXPECT_GT(tail, 0.3f * sp);
  EXPECT_LT(tail, 1.36f * sp);
}

TEST(StrokePath, SmoothingKeepsEndpointsAndRemovesJitter) {
  Stroke s = line_stroke({100, 100}, {700, 100}, 200);
  // Zig-zag jitter of +-1.5 px across the line.
  for (std::size_t i = 0; i < s.samples.size(); ++i) s.samples[i].pos.y += ((i % 2) ? 1.5f : -1.5f) / kView.y;
  const glm::vec2 first = s.samples.front().pos * kView;
  const glm::vec2 last = s.samples.back().pos * kView;
  const StrokePath p = process_stroke(s, settings());
  ASSERT_GE(p.points.size(), 2u);
  EXPECT_LT(glm::distance(p.points.front().pos, first), 1e-3f);
  // The last point is exactly at the pen tip: a live stroke does not lag.
  EXPECT_LT(glm::distance(p.points.back().pos, last), 1e-3f);
  float max_dev = 0.0f;
  for (std::size_t i = 5; i + 5 < p.points.size(); ++i) max_dev = std::max(max_dev, std::abs(p.points[i].pos.y - 100.0f));
  EXPECT_LT(max_dev, 0.75f);  // jitter halved at least
}

TEST(StrokePath, SmoothingDoesNotShrinkACircle) {
  const StrokePath p = process_stroke(circle_stroke({600, 400}, 60, 300), settings());
  for (std::size_t i = 10; i + 10 < p.points.size(); ++i)
    EXPECT_NEAR(glm::distance(p.points[i].pos, glm::vec2(600, 400)), 60.0f, 0.3f);
}

TEST(StrokePath, WidthIsStrictlyIncreasingInPressureWithAHairlineAtZero) {
  const StrokePathSettings s = settings();
  const float w_max = 0.006f * kView.y;
  float prev = -1.0f;
  for (int i = 0; i <= 100; ++i) {
    const float w = pressure_to_width_px(float(i) / 100.0f, w_max, s);
    EXPECT_GT(w, prev);
    prev = w;
  }
  EXPECT_FLOAT_EQ(pressure_to_width_px(0.0f, w_max, s), s.min_width_px);
  EXPECT_FLOAT_EQ(pressure_to_width_px(1.0f, w_max, s), w_max);
  // And through the whole pipeline, away from the start taper.
  const StrokePath light = process_stroke(line_stroke({100, 300}, {500, 300}, 50, 0.2f), s);
  const StrokePath firm = process_stroke(line_stroke({100, 300}, {500, 300}, 50, 0.9f), s);
  const StrokePath zero = process_stroke(line_stroke({100, 300}, {500, 300}, 50, 0.0f), s);
  EXPECT_LT(light.points[100].half_width, firm.points[100].half_width);
  EXPECT_NEAR(zero.points[100].half_width, 0.5f * s.min_width_px, 1e-5f);
}

TEST(StrokePath, StartIsTapered) {
  const StrokePath p = process_stroke(line_stroke({100, 300}, {500, 300}, 50), settings());
  EXPECT_LT(p.points.front().half_width, 0.5f * p.points[50].half_width);
  for (std::size_t i = 1; i < 10; ++i) EXPECT_GE(p.points[i].half_width, p.points[i - 1].half_width);
}

TEST(StrokePath, NanSamplesAreDroppedAndDuplicatesCollapsed) {
  Stroke s = line_stroke({100, 100}, {300, 100}, 20);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  s.samples.insert(s.samples.begin() + 5, StrokeSample{{nan, 0.2f}, 1.0f, 0.0});
  s.samples.insert(s.samples.begin() + 9, StrokeSample{{0.1f, 0.1f}, nan, 0.0});
  s.samples.insert(s.samples.begin() + 12, s.samples[11]);
  s.samples.insert(s.samples.begin() + 12, s.samples[11]);
  const StrokePath p = process_stroke(s, settings());
  ASSERT_GT(p.points.size(), 50u);
  for (const StrokePoint& q : p.points) {
    EXPECT_TRUE(std::isfinite(q.pos.x) && std::isfinite(q.pos.y) && std::isfinite(q.half_width));
    EXPECT_NEAR(q.pos.y, 100.0f, 1e-3f);  // the NaN-pressure sample at (0.1,0.1) was dropped
  }
  EXPECT_NEAR(p.length, 200.0f, 0.5f);
}

TEST(StrokePath, SingleSampleAndTinyStrokesAreDots) {
  Stroke one;
  one.samples.push_back({{0.5f, 0.5f}, 0.5f, 0.0});
  const StrokePath a = process_stroke(one, settings());
  ASSERT_TRUE(a.is_dot());
  EXPECT_NEAR(a.points[0].pos.x, 640.0f, 1e-3f);
  EXPECT_GT(a.points[0].half_width, 0.5f * settings().min_width_px);

  Stroke same = one;
  same.samples.push_back(one.samples[0]);
  same.samples.push_back(one.samples[0]);
  EXPECT_TRUE(process_stroke(same, settings()).is_dot());

  Stroke all_nan;
  all_nan.samples.push_back({{std::nanf(""), 0.5f}, 0.5f, 0.0});
  EXPECT_TRUE(process_stroke(all_nan, settings()).points.empty());
  EXPECT_TRUE(process_stroke(Stroke{}, settings()).points.empty());
}

TEST(StrokePath, BadViewOrWidthDoesNotCrash) {
  StrokePathSettings s = settings();
  s.view_px = {0.0f, 0.0f};
  EXPECT_TRUE(process_stroke(line_stroke({1, 1}, {100, 100}, 10), s).points.empty());
  Stroke w = line_stroke({100, 100}, {200, 100}, 10);
  w.width = std::nanf("");
  const StrokePath p = process_stroke(w, settings());
  ASSERT_FALSE(p.points.empty());
  for (const auto& q : p.points) EXPECT_TRUE(std::isfinite(q.half_width));
}

}  // namespace
}  // namespace bs
