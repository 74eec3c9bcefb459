#include "sketch/region_to_skeleton.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "core/rng.hpp"

// Radius calibration (measured while writing this, not asserted on time): painted discs
// of radius 0.5..3 and bands of random direction, at 48 and 96 target cells, gave radius
// errors within +-0.17 cell (2% at the minimum of 8 cells per radius) with exact_radii;
// the raster-only path (grid_to_skeleton) is within about half a cell.

namespace bs {
namespace {

std::vector<int> degrees(const Skeleton2D& s) {
  std::vector<int> d(s.points.size(), 0);
  for (const auto& seg : s.segments) ++d[seg[0]], ++d[seg[1]];
  return d;
}
int count_degree(const Skeleton2D& s, int deg) {
  const auto d = degrees(s);
  return int(std::count(d.begin(), d.end(), deg));
}
int count_junctions(const Skeleton2D& s) {
  const auto d = degrees(s);
  return int(std::count_if(d.begin(), d.end(), [](int v) { return v >= 3; }));
}

Skeleton2D run(const BrushRegion& r, const RegionToSkeletonSettings& s = {}) {
  auto out = region_to_skeleton(r, s);
  EXPECT_TRUE(out.has_value());
  return out ? *out : Skeleton2D{};
}

// Radius of the skeleton where it crosses the line {x : dot(x - c, d) = along}, or -1.
float radius_across(const Skeleton2D& s, glm::vec2 c, glm::vec2 d, float along, glm::vec2* at = nullptr) {
  for (const auto& seg : s.segments) {
    const glm::vec2 a = s.points[seg[0]], b = s.points[seg[1]];
    const float ta = glm::dot(a - c, d), tb = glm::dot(b - c, d);
    if ((along - ta) * (along - tb) > 0.0f || ta == tb) continue;
    const float u = (along - ta) / (tb - ta);
    if (at) *at = a + (b - a) * u;
    return s.radii[seg[0]] + (s.radii[seg[1]] - s.radii[seg[0]]) * u;
  }
  return -1.0f;
}

TEST(RegionToSkeleton, DiscIsOnePointWithItsRadius) {
  Rng rng(11);
  for (int t = 0; t < 6; ++t) {
    const float R = float(rng.uniform(0.01, 50.0));
    const glm::vec2 c(float(rng.uniform(-100, 100)), float(rng.uniform(-100, 100)));
    BrushRegion r;
    r.add_stamp({c, R, false});
    const Skeleton2D s = run(r);
    ASSERT_EQ(s.points.size(), 1u) << "R " << R;
    EXPECT_TRUE(s.segments.empty());
    EXPECT_NEAR(s.radii[0], R, 0.03f * R);
    EXPECT_LT(glm::length(s.points[0] - c), 0.03f * R);
    EXPECT_EQ(s.component_count, 1u);
  }
}

TEST(RegionToSkeleton, BandIsOneStraightBranchWithItsRadius) {
  for (float angle : {0.0f, 0.3f, 0.785398f, 1.2f, 1.5707963f}) {
    const float r = 0.05f;
    const glm::vec2 d(std::cos(angle), std::sin(angle)), c(0.4f, 0.6f);
    const glm::vec2 pts[] = {c - d * (10.0f * r), c + d * (10.0f * r)};
    BrushRegion region;
    region.add_stroke(pts, {}, r, 0.0f);
    const Skeleton2D s = run(region);
    EXPECT_EQ(count_junctions(s), 0) << angle;
    EXPECT_EQ(count_degree(s, 1), 2) << angle;
    EXPECT_EQ(s.component_count, 1u);
    const glm::vec2 n(-d.y, d.x);
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      // Nearly straight, and ends at the cap centres (end + radius = the painted tip).
      EXPECT_LT(std::abs(glm::dot(s.points[i] - c, n)), 0.05f * r) << angle;
      EXPECT_LT(std::abs(glm::dot(s.points[i] - c, d)), 10.0f * r + 0.05f * r);
    }
    for (int e = 0; e < 2; ++e) {
      float best = 1e9f;
      for (std::size_t i = 0; i < s.points.size(); ++i)
        best = std::min(best, glm::length(s.points[i] - pts[e]) + std::abs(s.radii[i] - r));
      EXPECT_LT(best, 0.1f * r) << "end " << e << " angle " << angle;
    }
    for (float along = -8.0f * r; along <= 8.0f * r; along += r) {
      const float rr = radius_across(s, c, d, along);
      ASSERT_GT(rr, 0.0f) << along;
      EXPECT_NEAR(rr, r, 0.03f * r) << "angle " << angle << " along " << along;
    }
  }
}

TEST(RegionToSkeleton, YHasThreeBranchesMeetingAtOneJunction) {
  const float r = 0.04f;
  const glm::vec2 c(0.5f, 0.5f);
  BrushRegion region;
  std::vector<glm::vec2> tips;
  for (int k = 0; k < 3; ++k) {
    const float a = 1.5707963f + float(k) * 2.0943951f;
    tips.push_back(c + glm::vec2(std::cos(a), std::sin(a)) * (8.0f * r));
    const glm::vec2 pts[] = {c, tips.back()};
    region.add_stroke(pts, {}, r, 0.0f);
  }
  const Skeleton2D s = run(region);
  ASSERT_EQ(count_junctions(s), 1);
  EXPECT_EQ(count_degree(s, 3), 1);
  EXPECT_EQ(count_degree(s, 1), 3);
  EXPECT_EQ(s.component_count, 1u);
  const auto d = degrees(s);
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    if (d[i] == 3) {
      EXPECT_LT(glm::length(s.points[i] - c), r);
    }
    if (d[i] == 1) {
      float best = 1e9f;
      for (const auto& t : tips) best = std::min(best, glm::length(s.points[i] - t));
      EXPECT_LT(best, 0.1f * r);
      EXPECT_NEAR(s.radii[i], r, 0.03f * r);
    }
  }
}

