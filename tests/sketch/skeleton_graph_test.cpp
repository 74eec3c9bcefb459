#include "sketch/skeleton_graph.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace bs {
namespace {

struct Picture {
  int w = 0, h = 0;
  std::vector<uint8_t> cells;
  std::vector<float> radius;
};

// '#' skeleton cells, all with the same radius.
Picture picture(const std::vector<std::string>& rows, float r) {
  Picture p;
  p.h = int(rows.size());
  p.w = int(rows[0].size());
  for (const auto& row : rows)
    for (char c : row) {
      p.cells.push_back(c == '#');
      p.radius.push_back(c == '#' ? r : 0.0f);
    }
  return p;
}

std::vector<int> degrees(const Skeleton2D& s) {
  std::vector<int> d(s.points.size(), 0);
  for (const auto& seg : s.segments) ++d[seg[0]], ++d[seg[1]];
  return d;
}

TEST(SkeletonGraph, PlusGivesOneJunctionAndFourArms) {
  const auto p = picture({"....#....",
                          "....#....",
                          "....#....",
                          "....#....",
                          "#########",
                          "....#....",
                          "....#....",
                          "....#....",
                          "....#...."},
                         0.5f);
  SkeletonGraph g = build_skeleton_graph(p.cells, p.radius, p.w, p.h);
  EXPECT_EQ(g.branches.size(), 4u);
  const auto deg = g.degrees();
  EXPECT_EQ(std::count(deg.begin(), deg.end(), 4), 1);
  EXPECT_EQ(std::count(deg.begin(), deg.end(), 1), 4);
  SkeletonGraphSettings s;
  prune_skeleton_graph(g, s);
  trim_skeleton_ends(g, s);
  const Skeleton2D out = skeleton_from_graph(g, s);
  const auto d = degrees(out);
  EXPECT_EQ(std::count(d.begin(), d.end(), 4), 1);
  EXPECT_EQ(std::count(d.begin(), d.end(), 1), 4);
  EXPECT_EQ(out.component_count, 1u);
}

TEST(SkeletonGraph, ShortSpurOnAThickBranchIsPruned) {
  // A long line of radius 4 with a 2-cell spur: the spur's discs reach 2 cells past the
  // junction's, less than prune_fraction * 4.
  const auto p = picture({"..............................",
                          "...............#..............",
                          "...............#..............",
                          ".############################.",
                          ".............................."},
                         4.0f);
  SkeletonGraph g = build_skeleton_graph(p.cells, p.radius, p.w, p.h);
  EXPECT_EQ(g.branches.size(), 3u);
  SkeletonGraphSettings s;
  prune_skeleton_graph(g, s);
  trim_skeleton_ends(g, s);
  const Skeleton2D out = skeleton_from_graph(g, s);
  const auto d = degrees(out);
  EXPECT_EQ(std::count_if(d.begin(), d.end(), [](int v) { return v >= 3; }), 0);
  EXPECT_EQ(std::count(d.begin(), d.end(), 1), 2);
  ASSERT_EQ(out.segments.size(), 1u);  // straight and constant radius: one segment
}

TEST(SkeletonGraph, LoopOfDegreeTwoCellsIsOneClosedBranch) {
  const auto p = picture({"..........",
                          "..######..",
                          ".#......#.",
                          ".#......#.",
                          "..######..",
                          ".........."},
                         1.0f);
  SkeletonGraph g = build_skeleton_graph(p.cells, p.radius, p.w, p.h);
  ASSERT_EQ(g.branches.size(), 1u);
  EXPECT_EQ(g.branches[0].a, g.branches[0].b);
  SkeletonGraphSettings s;
  prune_skeleton_graph(g, s);
  trim_skeleton_ends(g, s);
  const Skeleton2D out = skeleton_from_graph(g, s);
  EXPECT_GE(out.points.size(), 3u);
  EXPECT_EQ(out.segments.size(), out.points.size());  // a cycle
  for (int v : degrees(out)) EXPECT_EQ(v, 2);
}

TEST(SkeletonGraph, IsolatedCellIsAPoint) {
  const auto p = picture({"...", ".#.", "..."}, 0.5f);
  SkeletonGraph g = build_skeleton_graph(p.cells, p.radius, p.w, p.h);
  SkeletonGraphSettings s;
  prune_skeleton_graph(g, s);
  trim_skeleton_ends(g, s);
  const Skeleton2D out = skeleton_from_graph(g, s);
  ASSERT_EQ(out.points.size(), 1u);
  EXPECT_TRUE(out.segments.empty());
  EXPECT_FLOAT_EQ(out.radii[0], 0.5f);
  EXPECT_EQ(out.component_count, 1u);
}

// A horizontal chain of radius R from x = 2 to 41 on row 20, then a tail of `tail`
// cells in direction (dx, dy) whose radius changes by dr per cell.
SkeletonGraph chain_with_tail(int tail, int dx, int dy, float dr, float R = 12.0f) {
  const int w = 80, h = 60;
  std::vector<uint8_t> cells(std::size_t(w) * h, 0);
  std::vector<float> radius(cells.size(), 0.0f);
  for (int x = 2; x <= 41; ++x) cells[20 * w + x] = 1, radius[20 * w + x] = R;
  for (int k = 1; k <= tail; ++k) {
    const std::size_t c = std::size_t(20 + k * dy) * w + std::size_t(41 + k * dx);
    cells[c] = 1;
    radius[c] = R + dr * float(k);
  }
  return build_skeleton_graph(cells, radius, w, h);
}

TEST(SkeletonGraph, CornerTailOfASquareEndIsCut) {
  // The medial axis of a band's square end forks into its corners; with one fork lost to
  // the raster, the chain runs on into the other corner: along the bisector the discs
  // shrink by 1/sqrt(2) per cell of x and all touch the end edge. Cut at the fork.
  SkeletonGraph g = chain_with_tail(7, 1, 1, -1.0f);
  SkeletonGraphSettings s;
  prune_skeleton_graph(g, s);
  trim_skeleton_ends(g, s);
  const Skeleton2D out = skeleton_from_graph(g, s);
  ASSERT_EQ(out.segments.size(), 1u);
  for (const glm::vec2& p : out.points) EXPECT_FLOAT_EQ(p.y, 20.0f);
  float max_x = 0.0f;
  for (const glm::vec2& p : out.points) max_x = std::max(max_x, p.x);
  EXPECT_LE(max_x, 42.0f);
}

TEST(SkeletonGraph, TailsThatCarryTheBranchOnAreKept) {
  SkeletonGraphSettings s;
  struct Case {
    int tail, dx, dy;
    float dr;
    const char* what;
  } cases[] = {
      {8, 1, 0, -0.3f, "a tapering tip straight on"},
      {14, 0, 1, 0.0f, "an L whose leg is longer than prune_fraction * R"},
      {8, 1, 1, 0.0f, "a bend at 45 degrees of constant radius"},
  };
  for (const Case& c : cases) {
    SkeletonGraph g = chain_with_tail(c.tail, c.dx, c.dy, c.dr);
    prune_skeleton_graph(g, s);
    const Skeleton2D out = skeleton_from_graph(g, s);
    float far = 0.0f;
    const glm::vec2 tip(41.0f + float(c.tail * c.dx), 20.0f + float(c.tail * c.dy));
    far = 1e9f;
    for (const glm::vec2& p : out.points) far = std::min(far, glm::length(p - tip));
    EXPECT_LT(far, 1.5f) << c.what;
  }
}

TEST(SkeletonGraph, ComponentsAreCounted) {
  Skeleton2D s;
  s.points = {{0, 0}, {1, 0}, {5, 5}, {9, 9}, {10, 9}};
  s.radii = {1, 1, 1, 1, 1};
  s.segments = {{0, 1}, {3, 4}};
  EXPECT_EQ(count_components(s), 3u);
}

}  // namespace
}  // namespace bs
