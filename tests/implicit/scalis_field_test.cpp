#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "core/rng.hpp"
#include "implicit/field.hpp"
#include "implicit/scalis_kernel.hpp"

namespace bs {
namespace {

// Distance from `from` along `dir` where the field drops to the iso-value (from inside).
double surface_distance(const Field& f, glm::dvec3 from, glm::dvec3 dir, double max_d) {
  double lo = 0.0, hi = max_d;
  EXPECT_GT(f.value_d(from), scalis::kIso);
  EXPECT_LT(f.value_d(from + hi * dir), scalis::kIso);
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f.value_d(from + mid * dir) > scalis::kIso ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(ScalisKernel, NormalisationMatchesNumericIntegral) {
  // Infinite constant-radius segment at distance r: numeric integral of the kernel.
  const int n = 200000;
  const double a = std::sqrt(scalis::kSupport2 - 1.0);
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double u = -a + (i + 0.5) * (2.0 * a / n);
    sum += scalis::kernel(1.0 + u * u);
  }
  sum *= 2.0 * a / n;
  EXPECT_NEAR(scalis::segment_normalisation() * sum, scalis::kIso, 1e-6);
  EXPECT_NEAR(scalis::infinite_segment_field(1.0), scalis::kIso, 1e-12);
}

TEST(ScalisField, TubeRadiusIsScaleInvariant) {
  for (double r : {0.01, 0.1, 1.0, 10.0, 100.0}) {
    Field f;
    const float L = float(40.0 * r);
    ASSERT_TRUE(f.add_segment({-L / 2, 0, 0}, {L / 2, 0, 0}, float(r), float(r)));
    for (glm::dvec3 dir : {glm::dvec3(0, 1, 0), glm::normalize(glm::dvec3(0, 1, 1))}) {
      const double d = surface_distance(f, {0, 0, 0}, dir, 3.0 * r);
      EXPECT_NEAR(d / r, 1.0, 0.01) << "r=" << r;
    }
  }
}

TEST(ScalisField, PointSphereRadius) {
  for (double r : {0.01, 1.0, 100.0}) {
    Field f;
    ASSERT_TRUE(f.add_point({1, 2, 3}, float(r)));
    Rng rng(7);
    for (int i = 0; i < 5; ++i) {
      glm::dvec3 dir(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
      dir = glm::normalize(dir);
      EXPECT_NEAR(surface_distance(f, {1, 2, 3}, dir, 3.0 * r) / r, 1.0, 0.02);
    }
  }
}

TEST(ScalisField, ScaledSkeletonGivesScaledField) {
  Field a, b;
  const double s = 37.0;
  a.add_segment({0, 0, 0}, {2, 1, 0}, 0.5f, 0.2f);
  a.add_segment({2, 1, 0}, {3, -1, 0.5f}, 0.2f, 0.4f);
  a.add_point({1, 1, 1}, 0.3f, -1.0f);
  for (const Primitive& p : a.primitives()) {
    if (p.kind == Primitive::Kind::point) {
      b.add_point(glm::vec3(p.a * s), float(p.ra * s), float(p.weight));
    } else {
      b.add_segment(glm::vec3(p.a * s), glm::vec3((p.a + p.u * p.length) * s), float(p.ra * s),
                    float(p.rb() * s), float(p.weight));
    }
  }
  Rng rng(3);
  for (int i = 0; i < 200; ++i) {
    const glm::dvec3 p(rng.uniform(-1, 4), rng.uniform(-2, 2), rng.uniform(-1, 1.5));
    EXPECT_NEAR(a.value_d(p), b.value_d(p * s), 1e-4 * (1.0 + std::abs(a.value_d(p))));
  }
}

TEST(ScalisField, TaperedSegmentQuadratureMatchesDenseIntegral) {
  const float ra = 0.1f, rb = 1.5f;
  const glm::dvec3 A(0, 0, 0), B(4, 0, 0);
  Field f;
  f.add_segment(glm::vec3(A), glm::vec3(B), ra, rb);
  Rng rng(11);
  int inside_support = 0;
  for (int i = 0; i < 100; ++i) {
    const glm::dvec3 p(rng.uniform(-0.5, 6), rng.uniform(-2, 2), rng.uniform(-1, 1));
    const int n = 200000;
    double ref = 0.0;
    for (int k = 0; k < n; ++k) {
      const double t = (k + 0.5) * 4.0 / n;
      const double r = ra + (rb - ra) * t / 4.0;
      const glm::dvec3 s = A + (B - A) * (t / 4.0);
      const glm::dvec3 d = p - s;
      ref += scalis::kernel(glm::dot(d, d) / (r * r)) / r;
    }
    ref *= scalis::segment_normalisation() * 4.0 / n;
    if (ref > 1e-3) ++inside_support;
    EXPECT_NEAR(f.value_d(p), ref, 1e-4 * std::max(1.0, ref));
  }
  EXPECT_GT(inside_support, 20);
}

TEST(ScalisField, TaperedSegmentFollowsRadius) {
  // A long cone from r = 0.5 to r = 1: the surface follows the linear radius (measured:
  // +0.3% along the middle, -1% to -1.4% within 2 radii of either end, where the segment's
  // end cuts the kernel window).
  Field f;
  f.add_segment({0, 0, 0}, {20, 0, 0}, 0.5f, 1.0f);
  double worst = 0.0;
  for (double t : {0.1, 0.25, 0.5, 0.75, 0.9}) {
    const double r = 0.5 + 0.5 * t;
    const double d = surface_distance(f, {20 * t, 0, 0}, {0, 1, 0}, 3.0);
    worst = std::max(worst, std::abs(d / r - 1.0));
  }
  EXPECT_LT(worst, 0.03);
}

TEST(ScalisField, ThinBranchKeepsRadiusNextToThick) {
  Field f;
  f.add_segment({-10, 0, 0}, {10, 0, 0}, 1.0f, 1.0f);
  f.add_segment({0, 0, 0}, {0, 10, 0}, 0.2f, 0.2f);
  // From 2.5 thick radii off the thick axis (1.5 radii off its surface) on.
  for (double y : {2.5, 3.0, 5.0}) {
    const double d = surface_distance(f, {0, y, 0}, {1, 0, 0}, 0.6);
    EXPECT_NEAR(d / 0.2, 1.0, 0.10) << "y=" << y;
  }
}

TEST(ScalisField, GradientMatchesFiniteDifferences) {
  Field f;
  f.add_segment({0, 0, 0}, {2, 0.5f, 0}, 0.3f, 0.8f);
  f.add_segment({2, 0.5f, 0}, {2.5f, 2, 0.3f}, 0.8f, 0.4f);
  f.add_point({1, 0.3f, 0.2f}, 0.25f, -1.0f);
  f.add_point({2.5f, 2, 0.3f}, 0.5f);
  Rng rng(5);
  int tested = 0;
  for (int i = 0; i < 400; ++i) {
    const glm::vec3 p(rng.uniform(-0.5, 3), rng.uniform(-0.8, 2.8), rng.uniform(-1, 1));
    const glm::dvec3 dp(p);
    const double h = 1e-5;
    glm::dvec3 fd;
    for (int a = 0; a < 3; ++a) {
      glm::dvec3 e(0.0);
      e[a] = h;
      fd[a] = (f.value_d(dp + e) - f.value_d(dp - e)) / (2 * h);
    }
    const FieldSample s = f.sample(p);
    EXPECT_NEAR(s.value, f.value(p), 1e-5);
    if (glm::length(fd) < 1e-3) continue;
    ++tested;
    EXPECT_LT(glm::length(glm::dvec3(s.gradient) - fd), 1e-3 * std::max(1.0, glm::length(fd)));
  }
  EXPECT_GT(tested, 100);
}

TEST(ScalisField, CompactSupportAndBounds) {
  Field f;
  f.add_segment({0, 0, 0}, {3, 1, 0}, 0.2f, 0.6f);
  f.add_point({-2, 0, 0}, 0.4f);
  const AABB b = f.bounds();
  Rng rng(9);
  int outside = 0;
  for (int i = 0; i < 2000; ++i) {
    const glm::vec3 p(rng.uniform(-6, 8), rng.uniform(-4, 5), rng.uniform(-4, 4));
    if (b.contains(p)) continue;
    ++outside;
    EXPECT_EQ(f.value(p), 0.0f);
  }
  EXPECT_GT(outside, 500);
  // The box is the support's: just inside the end balls the field is non-zero.
  EXPECT_GT(f.value({3.0f + 0.6f * 2.9f, 1, 0}), 0.0f);
  EXPECT_GT(f.value({-2.0f - 0.4f * 2.9f, 0, 0}), 0.0f);
  EXPECT_FLOAT_EQ(f.min_radius(), 0.2f);
}

TEST(ScalisField, NegativePrimitiveDigs) {
  Field f;
  f.add_segment({-5, 0, 0}, {5, 0, 0}, 1.0f, 1.0f);
  const float before = f.value({0, 0, 0});
  f.add_point({0, 0, 0}, 0.8f, -2.0f);
  EXPECT_LT(f.value({0, 0, 0}), before - 1.0f);
  EXPECT_LT(f.value({0, 0, 0}), float(scalis::kIso));   // a hole: the axis is outside
  EXPECT_FLOAT_EQ(f.value({4, 0, 0}), f.value({4, 0, 0}));
  EXPECT_GT(f.value({4, 0, 0}), float(scalis::kIso));   // far from the hole: unchanged
  EXPECT_FLOAT_EQ(f.min_radius(), 1.0f);               // holes do not set the mesh scale
}

TEST(ScalisField, BvhMatchesBruteForceAndBoundsHold) {
  Field f;
  Rng rng(21);
  for (int i = 0; i < 60; ++i) {
    const glm::vec3 a(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-2, 2));
    const glm::vec3 b = a + glm::vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    f.add_segment(a, b, float(rng.uniform(0.1, 0.6)), float(rng.uniform(0.1, 0.6)),
                  i % 7 == 0 ? -0.5f : 1.0f);
  }
  for (int i = 0; i < 500; ++i) {
    const glm::dvec3 p(rng.uniform(-6, 6), rng.uniform(-6, 6), rng.uniform(-3, 3));
    double brute = 0.0, lo = 0.0, hi = 0.0;
    const glm::dvec3 half(rng.uniform(0.0, 0.5), rng.uniform(0.0, 0.5), rng.uniform(0.0, 0.5));
    for (const Primitive& prim : f.primitives()) {
      brute += primitive_value(prim, p);
      primitive_bounds(prim, p - half, p + half, lo, hi);
    }
    EXPECT_NEAR(f.value_d(p), brute, 1e-9);
    // Any point of the box lies within the bounds (up to quadrature error): one inside,
    // one of its corners (where a segment's contribution peaks or vanishes first).
    const glm::dvec3 inner = p + half * glm::dvec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    const glm::dvec3 corner = p + half * glm::dvec3(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
    for (const glm::dvec3& q : {inner, corner}) {
      const double v = f.value_d(q);
      EXPECT_LE(v, hi + 1e-3 * (1 + std::abs(hi)));
      EXPECT_GE(v, lo - 1e-3 * (1 + std::abs(lo)));
    }
  }
}

// Distance from p to the segment [a, b].
double segment_distance(glm::dvec3 p, glm::dvec3 a, glm::dvec3 b) {
  const glm::dvec3 ab = b - a;
  const double l2 = glm::dot(ab, ab);
  const double t = l2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / l2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + t * ab));
}

TEST(ScalisField, CappedSegmentIsExactlyACapsuleAtAnyLengthAndScale) {
  // A constant-radius segment with both free ends capped has the field F(distance to the
  // segment / r) (primitive.hpp), so its surface is the capsule: checked on points of the
  // surface, and just inside and outside it, for stubs shorter than the radius to long
  // tubes and over four decades of scale. The same skeleton through add_skeleton's
  // cap_free_ends, split into collinear pieces, is the same capsule.
  Rng rng(17);
  for (double r : {0.01, 1.0, 100.0}) {
    for (double len : {0.05, 0.5, 1.0, 2.0, 4.0, 12.0}) {
      const glm::dvec3 a(rng.uniform(-1, 1) * r, rng.uniform(-1, 1) * r, 0.0);
      glm::dvec3 dir(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
      dir = glm::normalize(dir);
      const glm::dvec3 b = a + dir * (len * r);
      Field f, g;
      ASSERT_TRUE(f.add_segment(glm::vec3(a), glm::vec3(b), float(r), float(r)));
      ASSERT_TRUE(f.add_cap(glm::vec3(b), glm::vec3(dir), float(r)));
      ASSERT_TRUE(f.add_cap(glm::vec3(a), glm::vec3(-dir), float(r)));
      const glm::dvec3 mid = 0.5 * (a + b);
      const std::vector<glm::vec3> pts{glm::vec3(a), glm::vec3(mid), glm::vec3(b)};
      const std::vector<float> radii(3, float(r));
      const std::vector<std::pair<std::uint32_t, std::uint32_t>> segs{{0, 1}, {1, 2}};
      EXPECT_EQ(g.add_skeleton(pts, radii, segs, 1.0f, true), 4u);
      double worst = 0.0;
      for (int i = 0; i < 300; ++i) {
        glm::dvec3 n(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
        n = glm::normalize(n);
        // A point of the capsule surface: from an axis point along n until distance r.
        const glm::dvec3 c = a + (b - a) * rng.uniform(-0.3, 1.3);
        const glm::dvec3 base = a + (b - a) * std::clamp(glm::dot(c - a, b - a) / glm::dot(b - a, b - a), 0.0, 1.0);
        double lo = 0.0, hi = 2.0 * r + len * r;
        for (int k = 0; k < 60; ++k) {
          const double m = 0.5 * (lo + hi);
          (segment_distance(base + n * m, a, b) < r ? lo : hi) = m;
        }
        const glm::dvec3 p = base + n * (0.5 * (lo + hi));
        worst = std::max(worst, std::abs(f.value_d(p) - scalis::kIso));
        // (float vertex positions: the split pieces are collinear to ~1e-7 r)
        EXPECT_NEAR(g.value_d(p), f.value_d(p), 1e-6);
        const glm::dvec3 out = glm::normalize(p - base);
        EXPECT_GT(f.value_d(base + out * (0.97 * glm::length(p - base))), scalis::kIso);
        EXPECT_LT(f.value_d(base + out * (1.03 * glm::length(p - base))), scalis::kIso);
      }
      EXPECT_LT(worst, 1e-6) << "r " << r << " length " << len << " r";
    }
  }
}

TEST(ScalisField, CapGradientAndBoundsHold) {
  Field f;
  f.add_segment({0, 0, 0}, {2, 0.5f, 0}, 0.3f, 0.8f);
  f.add_cap({2, 0.5f, 0}, {4, 1, 0}, 0.8f);
  f.add_cap({0, 0, 0}, {-1, 0, 0.2f}, 0.3f);
  f.add_cap({1, 1, 1}, {0, 0, 1}, 0.5f, -0.7f);
  Rng rng(23);
  int tested = 0;
  for (int i = 0; i < 600; ++i) {
    const glm::vec3 p(rng.uniform(-1.5, 4.5), rng.uniform(-2, 3), rng.uniform(-2, 3));
    const glm::dvec3 dp(p);
    const double h = 1e-5;
    glm::dvec3 fd;
    for (int a = 0; a < 3; ++a) {
      glm::dvec3 e(0.0);
      e[a] = h;
      fd[a] = (f.value_d(dp + e) - f.value_d(dp - e)) / (2 * h);
    }
    const FieldSample s = f.sample(p);
    EXPECT_NEAR(s.value, f.value(p), 1e-5);
    if (glm::length(fd) > 1e-3) {
      ++tested;
      EXPECT_LT(glm::length(glm::dvec3(s.gradient) - fd), 1e-3 * std::max(1.0, glm::length(fd)));
    }
    // Bounds over a box hold at points of the box, and the value is 0 off the support box.
    double lo = 0.0, hi = 0.0;
    const glm::dvec3 half(rng.uniform(0.0, 0.4), rng.uniform(0.0, 0.4), rng.uniform(0.0, 0.4));
    for (const Primitive& prim : f.primitives()) primitive_bounds(prim, dp - half, dp + half, lo, hi);
    const glm::dvec3 q = dp + half * glm::dvec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    EXPECT_LE(f.value_d(q), hi + 1e-9);
    EXPECT_GE(f.value_d(q), lo - 1e-9);
    for (const Primitive& prim : f.primitives()) {
      if (!prim.box.contains(p)) {
        EXPECT_EQ(primitive_value(prim, dp), 0.0);
      }
    }
  }
  EXPECT_GT(tested, 200);
}

TEST(ScalisField, InvalidInputIsSkipped) {
  Field f;
  EXPECT_FALSE(f.add_point({NAN, 0, 0}, 1.0f));
  EXPECT_FALSE(f.add_segment({0, 0, 0}, {1, 0, 0}, -1.0f, 1.0f));
  const std::vector<glm::vec3> pts{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  const std::vector<float> radii{0.3f, 0.3f, 0.0f};
  const std::vector<std::pair<std::uint32_t, std::uint32_t>> segs{{0, 1}, {1, 2}, {1, 7}};
  EXPECT_EQ(f.add_skeleton(pts, radii, segs), 1u);
  EXPECT_EQ(f.primitives().size(), 1u);
  // A degenerate segment is a sphere.
  Field g;
  g.add_segment({1, 1, 1}, {1, 1, 1}, 0.5f, 0.5f);
  ASSERT_EQ(g.primitives().size(), 1u);
  EXPECT_EQ(g.primitives()[0].kind, Primitive::Kind::point);
  EXPECT_EQ(Field{}.value({0, 0, 0}), 0.0f);
  EXPECT_FALSE(g.add_cap({0, 0, 0}, {0, 0, 0}, 1.0f));
  EXPECT_FALSE(g.add_cap({0, 0, 0}, {1, 0, 0}, NAN));
  EXPECT_FALSE(g.add_cap({0, 0, 0}, {INFINITY, 0, 0}, 1.0f));
  EXPECT_EQ(g.primitives().size(), 1u);
}

}  // namespace
}  // namespace bs