TEST(RegionToSkeleton, RaggedBandHasNoSpurs) {
  for (uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
    Rng rng(seed);
    const float r = 0.1f;
    BrushRegion region;
    for (int i = 0; i <= 160; ++i) {
      const glm::vec2 jitter(float(rng.uniform(-1, 1)), float(rng.uniform(-1, 1)));
      region.add_stamp({glm::vec2(float(i) * 0.0125f, 0.0f) + jitter * (0.12f * r),
                        r * float(rng.uniform(0.88, 1.12)), false});
    }
    const Skeleton2D s = run(region);
    EXPECT_EQ(count_junctions(s), 0) << "seed " << seed;
    EXPECT_EQ(count_degree(s, 1), 2) << "seed " << seed;
    EXPECT_EQ(s.component_count, 1u);
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      EXPECT_LT(std::abs(s.points[i].y), 0.3f * r);
      EXPECT_GT(s.radii[i], 0.75f * r);
      EXPECT_LT(s.radii[i], 1.3f * r);
    }
  }
}

TEST(RegionToSkeleton, RaggedBandSpursRespectThePruneRule) {
  // Heavier jitter may leave real bumps; whatever branch survives must reach farther
  // than prune_fraction * R beyond its junction's disc.
  RegionToSkeletonSettings settings;
  for (uint64_t seed : {7u, 8u, 9u}) {
    Rng rng(seed);
    const float r = 0.1f;
    BrushRegion region;
    for (int i = 0; i <= 160; ++i) {
      const glm::vec2 jitter(float(rng.uniform(-1, 1)), float(rng.uniform(-1, 1)));
      region.add_stamp({glm::vec2(float(i) * 0.0125f, 0.0f) + jitter * (0.3f * r),
                        r * float(rng.uniform(0.7, 1.3)), false});
    }
    const Skeleton2D s = run(region, settings);
    const auto d = degrees(s);
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      if (d[i] != 1) continue;
      // Walk to the junction (if any).
      std::size_t prev = i, cur = i;
      float reach = 0.0f;
      for (int guard = 0; guard < 10000; ++guard) {
        std::size_t next = cur;
        for (const auto& seg : s.segments) {
          if (seg[0] == cur && seg[1] != prev) next = seg[1];
          else if (seg[1] == cur && seg[0] != prev) next = seg[0];
          if (next != cur) break;
        }
        if (next == cur) break;
        prev = cur;
        cur = next;
        if (d[cur] != 2) break;
      }
      if (d[cur] < 3) continue;
      reach = glm::length(s.points[i] - s.points[cur]) + s.radii[i] - s.radii[cur];
      EXPECT_GT(reach, 0.5f * settings.graph.prune_fraction * s.radii[cur]) << "seed " << seed;
    }
  }
}

