#include "synth/support_analysis.hpp"

#include <gtest/gtest.h>

#include "synth_fixtures.hpp"
#include "util/field_statistics.hpp"

namespace bs::synth {
namespace {

using namespace test;

const Support& root_of(const SupportTree& t) { return t.supports[std::size_t(t.root)]; }

TEST(SupportAnalysis, ElementDescriptorOfAStraightStroke) {
  const StrokeElement e = describe_element(line_stroke({1.0f, 2.0f}, 0.5f, 2.0f));
  EXPECT_NEAR(e.angle, 0.5f, 1e-4f);
  EXPECT_NEAR(e.length, 2.0f, 1e-4f);
  EXPECT_NEAR(e.center.x, 1.0f, 1e-4f);
  EXPECT_NEAR(e.center.y, 2.0f, 1e-4f);
  EXPECT_LT(e.anisotropy, 0.01f);
  EXPECT_FALSE(e.point_like);
  EXPECT_NEAR(e.curvature, 0.0f, 1e-3f);
}

TEST(SupportAnalysis, ParallelFibresFormOneBandOfChains) {
  const SupportTree t = analyse_supports(parallel_fibres());
  ASSERT_EQ(root_of(t).children.size(), 1u);
  const Support& band = t.supports[std::size_t(root_of(t).children[0])];
  EXPECT_EQ(band.kind, SupportKind::band);
  EXPECT_EQ(band.children.size(), 9u);
  EXPECT_NEAR(std::abs(axial_difference(band.angle, 0.52f)), 0.0f, 0.03f);
  // side by side: lateral spacing ~0.1, small along scatter
  EXPECT_NEAR(band.ribbon.spacing_mean, 0.1f, 0.01f);
  EXPECT_LT(band.ribbon.offset_std, 0.05f);
  for (int c : band.children) EXPECT_EQ(t.supports[std::size_t(c)].kind, SupportKind::chain);
}

TEST(SupportAnalysis, CrossingFamiliesStayApart) {
  const SupportTree t = analyse_supports(crossing_families());
  ASSERT_EQ(root_of(t).children.size(), 2u);
  std::vector<float> angles;
  for (int c : root_of(t).children) {
    const Support& s = t.supports[std::size_t(c)];
    EXPECT_EQ(s.kind, SupportKind::band);
    EXPECT_EQ(s.children.size(), 6u);
    angles.push_back(s.angle);
  }
  EXPECT_GT(std::abs(axial_difference(angles[0], angles[1])), 1.4f);
}

TEST(SupportAnalysis, GroupsOfFibresMakeBandsOfBands) {
  const SupportTree t = analyse_supports(grouped_fibres());
  ASSERT_EQ(root_of(t).children.size(), 1u);
  const Support& top = t.supports[std::size_t(root_of(t).children[0])];
  EXPECT_EQ(top.kind, SupportKind::band);
  EXPECT_EQ(top.level, 2);
  ASSERT_EQ(top.children.size(), 3u);
  // the coarse ribbon: group centres 0.12 + 0.3 apart
  EXPECT_NEAR(top.ribbon.spacing_mean, 0.42f, 0.01f);
  for (int c : top.children) {
    const Support& b = t.supports[std::size_t(c)];
    EXPECT_EQ(b.kind, SupportKind::band);
    EXPECT_EQ(b.level, 1);
    EXPECT_EQ(b.children.size(), 3u);
    EXPECT_NEAR(b.ribbon.spacing_mean, 0.06f, 0.005f);
  }
}

TEST(SupportAnalysis, DashesChainWithRegularSpacing) {
  Exemplar ex;
  for (int i = 0; i < 5; ++i) ex.strokes.push_back(line_stroke({0.1f + 0.2f * float(i), 0.5f}, 0.0f, 0.12f));
  const SupportTree t = analyse_supports(ex);
  ASSERT_EQ(root_of(t).children.size(), 1u);
  const Support& c = t.supports[std::size_t(root_of(t).children[0])];
  EXPECT_EQ(c.kind, SupportKind::chain);
  EXPECT_EQ(c.shape, SupportShape::linear);
  EXPECT_EQ(c.children.size(), 5u);
  EXPECT_NEAR(c.ribbon.spacing_mean, 0.2f, 1e-3f);
  EXPECT_NEAR(c.ribbon.spacing_std, 0.0f, 1e-3f);
  EXPECT_NEAR(c.extent_max - c.extent_min, 0.92f, 1e-3f);
}

TEST(SupportAnalysis, DashesAlongAnArcMakeACurvedChain) {
  Exemplar ex;
  for (int i = 0; i < 7; ++i) {
    const float a = 1.2f + 0.12f * float(i);
    const glm::vec2 c = glm::vec2(0.5f, -0.5f) + 1.2f * glm::vec2(std::cos(a), std::sin(a));
    ex.strokes.push_back(line_stroke(c, a + 0.5f * kPi, 0.1f));
  }
  const SupportTree t = analyse_supports(ex);
  ASSERT_EQ(root_of(t).children.size(), 1u);
  const Support& c = t.supports[std::size_t(root_of(t).children[0])];
  EXPECT_EQ(c.kind, SupportKind::chain);
  EXPECT_EQ(c.shape, SupportShape::curved);
  EXPECT_LT(c.fit_residual, 0.005f);
  for (float a : c.child_angles) EXPECT_LT(std::abs(a), 0.05f);  // along the curve's tangent
}

TEST(SupportAnalysis, DotsAreAPointSupportWithTheirDensity) {
  const SupportTree t = analyse_supports(sparse_dots());
  ASSERT_EQ(root_of(t).children.size(), 1u);
  const Support& p = t.supports[std::size_t(root_of(t).children[0])];
  EXPECT_EQ(p.kind, SupportKind::points);
  // 16 dots over the area they cover (hull padded by half their spacing), measured here
  // independently: not over the frame.
  std::vector<::bs::test::Polyline> lines;
  for (auto& s : sparse_dots().strokes) lines.push_back(s.points);
  const auto extent = ::bs::test::exemplar_extent(lines, {0.0f, 0.0f}, {1.0f, 1.0f});
  EXPECT_NEAR(t.extent.area, extent.area, 1e-4f);
  EXPECT_NEAR(t.extent.spacing, extent.spacing, 1e-5f);
  EXPECT_NEAR(p.density, 16.0f / extent.area, 1e-3f);
  // The Poisson-disk radius of that density, below the closest pair (> 0.15 apart).
  EXPECT_NEAR(p.min_distance, std::sqrt(kPoissonPacking / p.density), 1e-5f);
  EXPECT_GT(p.min_distance, 0.1f);
  EXPECT_LT(p.min_distance, 0.25f);
}

TEST(SupportAnalysis, BadInputHasADefinedOutcome) {
  Exemplar ex;
  ex.frame_min = {1, 1};
  ex.frame_max = {1, 1};  // degenerate
  ExemplarStroke bad;
  bad.points = {{NAN, 0.0f}, {INFINITY, 1.0f}};
  ex.strokes.push_back(bad);
  ex.strokes.push_back(line_stroke({0.5f, 0.5f}, 0.3f, 0.4f));
  ex.strokes.push_back(ExemplarStroke{});  // empty
  const SupportTree t = analyse_supports(ex);
  EXPECT_EQ(t.elements.size(), 1u);
  EXPECT_FALSE(t.note.empty());
  EXPECT_GT(t.frame_max.x, t.frame_min.x);
  EXPECT_GT(t.frame_max.y, t.frame_min.y);
  const SupportTree empty = analyse_supports(Exemplar{});
  EXPECT_TRUE(root_of(empty).children.empty());
}

}  // namespace
}  // namespace bs::synth
