// The batch evaluations must give the one-point forms' bits exactly (the mesher mixes both
// and compares values at shared corners bit for bit).
#include <bit>
#include <cstdint>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "core/rng.hpp"
#include "implicit/primitive.hpp"
#include "implicit/primitive_batch.hpp"

namespace bs {
namespace {

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

// Segments of every kind the window code distinguishes: constant radius, gentle and steep
// tapers (a steep cone has 1 - (3 dr/dt)^2 < 0), tapers that need several radius pieces,
// the A ~ 0 cone, points, and holes (negative weights).
std::vector<Primitive> primitives(Rng& rng) {
  std::vector<Primitive> out;
  for (int i = 0; i < 40; ++i) {
    const glm::vec3 a(float(rng.uniform(-2, 2)), float(rng.uniform(-2, 2)), float(rng.uniform(-2, 2)));
    const glm::vec3 d(float(rng.uniform(-3, 3)), float(rng.uniform(-3, 3)), float(rng.uniform(-3, 3)));
    const float ra = float(rng.uniform(0.05, 1.0));
    float rb = ra;
    switch (i % 5) {
      case 1: rb = ra * float(rng.uniform(0.8, 1.25)); break;          // one piece mostly
      case 2: rb = ra * float(rng.uniform(2.0, 15.0)); break;          // several pieces
      case 3: rb = ra + float(glm::length(d) * rng.uniform(0.4, 2.0)); break;  // steep cone
      case 4: rb = ra + float(glm::length(d)) / 3.0f; break;           // A ~ 0
      default: break;
    }
    const float w = i % 7 == 3 ? -0.7f : (i % 11 == 5 ? 0.4f : 1.0f);
    out.push_back(i % 9 == 8 ? Primitive::make_point(a, ra, w) : Primitive::make_segment(a, a + d, ra, rb, w));
  }
  return out;
}

TEST(PrimitiveBatch, ValuesAndGradientsHaveTheOnePointBits) {
  Rng rng(77);
  const auto prims = primitives(rng);
  for (std::size_t n : {0u, 1u, 2u, 7u, 64u}) {
    std::vector<double> x(n), y(n), z(n);
    for (std::size_t i = 0; i < n; ++i) {
      // Near the primitives (inside their supports), with a few far away.
      const double s = i % 8 == 0 ? 20.0 : 4.0;
      x[i] = rng.uniform(-s, s);
      y[i] = rng.uniform(-s, s);
      z[i] = rng.uniform(-s, s);
    }
    std::vector<double> sum(n, 0.0), ref(n, 0.0), vsum(n, 0.0), gx(n, 0.0), gy(n, 0.0), gz(n, 0.0);
    std::vector<glm::dvec3> rg(n, glm::dvec3(0.0));
    std::vector<double> rsum(n, 0.0);
    for (const Primitive& p : prims) {
      add_primitive_values(p, n, x.data(), y.data(), z.data(), vsum.data());
      add_primitive_value_gradients(p, n, x.data(), y.data(), z.data(), sum.data(), gx.data(), gy.data(), gz.data());
      for (std::size_t i = 0; i < n; ++i) {
        ref[i] += primitive_value(p, {x[i], y[i], z[i]});
        rsum[i] += primitive_value_gradient(p, {x[i], y[i], z[i]}, rg[i]);
      }
      for (std::size_t i = 0; i < n; ++i) {
        ASSERT_EQ(bits(vsum[i]), bits(ref[i])) << "value, point " << i;
        ASSERT_EQ(bits(sum[i]), bits(rsum[i])) << "value with gradient, point " << i;
        ASSERT_EQ(bits(gx[i]), bits(rg[i].x)) << i;
        ASSERT_EQ(bits(gy[i]), bits(rg[i].y)) << i;
        ASSERT_EQ(bits(gz[i]), bits(rg[i].z)) << i;
      }
    }
    if (n == 64) {
      int nonzero = 0;
      for (double v : ref) nonzero += v != 0.0;
      EXPECT_GT(nonzero, 32);  // the points do sample the supports
    }
  }
}

TEST(PrimitiveBatch, BoundsHaveTheOnePointBits) {
  Rng rng(78);
  const auto prims = primitives(rng);
  const std::size_t n = 33;
  std::vector<double> lx(n), ly(n), lz(n), hx(n), hy(n), hz(n);
  for (std::size_t i = 0; i < n; ++i) {
    lx[i] = rng.uniform(-4, 4);
    ly[i] = rng.uniform(-4, 4);
    lz[i] = rng.uniform(-4, 4);
    hx[i] = lx[i] + rng.uniform(0.0, 1.0);
    hy[i] = ly[i] + rng.uniform(0.0, 1.0);
    hz[i] = lz[i] + rng.uniform(0.0, 1.0);
  }
  std::vector<double> lo(n, 0.0), hi(n, 0.0), rlo(n, 0.0), rhi(n, 0.0);
  for (const Primitive& p : prims) {
    add_primitive_bounds(p, n, lx.data(), ly.data(), lz.data(), hx.data(), hy.data(), hz.data(), lo.data(), hi.data());
    for (std::size_t i = 0; i < n; ++i) primitive_bounds(p, {lx[i], ly[i], lz[i]}, {hx[i], hy[i], hz[i]}, rlo[i], rhi[i]);
    for (std::size_t i = 0; i < n; ++i) {
      ASSERT_EQ(bits(lo[i]), bits(rlo[i])) << i;
      ASSERT_EQ(bits(hi[i]), bits(rhi[i])) << i;
    }
  }
}

}  // namespace
}  // namespace bs