TEST(RegionToSkeleton, AnnulusIsOneLoop) {
  BrushRegion region;
  region.add_stamp({{0.0f, 0.0f}, 1.0f, false});
  region.add_stamp({{0.0f, 0.0f}, 0.5f, true});
  const Skeleton2D s = run(region);
  ASSERT_GE(s.points.size(), 3u);
  EXPECT_EQ(s.segments.size(), s.points.size());
  for (int v : degrees(s)) EXPECT_EQ(v, 2);
  EXPECT_EQ(s.component_count, 1u);
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    EXPECT_NEAR(glm::length(s.points[i]), 0.75f, 0.03f * 0.75f);
    EXPECT_NEAR(s.radii[i], 0.25f, 0.03f * 0.25f);
  }
}

TEST(RegionToSkeleton, TouchingDiscsAreOneComponent) {
  const float R = 1.0f;
  BrushRegion region;
  region.add_stamp({{0.0f, 0.0f}, R, false});
  region.add_stamp({{1.98f * R, 0.0f}, R, false});
  const Skeleton2D s = run(region);
  EXPECT_EQ(s.component_count, 1u);
  EXPECT_EQ(count_junctions(s), 0);
  EXPECT_EQ(count_degree(s, 1), 2);
  // The ends are the disc centres with their radius; the neck is thin.
  for (std::size_t i = 0; i < s.points.size(); ++i)
    if (degrees(s)[i] == 1) {
      const float e = std::min(glm::length(s.points[i]), glm::length(s.points[i] - glm::vec2(1.98f * R, 0.0f)));
      EXPECT_LT(e, 0.05f * R);
      EXPECT_NEAR(s.radii[i], R, 0.03f * R);
    }
  const float neck = radius_across(s, {0.99f * R, 0.0f}, {1.0f, 0.0f}, 0.0f);
  EXPECT_NEAR(neck, std::sqrt(R * R - 0.99f * 0.99f * R * R), 0.05f * R);
}

TEST(RegionToSkeleton, DotIsAPointPrimitive) {
  BrushRegion region;
  const glm::vec2 tap[] = {{0.25f, 0.75f}};
  const float pressure[] = {0.5f};
  region.add_stroke(tap, pressure, 0.02f, 0.0f);
  const Skeleton2D s = run(region);
  ASSERT_EQ(s.points.size(), 1u);
  EXPECT_TRUE(s.segments.empty());
  EXPECT_NEAR(s.radii[0], 0.01f, 0.03f * 0.01f);
  EXPECT_LT(glm::length(s.points[0] - tap[0]), 0.001f);
}

TEST(RegionToSkeleton, SingleCellGridIsAPoint) {
  RegionGrid g;
  g.w = g.h = 5;
  g.cell = 2.0f;
  g.origin = {10.0f, 20.0f};
  g.inside.assign(25, 0);
  g.inside[12] = 1;
  const auto s = grid_to_skeleton(g, {});
  ASSERT_TRUE(s.has_value());
  ASSERT_EQ(s->points.size(), 1u);
  EXPECT_FLOAT_EQ(s->points[0].x, 15.0f);
  EXPECT_FLOAT_EQ(s->points[0].y, 25.0f);
  // Between the cell's inscribed disc and its outside neighbours' centres.
  EXPECT_GE(s->radii[0], 0.5f * g.cell);
  EXPECT_LE(s->radii[0], 1.0f * g.cell);
}

