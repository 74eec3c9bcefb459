#include "sketch/brush_region.hpp"

#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace bs {
namespace {

TEST(BrushRegion, NonFiniteStampsAreDropped) {
  BrushRegion region;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  EXPECT_FALSE(region.add_stamp({{nan, 0.0f}, 1.0f, false}));
  EXPECT_FALSE(region.add_stamp({{0.0f, inf}, 1.0f, false}));
  EXPECT_FALSE(region.add_stamp({{0.0f, 0.0f}, nan, false}));
  EXPECT_FALSE(region.add_stamp({{0.0f, 0.0f}, -1.0f, false}));
  EXPECT_TRUE(region.empty());
  EXPECT_TRUE(region.bounds().empty());
  EXPECT_EQ(region.dropped_count(), 4u);
  EXPECT_TRUE(region.add_stamp({{1.0f, 2.0f}, 0.5f, false}));
  EXPECT_FALSE(region.empty());
  EXPECT_FLOAT_EQ(region.bounds().lo.x, 0.5f);
  EXPECT_FLOAT_EQ(region.bounds().hi.y, 2.5f);
}

TEST(BrushRegion, EraseStampsDoNotGrowBoundsNorMakeRegionNonEmpty) {
  BrushRegion region;
  region.add_stamp({{0.0f, 0.0f}, 3.0f, true});
  EXPECT_TRUE(region.empty());
  EXPECT_TRUE(region.bounds().empty());
}

TEST(StampsFromSamples, BandHasNoGapsAndPressureScalesRadius) {
  const glm::vec2 pts[] = {{0.0f, 0.0f}, {10.0f, 0.0f}, {10.0f, 10.0f}};
  const float pres[] = {1.0f, 0.5f, 0.25f};
  const auto stamps = stamps_from_samples(pts, pres, 2.0f, 0.0f);
  ASSERT_GE(stamps.size(), 3u);
  EXPECT_FLOAT_EQ(stamps.front().radius, 2.0f);
  EXPECT_FLOAT_EQ(stamps.back().radius, 0.5f);
  for (std::size_t i = 1; i < stamps.size(); ++i) {
    const float d = glm::length(stamps[i].center - stamps[i - 1].center);
    const float r = std::min(stamps[i].radius, stamps[i - 1].radius);
    EXPECT_LE(d, BrushRegion::kMaxStepFraction * r * 1.0001f + 1e-6f) << i;
  }
}

TEST(StampsFromSamples, NanSamplesAreSkippedAndNeighboursJoined) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const glm::vec2 pts[] = {{0.0f, 0.0f}, {nan, 1.0f}, {4.0f, 0.0f}};
  const float pres[] = {1.0f, 1.0f, nan};
  // The third sample has a NaN pressure: only the first survives -> a dot.
  EXPECT_EQ(stamps_from_samples(pts, pres, 1.0f, 0.0f).size(), 1u);
  // Without pressures the first and third are joined densely.
  const auto s = stamps_from_samples(pts, {}, 1.0f, 0.0f);
  ASSERT_GT(s.size(), 2u);
  EXPECT_FLOAT_EQ(s.back().center.x, 4.0f);
  for (const auto& st : s) EXPECT_TRUE(std::isfinite(st.center.x) && std::isfinite(st.center.y));
}

TEST(StampsFromSamples, StampCountIsCapped) {
  const glm::vec2 pts[] = {{0.0f, 0.0f}, {1e6f, 0.0f}};
  const auto s = stamps_from_samples(pts, {}, 1e-3f, 0.0f);
  EXPECT_LE(s.size(), BrushRegion::kMaxStampsPerStroke + 2);
  EXPECT_FLOAT_EQ(s.back().center.x, 1e6f);
}

TEST(StampsFromSamples, InvalidBaseRadiusGivesNothing) {
  const glm::vec2 pts[] = {{0.0f, 0.0f}};
  EXPECT_TRUE(stamps_from_samples(pts, {}, 0.0f, 0.0f).empty());
  EXPECT_TRUE(stamps_from_samples(pts, {}, std::numeric_limits<float>::quiet_NaN(), 0.0f).empty());
}

}  // namespace
}  // namespace bs
