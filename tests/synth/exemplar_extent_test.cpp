#include "synth/exemplar_extent.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "synth_fixtures.hpp"
#include "util/field_statistics.hpp"

namespace bs::synth {
namespace {

using namespace test;
constexpr float kPiF = std::numbers::pi_v<float>;

ExemplarExtent extent_of(const Exemplar& ex) { return exemplar_extent(ex.strokes, ex.frame_min, ex.frame_max); }

TEST(ExemplarExtent, ParallelFibresArePaddedByHalfTheirSpacing) {
  // Five straight horizontal fibres 0.1 apart, 0.4 long, ends aligned: the hull is a
  // 0.4 x 0.4 square, grown by 0.05.
  Exemplar ex;
  for (int i = 0; i < 5; ++i) ex.strokes.push_back(line_stroke({0.5f, 0.3f + 0.1f * float(i)}, 0.0f, 0.4f));
  const ExemplarExtent e = extent_of(ex);
  EXPECT_NEAR(e.spacing, 0.1f, 1e-4f);
  EXPECT_NEAR(e.pad, 0.05f, 1e-4f);
  EXPECT_NEAR(e.area, 0.4f * 0.4f + 1.6f * 0.05f + kPiF * 0.05f * 0.05f, 1e-4f);
  EXPECT_FALSE(e.is_frame);
  EXPECT_TRUE(e.contains({0.5f, 0.5f}));
  EXPECT_TRUE(e.contains({0.5f, 0.74f}));   // inside the pad above the top fibre
  EXPECT_FALSE(e.contains({0.5f, 0.76f}));
  EXPECT_FALSE(e.contains({0.26f, 0.26f}));  // beyond the rounded corner
  EXPECT_TRUE(e.inside_hull({0.5f, 0.5f}, 0.1f));
  EXPECT_FALSE(e.inside_hull({0.5f, 0.65f}, 0.1f));  // within 0.1 of the hull's top edge
}

TEST(ExemplarExtent, CrossingFamiliesKeepTheSpacingInsideEachFamily) {
  // The nearest stroke that does not cross a fibre is its neighbour in its own family,
  // not one of the fibres crossing it.
  Exemplar ex;
  for (int i = 0; i < 4; ++i) {
    ex.strokes.push_back(line_stroke({0.5f, 0.38f + 0.08f * float(i)}, 0.0f, 0.4f));
    ex.strokes.push_back(line_stroke({0.38f + 0.08f * float(i), 0.5f}, 0.5f * kPiF, 0.4f));
  }
  EXPECT_NEAR(extent_of(ex).spacing, 0.08f, 1e-4f);
}

TEST(ExemplarExtent, AStrokeAloneIsPaddedByHalfItsLength) {
  Exemplar ex;
  ex.strokes.push_back(line_stroke({0.3f, 0.6f}, 0.4f, 0.5f));
  const ExemplarExtent e = extent_of(ex);
  EXPECT_NEAR(e.spacing, 0.5f, 1e-3f);
  // A stadium: the segment's rectangle 0.5 x 0.5 plus a disc of radius 0.25.
  EXPECT_NEAR(e.area, 0.5f * 0.5f + kPiF * 0.25f * 0.25f, 1e-3f);
  EXPECT_FALSE(e.inside_hull({0.3f, 0.6f}, 0.01f));  // no interior: no drawn territory
}

TEST(ExemplarExtent, ADotAloneIsItsFrame) {
  Exemplar ex;
  ex.frame_min = {-1.0f, 0.0f};
  ex.frame_max = {1.0f, 0.5f};
  ex.strokes.push_back(dot_stroke({0.2f, 0.2f}));
  const ExemplarExtent e = extent_of(ex);
  EXPECT_TRUE(e.is_frame);
  EXPECT_NEAR(e.area, 1.0f, 1e-6f);
  const ExemplarExtent none = exemplar_extent({}, ex.frame_min, ex.frame_max);
  EXPECT_TRUE(none.is_frame);
  EXPECT_GT(none.area, 0.0f);
}

TEST(ExemplarExtent, NonFinitePointsAreIgnored) {
  Exemplar ex;
  for (int i = 0; i < 3; ++i) ex.strokes.push_back(line_stroke({0.5f, 0.4f + 0.1f * float(i)}, 0.0f, 0.4f));
  const ExemplarExtent clean = extent_of(ex);
  ex.strokes[1].points.push_back({NAN, 0.5f});
  ExemplarStroke junk;
  junk.points = {{INFINITY, 1.0f}};
  ex.strokes.push_back(junk);
  const ExemplarExtent e = extent_of(ex);
  EXPECT_NEAR(e.area, clean.area, 1e-6f);
  EXPECT_NEAR(e.spacing, clean.spacing, 1e-6f);
}

// The synthesis' extent and the tests' own (tests/util/field_statistics.hpp, written
// separately from the same definition) agree on every fixture.
TEST(ExemplarExtent, AgreesWithTheTestsOwnMeasure) {
  for (const Exemplar& ex : {parallel_fibres(), crossing_families(), curved_bundle(), sparse_dots(), grouped_fibres(),
                             parallel_off_centre(), crossing_small(), curved_small(), dot_grid(), sparse_spread(),
                             single_stroke(), edge_to_edge()}) {
    std::vector<::bs::test::Polyline> lines;
    for (auto& s : ex.strokes) lines.push_back(s.points);
    const auto theirs = ::bs::test::exemplar_extent(lines, ex.frame_min, ex.frame_max);
    const ExemplarExtent ours = extent_of(ex);
    EXPECT_NEAR(ours.spacing, theirs.spacing, 1e-5f);
    EXPECT_NEAR(ours.area, theirs.area, 1e-4f * theirs.area);
  }
}

}  // namespace
}  // namespace bs::synth