TEST(RegionToSkeleton, OneCellSliverIsOneBranch) {
  // A thin stroke on a coarse grid (min_cell) rasterises one cell wide.
  BrushRegion region;
  const glm::vec2 pts[] = {{0.0f, 0.0f}, {30.0f, 12.0f}};
  region.add_stroke(pts, {}, 0.45f, 0.0f);
  RegionToSkeletonSettings settings;
  settings.raster.min_cell = 1.0f;
  const RegionGrid g = rasterize_region(region, settings.raster);
  ASSERT_GT(g.inside_count(), 20u);
  for (bool exact : {true, false}) {
    settings.exact_radii = exact;
    const Skeleton2D s = run(region, settings);
    EXPECT_EQ(s.component_count, 1u);
    EXPECT_EQ(count_junctions(s), 0);
    EXPECT_EQ(count_degree(s, 1), 2);
    float len = 0.0f;
    for (const auto& seg : s.segments) len += glm::length(s.points[seg[0]] - s.points[seg[1]]);
    EXPECT_GT(len, 0.8f * glm::length(pts[1] - pts[0]));
    for (float rr : s.radii) {
      EXPECT_GT(rr, 0.0f);
      EXPECT_LT(rr, 1.0f);
    }
  }
}

TEST(RegionToSkeleton, RegionPartlyOffScreenIsClipped) {
  const float r = 0.1f;
  const glm::vec2 pts[] = {{0.6f, 0.5f}, {1.3f, 0.5f}};
  BrushRegion region;
  region.add_stroke(pts, {}, r, 0.0f);
  RegionToSkeletonSettings settings;
  settings.raster.clip = {{0.0f, 0.0f}, {1.0f, 1.0f}};
  const Skeleton2D s = run(region, settings);
  EXPECT_EQ(s.component_count, 1u);
  EXPECT_EQ(count_junctions(s), 0);  // the cut end's corner branches are pruned
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    EXPECT_LE(s.points[i].x + s.radii[i], 1.0f + 0.05f * r);
    EXPECT_GE(s.points[i].x - s.radii[i], 0.5f - 0.05f * r);
  }
  // Without a clip rectangle the whole stroke counts.
  const Skeleton2D full = run(region);
  float max_x = 0.0f;
  for (const auto& p : full.points) max_x = std::max(max_x, p.x);
  EXPECT_NEAR(max_x, 1.3f, 0.05f * r);
  // Entirely off screen: nothing.
  settings.raster.clip = {{5.0f, 5.0f}, {6.0f, 6.0f}};
  EXPECT_TRUE(run(region, settings).empty());
}

TEST(RegionToSkeleton, NanStampsAreDropped) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  BrushRegion clean, dirty;
  const glm::vec2 pts[] = {{0.0f, 0.0f}, {1.0f, 0.5f}};
  const glm::vec2 bad[] = {{0.0f, 0.0f}, {nan, 0.2f}, {1.0f, 0.5f}};
  clean.add_stroke(pts, {}, 0.1f, 0.0f);
  dirty.add_stamp({{nan, nan}, 0.1f, false});
  dirty.add_stroke(bad, {}, 0.1f, 0.0f);
  dirty.add_stamp({{0.5f, 0.5f}, std::numeric_limits<float>::infinity(), false});
  EXPECT_EQ(dirty.dropped_count(), 2u);
  const Skeleton2D a = run(clean), b = run(dirty);
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    EXPECT_EQ(a.points[i], b.points[i]);
    EXPECT_EQ(a.radii[i], b.radii[i]);
  }
  EXPECT_EQ(a.segments, b.segments);
}

TEST(RegionToSkeleton, EmptyAndErasedRegionsGiveEmptySkeleton) {
  BrushRegion empty;
  auto s = region_to_skeleton(empty, {});
  ASSERT_TRUE(s.has_value());
  EXPECT_TRUE(s->empty());
  EXPECT_EQ(s->component_count, 0u);
  BrushRegion erased;
  erased.add_stamp({{0.0f, 0.0f}, 1.0f, false});
  erased.add_stamp({{0.0f, 0.0f}, 1.5f, true});
  s = region_to_skeleton(erased, {});
  ASSERT_TRUE(s.has_value());
  EXPECT_TRUE(s->empty());
}

