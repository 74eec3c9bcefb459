#include "sketch/stroke_ribbon.hpp"

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace bs {
namespace {

constexpr glm::vec2 kView{1280.0f, 800.0f};
constexpr float kPi = std::numbers::pi_v<float>;

float cross2(glm::vec2 a, glm::vec2 b) { return a.x * b.y - a.y * b.x; }

// Is q inside any triangle of the mesh (inclusive, with a tiny tolerance)?
bool covered(const InkMesh& m, glm::vec2 q) {
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const glm::vec2 a = m.vertices[m.indices[t]].pos, b = m.vertices[m.indices[t + 1]].pos,
                    c = m.vertices[m.indices[t + 2]].pos;
    const float area = cross2(b - a, c - a);
    if (std::abs(area) < 1e-9f) continue;
    const float s = area > 0 ? 1.0f : -1.0f;
    const float eps = -1e-4f * std::abs(area);
    if (s * cross2(b - a, q - a) >= eps && s * cross2(c - b, q - b) >= eps && s * cross2(a - c, q - c) >= eps)
      return true;
  }
  return false;
}

void expect_well_formed(const InkMesh& m) {
  ASSERT_EQ(m.indices.size() % 3, 0u);
  for (std::uint32_t i : m.indices) ASSERT_LT(i, m.vertices.size());
  for (const InkVertex& v : m.vertices) {
    ASSERT_TRUE(std::isfinite(v.pos.x) && std::isfinite(v.pos.y) && std::isfinite(v.across) &&
                std::isfinite(v.half_width));
    ASSERT_LE(std::abs(v.across), 1.0f + 1e-6f);
    ASSERT_GT(v.half_width, 0.0f);
  }
}

// Every path point, and points 0.9 half widths off it along the normals of its adjacent
// segments, are inside the ribbon; past the start taper (where the width is locally
// constant) so is the whole disc of 0.9 half widths around it, which is what round joins
// promise on sharp turns. No vertex lies farther from the path than its extent (no spikes).
void expect_covers(const InkMesh& m, const StrokePath& p, const RibbonSettings& rs, float taper_px) {
  const auto& pts = p.points;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const StrokePoint& q = pts[i];
    ASSERT_TRUE(covered(m, q.pos)) << "point " << i;
    for (std::size_t j : {i - 1, i}) {
      if (i == 0 && j != i) continue;
      if (j + 1 >= pts.size()) continue;
      const glm::vec2 d = glm::normalize(pts[j + 1].pos - pts[j].pos);
      const glm::vec2 n{-d.y, d.x};
      ASSERT_TRUE(covered(m, q.pos + 0.9f * q.half_width * n)) << "point " << i;
      ASSERT_TRUE(covered(m, q.pos - 0.9f * q.half_width * n)) << "point " << i;
    }
    if (q.arc < taper_px + 2.0f * q.half_width) continue;
    for (int k = 0; k < 16; ++k) {
      const float a = 2.0f * kPi * float(k) / 16.0f;
      const glm::vec2 off = q.pos + 0.9f * q.half_width * glm::vec2(std::cos(a), std::sin(a));
      ASSERT_TRUE(covered(m, off)) << "point " << i << " dir " << k;
    }
  }
  float max_hw = 0.0f;
  for (const auto& q : pts) max_hw = std::max(max_hw, q.half_width);
  for (const InkVertex& v : m.vertices) {
    float best = 1e30f;
    for (const auto& q : pts) best = std::min(best, glm::distance(v.pos, q.pos));
    EXPECT_LE(best, 1.03f * (max_hw + rs.aa_margin_px) + 1e-3f);
  }
}

StrokePathSettings settings() {
  StrokePathSettings s;
  s.view_px = kView;
  return s;
}

Stroke polyline_stroke(std::vector<glm::vec2> px, float width) {
  Stroke s;
  s.width = width;
  for (std::size_t i = 0; i + 1 < px.size(); ++i)
    for (int k = 0; k < 10; ++k) s.samples.push_back({(px[i] + (px[i + 1] - px[i]) * (k / 10.0f)) / kView, 1.0f, 0.0});
  s.samples.push_back({px.back() / kView, 1.0f, 0.0});
  return s;
}

TEST(StrokeRibbon, CoversACurvedStroke) {
  Stroke s;
  s.width = 0.02f;  // 16 px
  for (int i = 0; i < 60; ++i) {
    const float t = float(i) / 59.0f;
    s.samples.push_back({glm::vec2(200 + 400 * t, 400 + 120 * std::sin(6.0f * t)) / kView, 0.3f + 0.7f * t, 0.0});
  }
  const StrokePath p = process_stroke(s, settings());
  InkMesh m;
  RibbonSettings rs;
  append_ribbon(p, pack_rgba8({0, 0, 0, 1}), rs, m);
  expect_well_formed(m);
  expect_covers(m, p, rs, settings().taper_px);
}

TEST(StrokeRibbon, SharpTurnsHaveNoGapsOrSpikes) {
  // A zig-zag with 150 and 170 degree turns and a full reversal, thick.
  const Stroke s = polyline_stroke({{100, 100}, {300, 120}, {120, 200}, {400, 210}, {200, 212}}, 0.03f);
  StrokePathSettings ps = settings();
  ps.smoothing_iterations = 0;  // keep the corners sharp
  const StrokePath p = process_stroke(s, ps);
  InkMesh m;
  RibbonSettings rs;
  append_ribbon(p, pack_rgba8({0, 0, 0, 1}), rs, m);
  expect_well_formed(m);
  expect_covers(m, p, rs, settings().taper_px);
}

