#include "synth/depth_lift.hpp"

#include <gtest/gtest.h>

#include <map>

#include "synth/vector_texture_synthesis.hpp"
#include "synth_fixtures.hpp"

namespace bs::synth {
namespace {

using namespace test;

std::vector<SynthStroke> field() {
  VectorTextureSettings st;
  st.seed = 4;
  return synthesize_vector_texture(crossing_families(), st)->strokes;
}

TEST(DepthLift, DepthAndSlopeBoundsHold) {
  const auto strokes = field();
  DepthLiftSettings ls;
  ls.depth = 2.0f;
  ls.seed = 8;
  const auto lifted = lift_to_3d(strokes, ls);
  ASSERT_TRUE(lifted.has_value());
  ASSERT_EQ(lifted->size(), strokes.size());
  const float t = std::tan(kPi / 4);
  std::map<int, std::pair<float, float>> slope_of;  // cluster -> (slope, mid depth)
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    const auto& s = strokes[i];
    const auto& o = (*lifted)[i];
    ASSERT_EQ(o.points.size(), s.points.size());
    const float half = 0.5f * s.support_length;
    for (std::size_t k = 0; k < o.points.size(); ++k) {
      EXPECT_FLOAT_EQ(o.points[k].x, s.points[k].x);
      EXPECT_FLOAT_EQ(o.points[k].y, s.points[k].y);
      EXPECT_GE(o.points[k].z, -half * t - 1e-4f);
      EXPECT_LE(o.points[k].z, ls.depth + half * t + 1e-4f);
    }
    const ClusterDepth cd = cluster_depth(s.cluster, ls);
    EXPECT_GE(cd.mid_depth, 0.0f);
    EXPECT_LE(cd.mid_depth, ls.depth);
    EXPECT_LE(std::abs(cd.slope), kPi / 4 + 1e-6f);
    // The stroke is a planar oblique billboard: depth linear in the projection on its
    // support direction, with slope tan(delta), centred at d_e.
    for (std::size_t k = 0; k < o.points.size(); ++k) {
      const float a = glm::dot(s.points[k] - s.support_center, s.direction);
      EXPECT_NEAR(o.points[k].z, cd.mid_depth + a * std::tan(cd.slope), 1e-3f);
    }
    // one d_e and one delta per cluster
    auto [it, fresh] = slope_of.insert({s.cluster, {cd.slope, cd.mid_depth}});
    if (!fresh) {
      EXPECT_EQ(it->second.first, cd.slope);
      EXPECT_EQ(it->second.second, cd.mid_depth);
    }
  }
  // Different clusters really get different depths (not one layer).
  float lo = 1e9f, hi = -1e9f;
  for (auto& [c, v] : slope_of) {
    lo = std::min(lo, v.second);
    hi = std::max(hi, v.second);
  }
  EXPECT_GT(hi - lo, 0.5f * ls.depth);
}

TEST(DepthLift, EndDepthsAreMidPlusMinusHalfLgTanDelta) {
  SynthStroke s;
  s.points = {{-1.0f, 0.0f}, {0.0f, 0.0f}, {1.0f, 0.0f}};
  s.support_length = 2.0f;
  s.support_center = {0.0f, 0.0f};
  s.direction = {1.0f, 0.0f};
  s.cluster = 3;
  DepthLiftSettings ls;
  ls.depth = 5.0f;
  const auto o = lift_to_3d({s}, ls);
  const ClusterDepth cd = cluster_depth(3, ls);
  EXPECT_NEAR((*o)[0].points[0].z, cd.mid_depth - std::tan(cd.slope), 1e-5f);
  EXPECT_NEAR((*o)[0].points[2].z, cd.mid_depth + std::tan(cd.slope), 1e-5f);
  EXPECT_NEAR((*o)[0].points[1].z, cd.mid_depth, 1e-5f);
}

TEST(DepthLift, SlopesSpreadOverTheRange) {
  DepthLiftSettings ls;
  float lo = 1, hi = -1;
  for (int c = 0; c < 200; ++c) {
    const float d = cluster_depth(c, ls).slope;
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  EXPECT_LT(lo, -0.6f);
  EXPECT_GT(hi, 0.6f);
}

TEST(ToroidalDepth, WrapsIntoZeroH) {
  EXPECT_NEAR(toroidal_depth(2.5f, 1.0f), 0.5f, 1e-6f);
  EXPECT_NEAR(toroidal_depth(-0.25f, 1.0f), 0.75f, 1e-6f);
  EXPECT_GE(toroidal_depth(-1e-9f, 1.0f), 0.0f);
  EXPECT_LT(toroidal_depth(-1e-9f, 1.0f), 1.0f);
}

TEST(ToroidalDepth, VisibleLayersFillTheWindowInFrontOfTheCamera) {
  const float h = 2.0f;
  const int L = 4;
  for (float cam : {-3.7f, 0.0f, 1.3f, 10.1f}) {
    const auto d = visible_layer_depths(0.7f, cam, h, L);
    ASSERT_EQ(d.size(), 4u);
    for (std::size_t i = 0; i < d.size(); ++i) {
      EXPECT_GE(d[i], cam);
      EXPECT_LT(d[i], cam + L * h);
      EXPECT_NEAR(toroidal_depth(d[i], h), 0.7f, 1e-4f);
      if (i) {
        EXPECT_NEAR(d[i] - d[i - 1], h, 1e-4f);
      }
    }
  }
}

TEST(ToroidalDepth, ContinuousInCameraDepthExceptTheBehindCameraJump) {
  // A copy at z: as the camera flies forward through it, its wrapped depth stays put
  // until the camera passes it, then it jumps by exactly L h to the deepest layer.
  const float h = 1.5f, z = 2.2f;
  const int L = 3;
  float prev = wrapped_layer_depth(z, 0.0f, h, L);
  int jumps = 0;
  for (int i = 1; i <= 2000; ++i) {
    const float cam = 0.005f * float(i);
    const float w = wrapped_layer_depth(z, cam, h, L);
    EXPECT_GE(w, cam);
    EXPECT_LT(w, cam + L * h + 1e-4f);
    const float d = w - prev;
    if (std::abs(d) > 1e-4f) {
      ++jumps;
      EXPECT_NEAR(d, L * h, 1e-3f);
      EXPECT_NEAR(prev, cam, 0.006f);  // it was just at the camera
    }
    prev = w;
  }
  EXPECT_EQ(jumps, 2);  // the camera passes the copy at 2.2 and again at 2.2 + L h = 6.7
}

TEST(ToroidalDepth, AStrokeCrossingTheWrapStaysInOnePiece) {
  // A stroke whose depths straddle h (it would wrap if points were wrapped one by one).
  const float h = 1.0f;
  const int L = 3;
  std::vector<float> zs;
  for (int i = 0; i <= 10; ++i) zs.push_back(0.8f + 0.04f * float(i));  // 0.8 .. 1.2
  const float centre = 1.0f;
  for (float cam : {-0.5f, 0.3f, 0.95f, 1.1f, 2.7f}) {
    for (int l = 0; l < L; ++l) {
      const float shift = stroke_layer_shift(centre, l, cam, h, L);
      for (std::size_t i = 1; i < zs.size(); ++i) EXPECT_NEAR((zs[i] + shift) - (zs[i - 1] + shift), 0.04f, 1e-4f);
      const float c = centre + shift;
      EXPECT_GE(c, cam);
      EXPECT_LT(c, cam + L * h + 1e-4f);
    }
    // The L copies are distinct layers.
    std::vector<float> cs;
    for (int l = 0; l < L; ++l) cs.push_back(centre + stroke_layer_shift(centre, l, cam, h, L));
    std::sort(cs.begin(), cs.end());
    for (int l = 1; l < L; ++l) EXPECT_NEAR(cs[std::size_t(l)] - cs[std::size_t(l - 1)], h, 1e-4f);
  }
}

TEST(ToroidalDepth, XYWrapKeepsPointsInTheCameraWindow) {
  const glm::vec2 lo{-2, -2}, hi{2, 2};
  const glm::vec2 cam{5.0f, -1.0f};
  const glm::vec2 w = wrap_xy({-1.5f, 1.5f}, cam, lo, hi);
  EXPECT_NEAR(w.x, 6.5f, 1e-5f);   // window [3, 7): -1.5 + 2 periods
  EXPECT_NEAR(w.y, -2.5f, 1e-5f);  // window [-3, 1): 1.5 - 1 period
  EXPECT_GE(w.x, cam.x - 2.0f);
  EXPECT_LT(w.x, cam.x + 2.0f);
}

TEST(DepthLift, BadInputAndCancel) {
  DepthLiftSettings ls;
  ls.depth = NAN;
  SynthStroke s;
  s.points = {{0, 0}, {1, 0}};
  s.direction = {0, 0};
  s.support_length = NAN;
  const auto o = lift_to_3d({s}, ls);
  ASSERT_TRUE(o.has_value());
  for (auto& p : (*o)[0].points) EXPECT_TRUE(std::isfinite(p.z));
  EXPECT_FLOAT_EQ(wrapped_layer_depth(1.0f, 0.0f, 0.0f, 3), 1.0f);
  ls.job = JobControl::make();
  ls.job.cancel();
  EXPECT_FALSE(lift_to_3d({s}, ls).has_value());
}

}  // namespace
}  // namespace bs::synth