TEST(RegionToSkeleton, CancellationGivesNullopt) {
  BrushRegion region;
  region.add_stamp({{0.0f, 0.0f}, 1.0f, false});
  RegionToSkeletonSettings settings;
  settings.control = JobControl::make();
  settings.control.cancel();
  EXPECT_FALSE(region_to_skeleton(region, settings).has_value());
  // Cancelled while running: the first progress report raises the flag.
  settings.control = JobControl::make();
  auto flag = settings.control.cancel_flag;
  int reports = 0;
  settings.control.progress = [flag, &reports](float) {
    ++reports;
    flag->store(true);
  };
  EXPECT_FALSE(region_to_skeleton(region, settings).has_value());
  EXPECT_GE(reports, 1);
}

TEST(RegionToSkeleton, IsDeterministic) {
  Rng rng(5);
  BrushRegion region;
  for (int i = 0; i < 200; ++i)
    region.add_stamp({{float(rng.uniform(0, 1)), float(rng.uniform(0, 1))}, float(rng.uniform(0.02, 0.1)),
                      rng.uniform() < 0.2});
  const Skeleton2D a = run(region), b = run(region);
  EXPECT_EQ(a.points, b.points);
  EXPECT_EQ(a.radii, b.radii);
  EXPECT_EQ(a.segments, b.segments);
  EXPECT_GE(a.component_count, 1u);
  EXPECT_EQ(a.component_count, count_components(a));
  for (float r : a.radii) EXPECT_GT(r, 0.0f);
}

}  // namespace
}  // namespace bs

namespace bs {
namespace {

TEST(RegionToSkeleton, ExtremeStampsDoNotBreakIt) {
  BrushRegion region;
  region.add_stamp({{0.0f, 0.0f}, 1.0f, false});
  region.add_stamp({{1e30f, -1e30f}, 1e30f, true});   // a huge erase far away
  region.add_stamp({{3e38f, 3e38f}, 1.0f, true});     // beyond any grid
  region.add_stamp({{0.5f, 0.0f}, 1e-30f, false});    // far below a cell
  const Skeleton2D s = run(region);
  ASSERT_EQ(s.points.size(), 1u);
  EXPECT_NEAR(s.radii[0], 1.0f, 0.03f);
  // A huge paint stamp: the grid stays bounded and the answer is still its disc.
  BrushRegion big;
  big.add_stamp({{0.0f, 0.0f}, 1e30f, false});
  const Skeleton2D b = run(big);
  ASSERT_EQ(b.points.size(), 1u);
  EXPECT_NEAR(b.radii[0], 1e30f, 0.03e30f);
}

}  // namespace
}  // namespace bs

namespace bs {
namespace {

TEST(RegionToSkeleton, ReentrantCallFromProgressDoesNotDisturbTheOuterOne) {
  BrushRegion outer;
  const glm::vec2 pts[] = {{0.0f, 0.0f}, {1.0f, 0.3f}};
  outer.add_stroke(pts, {}, 0.1f, 0.0f);
  BrushRegion inner;
  inner.add_stamp({{5.0f, 5.0f}, 2.0f, false});
  const Skeleton2D expected = run(outer);
  RegionToSkeletonSettings settings;
  std::size_t inner_points = 0;
  settings.control.progress = [&](float) {
    const auto s = region_to_skeleton(inner, {});
    inner_points = s ? s->points.size() : 0;
  };
  const Skeleton2D got = run(outer, settings);
  EXPECT_EQ(inner_points, 1u);
  EXPECT_EQ(got.points, expected.points);
  EXPECT_EQ(got.radii, expected.radii);
  EXPECT_EQ(got.segments, expected.segments);
}

}  // namespace
}  // namespace bs