TEST(StrokeRibbon, ADotIsRound) {
  Stroke s;
  s.width = 0.025f;  // 20 px
  s.samples.push_back({{0.5f, 0.5f}, 1.0f, 0.0});
  const StrokePath p = process_stroke(s, settings());
  ASSERT_TRUE(p.is_dot());
  InkMesh m;
  RibbonSettings rs;
  append_ribbon(p, pack_rgba8({0, 0, 0, 1}), rs, m);
  expect_well_formed(m);
  const glm::vec2 c = p.points[0].pos;
  const float e = p.points[0].half_width + rs.aa_margin_px;
  EXPECT_GE(m.indices.size() / 3, 16u);
  float area = 0.0f;
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const glm::vec2 a = m.vertices[m.indices[t]].pos, b = m.vertices[m.indices[t + 1]].pos,
                    d = m.vertices[m.indices[t + 2]].pos;
    area += 0.5f * std::abs(cross2(b - a, d - a));
  }
  // An inscribed polygon whose chords stay within max_sagitta of the circle.
  EXPECT_LE(area, kPi * e * e);
  EXPECT_GE(area, kPi * (e - rs.max_sagitta_px) * (e - rs.max_sagitta_px));
  for (const InkVertex& v : m.vertices) {
    if (v.across == 0.0f) EXPECT_LT(glm::distance(v.pos, c), 1e-4f);
    else EXPECT_NEAR(glm::distance(v.pos, c), e, 1e-3f);
  }
  for (int k = 0; k < 64; ++k) {
    const float a = 2.0f * kPi * k / 64.0f;
    EXPECT_TRUE(covered(m, c + 0.97f * e * glm::vec2(std::cos(a), std::sin(a))));
    EXPECT_FALSE(covered(m, c + 1.01f * e * glm::vec2(std::cos(a), std::sin(a))));
  }
}

TEST(StrokeRibbon, AppendsWithAbsoluteIndicesAndSkipsBadPoints) {
  InkMesh m;
  RibbonSettings rs;
  StrokePath a = polyline_path({{10, 10}, {50, 10}}, 4.0f);
  append_ribbon(a, 0xff000000u, rs, m);
  const std::size_t first = m.vertices.size();
  StrokePath b = polyline_path({{10, 40}, {50, 40}}, 4.0f);
  b.points.insert(b.points.begin() + 1, StrokePoint{{std::nanf(""), 0.0f}, 2.0f, 0.0f});
  append_ribbon(b, 0xff0000ffu, rs, m);
  expect_well_formed(m);
  bool any_second = false;
  for (std::size_t t = 0; t < m.indices.size(); ++t) any_second |= m.indices[t] >= first;
  EXPECT_TRUE(any_second);
  EXPECT_TRUE(covered(m, {30, 40}));
  EXPECT_TRUE(covered(m, {30, 10}));
  EXPECT_FALSE(covered(m, {30, 25}));
  InkMesh empty;
  append_ribbon(StrokePath{}, 0, rs, empty);
  EXPECT_TRUE(empty.vertices.empty());
}

TEST(StrokeRibbon, SimplificationDropsInvisiblePointsOnly) {
  // A smooth wide arc: far fewer triangles simplified, and the ribbon still covers it.
  Stroke s;
  s.width = 0.01f;
  for (int i = 0; i < 100; ++i) {
    const float a = 1.2f * float(i) / 99.0f;
    s.samples.push_back({(glm::vec2(640, 400) + 300.0f * glm::vec2(std::cos(a), std::sin(a))) / kView, 1.0f, 0.0});
  }
  const StrokePath p = process_stroke(s, settings());
  RibbonSettings exact;
  exact.simplify_px = 0.0f;
  RibbonSettings simple;
  InkMesh a, b;
  append_ribbon(p, 0xff000000u, exact, a);
  append_ribbon(p, 0xff000000u, simple, b);
  EXPECT_LT(b.indices.size() * 3, a.indices.size());
  expect_well_formed(b);
  expect_covers(b, p, simple, settings().taper_px);
  // A corner is never simplified away.
  const StrokePath corner = polyline_path({{100, 100}, {150, 100}, {200, 100}, {200, 150}}, 6.0f);
  InkMesh c;
  append_ribbon(corner, 0xff000000u, simple, c);
  EXPECT_TRUE(covered(c, {200, 100}));
  EXPECT_TRUE(covered(c, {202.5f, 97.5f}));  // the outer corner, filled by the round join
  EXPECT_FALSE(covered(c, {150, 130}));
}

TEST(StrokeRibbon, ColourPacking) {
  EXPECT_EQ(pack_rgba8({1, 0, 0, 1}), 0xff0000ffu);
  EXPECT_EQ(pack_rgba8({0, 0, 1, 0}), 0x00ff0000u);
  EXPECT_EQ(pack_rgba8({std::nanf(""), 2, -1, 1}), 0xff00ff00u);
  EXPECT_NEAR(linear_to_srgb({0.5f, 0, 1, 1}).r, 0.7354f, 1e-3f);
}

}  // namespace
}  // namespace bs
