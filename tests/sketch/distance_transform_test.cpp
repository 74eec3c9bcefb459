#include "sketch/distance_transform.hpp"

#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "core/rng.hpp"

namespace bs {
namespace {

// Squared distance from each inside cell to the nearest outside cell, by exhaustion.
std::vector<int32_t> brute_force(const std::vector<uint8_t>& in, int w, int h) {
  std::vector<int32_t> out(in.size(), 0);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      if (!in[std::size_t(j) * w + i]) continue;
      int64_t best = DistanceTransform::kInfiniteSq;
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
          if (!in[std::size_t(y) * w + x])
            best = std::min<int64_t>(best, int64_t(x - i) * (x - i) + int64_t(y - j) * (y - j));
      out[std::size_t(j) * w + i] = int32_t(best);
    }
  return out;
}

TEST(DistanceTransform, MatchesBruteForceExactlyOnRandomGrids) {
  Rng rng(2024);
  for (int trial = 0; trial < 40; ++trial) {
    const int w = 1 + int(rng.below(40)), h = 1 + int(rng.below(40));
    // Mix sparse and dense outside cells so long and short distances both occur.
    const double p_outside = trial % 3 == 0 ? 0.01 : (trial % 3 == 1 ? 0.1 : 0.5);
    std::vector<uint8_t> in(std::size_t(w) * h);
    for (auto& v : in) v = rng.uniform() < p_outside ? 0 : 1;
    const DistanceTransform dt = distance_transform(in, w, h, true);
    const auto expected = brute_force(in, w, h);
    ASSERT_EQ(dt.w, w);
    ASSERT_EQ(dt.h, h);
    for (std::size_t k = 0; k < in.size(); ++k) {
      ASSERT_EQ(dt.sq[k], expected[k]) << "trial " << trial << " cell " << k;
      if (dt.sq[k] == DistanceTransform::kInfiniteSq) {
        EXPECT_EQ(dt.feature[k], -1);
        continue;
      }
      // The feature is an outside cell at exactly that distance.
      const int32_t f = dt.feature[k];
      ASSERT_GE(f, 0);
      ASSERT_EQ(in[std::size_t(f)], 0);
      const int dx = f % w - int(k % std::size_t(w)), dy = f / w - int(k / std::size_t(w));
      EXPECT_EQ(dx * dx + dy * dy, dt.sq[k]);
    }
  }
}

TEST(DistanceTransform, LargeDistancesStayExact) {
  // One outside cell in a corner of a 300 x 200 grid: distances up to 299^2 + 199^2.
  const int w = 300, h = 200;
  std::vector<uint8_t> in(std::size_t(w) * h, 1);
  in[0] = 0;
  const DistanceTransform dt = distance_transform(in, w, h, false);
  EXPECT_TRUE(dt.feature.empty());
  EXPECT_EQ(dt.sq.back(), 299 * 299 + 199 * 199);
  EXPECT_EQ(dt.sq[std::size_t(100) * w + 7], 100 * 100 + 7 * 7);
}

TEST(DistanceTransform, NoOutsideCellGivesInfinity) {
  std::vector<uint8_t> in(12, 1);
  const DistanceTransform dt = distance_transform(in, 4, 3, true);
  for (int32_t v : dt.sq) EXPECT_EQ(v, DistanceTransform::kInfiniteSq);
  for (int32_t f : dt.feature) EXPECT_EQ(f, -1);
}

TEST(DistanceTransform, DegenerateInputGivesEmptyResult) {
  std::vector<uint8_t> in(5, 1);
  EXPECT_TRUE(distance_transform(in, 0, 5, true).sq.empty());
  EXPECT_TRUE(distance_transform(in, 3, 3, true).sq.empty());  // buffer too small
}

}  // namespace
}  // namespace bs
