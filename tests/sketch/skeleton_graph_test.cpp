#include "sketch/skeleton_graph.hpp"

#include <string>
#include <vector>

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

TEST(SkeletonGraph, ComponentsAreCounted) {
  Skeleton2D s;
  s.points = {{0, 0}, {1, 0}, {5, 5}, {9, 9}, {10, 9}};
  s.radii = {1, 1, 1, 1, 1};
  s.segments = {{0, 1}, {3, 4}};
  EXPECT_EQ(count_components(s), 3u);
}

}  // namespace
}  // namespace bs