namespace bs {
namespace {

// A rectangle (centre c, unit direction d, length L, width W) filled the way a person
// fills a band: one zigzag stroke of brush radius b, rows at most 1.4 b apart.
BrushRegion zigzag_rectangle(glm::vec2 c, glm::vec2 d, float L, float W, float b) {
  const glm::vec2 n(-d.y, d.x);
  const int rows = std::max(2, int(std::ceil((W - 2.0f * b) / (1.4f * b))) + 1);
  std::vector<glm::vec2> pts;
  for (int k = 0; k < rows; ++k) {
    const float off = -0.5f * W + b + (W - 2.0f * b) * float(k) / float(rows - 1);
    glm::vec2 a = c + n * off - d * (0.5f * L - b), e = c + n * off + d * (0.5f * L - b);
    if (k % 2) std::swap(a, e);
    pts.push_back(a);
    pts.push_back(e);
  }
  BrushRegion region;
  region.add_stroke(pts, {}, b, 0.0f);
  return region;
}

TEST(RegionToSkeleton, BandFilledBackAndForthIsOneStraightBranchToItsCapCentres) {
  // The medial axis of a square end forks into the corners; whatever fork the thinning
  // keeps, the skeleton must stay on the band's axis and end where the disc of the band's
  // half-width touches the end (so a round cap reaches it).
  Rng rng(31);
  for (int t = 0; t < 10; ++t) {
    const float W = 1.0f, h = 0.5f * W;
    const float L = W * float(rng.uniform(2.0, 10.0));
    const float a = float(rng.uniform(0.0, 3.14159));
    const glm::vec2 d(std::cos(a), std::sin(a)), c(float(rng.uniform(-5, 5)), float(rng.uniform(-5, 5)));
    const Skeleton2D s = run(zigzag_rectangle(c, d, L, W, 0.22f * W));
    EXPECT_EQ(count_junctions(s), 0) << "L " << L << " angle " << a;
    ASSERT_EQ(count_degree(s, 1), 2) << "L " << L << " angle " << a;
    const glm::vec2 n(-d.y, d.x);
    const auto deg = degrees(s);
    for (std::size_t i = 0; i < s.points.size(); ++i)
      EXPECT_LT(std::abs(glm::dot(s.points[i] - c, n)), 0.05f * h) << "L " << L << " angle " << a;
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      if (deg[i] != 1) continue;
      EXPECT_NEAR(std::abs(glm::dot(s.points[i] - c, d)), 0.5f * L - h, 0.07f * h) << "L " << L << " angle " << a;
      EXPECT_NEAR(s.radii[i], h, 0.03f * h);
    }
  }
}

TEST(RegionToSkeleton, GapsBetweenStrokesAreFilledAndHolesKeptWithTheirSkeleton) {
  const float R = 1.0f;
  for (float hole : {0.04f, 0.07f, 0.3f, 0.45f}) {
    // A disc of radius R with a hole of radius `hole` at its centre.
    BrushRegion region;
    region.add_stamp({{0.0f, 0.0f}, R, false});
    region.add_stamp({{0.0f, 0.0f}, hole, true});
    const Skeleton2D s = run(region);
    // The band around the hole has half-width (R - hole) / 2.
    const float band = 0.5f * (R - hole);
    if (hole < RegionToSkeletonSettings{}.min_hole_fraction * band) {
      EXPECT_TRUE(s.holes.empty()) << hole;
      EXPECT_EQ(s.points.size(), 1u) << hole;  // filled: a disc again
    } else {
      ASSERT_EQ(s.holes.size(), 1u) << hole;
      const Skeleton2D& h = s.holes[0];
      ASSERT_EQ(h.points.size(), 1u) << hole;
      EXPECT_LT(glm::length(h.points[0]), 0.1f * hole);
      EXPECT_NEAR(h.radii[0], hole, 0.1f * hole);
      EXPECT_EQ(s.segments.size(), s.points.size()) << hole;  // a loop around it
    }
  }
  // Two holes, one a gap and one meant; and an elongated window's skeleton is a segment.
  BrushRegion plate;
  const glm::vec2 row[] = {{0.0f, 0.0f}, {6.0f, 0.0f}};
  plate.add_stroke(row, {}, 1.5f, 0.0f);
  plate.add_stamp({{1.5f, 0.0f}, 0.08f, true});
  const glm::vec2 slot[] = {{3.5f, 0.0f}, {5.0f, 0.0f}};
  plate.add_stroke(slot, {}, 0.5f, 0.0f, true);
  const Skeleton2D p = run(plate);
  ASSERT_EQ(p.holes.size(), 1u);
  const Skeleton2D& w = p.holes[0];
  ASSERT_EQ(w.segments.size(), 1u);
  for (std::size_t i = 0; i < w.points.size(); ++i) {
    EXPECT_NEAR(w.points[i].y, 0.0f, 0.05f);
    EXPECT_NEAR(w.radii[i], 0.5f, 0.06f);
  }
}

}  // namespace
}  // namespace bs
