#include "sketch/medial_axis.hpp"

#include <vector>

#include <gtest/gtest.h>

#include "core/rng.hpp"

namespace bs {
namespace {

// Components of cells equal to `value` (8- or 4-connected), cells outside the grid
// counting as background. Returns {count, touches_border per component}.
int count_components(const std::vector<uint8_t>& g, int w, int h, uint8_t value, bool eight,
                     bool skip_border_touching) {
  std::vector<int> label(g.size(), -1);
  int count = 0;
  for (int s = 0; s < int(g.size()); ++s) {
    if (g[s] != value || label[s] >= 0) continue;
    bool border = false;
    std::vector<int> stack{s};
    label[s] = 0;
    while (!stack.empty()) {
      const int k = stack.back();
      stack.pop_back();
      const int i = k % w, j = k / w;
      if (i == 0 || j == 0 || i == w - 1 || j == h - 1) border = true;
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          if ((di == 0 && dj == 0) || (!eight && di && dj)) continue;
          const int ni = i + di, nj = j + dj;
          if (ni < 0 || nj < 0 || ni >= w || nj >= h) continue;
          const int n = nj * w + ni;
          if (g[n] != value || label[n] >= 0) continue;
          label[n] = 0;
          stack.push_back(n);
        }
    }
    if (!(skip_border_touching && border)) ++count;
  }
  return count;
}

std::vector<uint8_t> skeleton_of(const std::vector<uint8_t>& in, int w, int h) {
  const DistanceTransform dt = distance_transform(in, w, h, true);
  auto s = medial_axis(in, w, h, dt, MedialAxisSettings{});
  EXPECT_TRUE(s.has_value());
  return s ? *s : std::vector<uint8_t>{};
}

TEST(SimplePoint, Table) {
  EXPECT_FALSE(is_simple_point(0x00));  // isolated: removing it deletes a component
  EXPECT_FALSE(is_simple_point(0xff));  // interior: removing it makes a hole
  EXPECT_TRUE(is_simple_point(0x01));   // end of a line
  EXPECT_FALSE(is_simple_point(0x11));  // middle of a horizontal line (E and W)
  EXPECT_TRUE(is_simple_point(0x07));   // E, NE, N: a corner of a blob
  EXPECT_FALSE(is_simple_point(0x22));  // two diagonal neighbours not adjacent to each other
}

TEST(MedialAxis, PreservesComponentsAndHolesOfRandomBlobs) {
  Rng rng(99);
  for (int trial = 0; trial < 30; ++trial) {
    const int w = 48, h = 40;
    std::vector<uint8_t> in(std::size_t(w) * h, 0);
    // A union of random discs minus a few random discs: components and holes of all kinds.
    for (int d = 0; d < 8; ++d) {
      const double cx = rng.uniform(4, w - 4), cy = rng.uniform(4, h - 4), r = rng.uniform(1.5, 9);
      const bool erase = d >= 5;
      for (int j = 1; j < h - 1; ++j)
        for (int i = 1; i < w - 1; ++i)
          if ((i - cx) * (i - cx) + (j - cy) * (j - cy) <= r * r) in[std::size_t(j) * w + i] = erase ? 0 : 1;
    }
    const auto s = skeleton_of(in, w, h);
    ASSERT_EQ(s.size(), in.size());
    for (std::size_t k = 0; k < s.size(); ++k) {
      if (s[k]) {
        ASSERT_TRUE(in[k]) << "skeleton outside the region";
      }
    }
    EXPECT_EQ(count_components(s, w, h, 1, true, false), count_components(in, w, h, 1, true, false))
        << "trial " << trial;
    EXPECT_EQ(count_components(s, w, h, 0, false, true), count_components(in, w, h, 0, false, true))
        << "holes, trial " << trial;
  }
}

TEST(MedialAxis, SkeletonIsThin) {
  // No 2x2 block of skeleton cells in a thick band: the result is 1 cell wide.
  const int w = 80, h = 30;
  std::vector<uint8_t> in(std::size_t(w) * h, 0);
  for (int j = 5; j < 25; ++j)
    for (int i = 5; i < 75; ++i) in[std::size_t(j) * w + i] = 1;
  const auto s = skeleton_of(in, w, h);
  int count = 0;
  for (int j = 0; j + 1 < h; ++j)
    for (int i = 0; i + 1 < w; ++i) {
      const std::size_t k = std::size_t(j) * w + i;
      EXPECT_FALSE(s[k] && s[k + 1] && s[k + w] && s[k + w + 1]) << i << "," << j;
      count += s[k];
    }
  EXPECT_GT(count, 40);  // the band's axis, not a point
}

TEST(MedialAxis, OneCellLineIsKept) {
  const int w = 40, h = 9;
  std::vector<uint8_t> in(std::size_t(w) * h, 0);
  for (int i = 3; i < 37; ++i) in[std::size_t(4) * w + i] = 1;
  const auto s = skeleton_of(in, w, h);
  EXPECT_EQ(s, in);
}

TEST(MedialAxis, CancelledGivesNullopt) {
  const int w = 10, h = 10;
  std::vector<uint8_t> in(std::size_t(w) * h, 0);
  in[55] = 1;
  const DistanceTransform dt = distance_transform(in, w, h, true);
  MedialAxisSettings settings;
  settings.control = JobControl::make();
  settings.control.cancel();
  EXPECT_FALSE(medial_axis(in, w, h, dt, settings).has_value());
}

}  // namespace
}  // namespace bs
