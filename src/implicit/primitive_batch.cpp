#include "implicit/primitive_batch.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "implicit/primitive_quadrature.hpp"
#include "implicit/scalis_kernel.hpp"

namespace bs {
namespace {

using quadrature::kGaussW;
using quadrature::kGaussX;
using quadrature::kMaxPieces;
using quadrature::kPieceRatio;
using scalis::kSupport;
using scalis::kSupport2;

const double kSegNorm = scalis::segment_normalisation();
const double kPointNorm = scalis::point_normalisation();

// Two doubles in one register, and lane masks (all bits set = true). Every operation is
// the IEEE operation of the one-point code, lane by lane, in the same order: that is what
// keeps the bits equal (no reassociation, no fused multiply-add is written here).
using V = double __attribute__((vector_size(16)));
using M = std::int64_t __attribute__((vector_size(16)));

V splat(double x) { return V{x, x}; }
V pick(M m, V a, V b) { return (V)(((M)a & m) | ((M)b & ~m)); }
// a where m, +0 elsewhere (one instruction less than pick). Adding keep(m, term) to a sum
// that started at +0 equals adding the term where m and nothing elsewhere: such a sum is
// never -0 (round to nearest gives x + -x = +0), and s + +0 = s for every other s.
V keep(M m, V a) { return (V)((M)a & m); }
V only(const M* m, V a) { return m ? keep(*m, a) : a; }
V load2(const double* p, std::size_t i, std::size_t n) { return V{p[i], p[i + 1 < n ? i + 1 : i]}; }
V sqrt2(V x) {
#if defined(__SSE2__)
  return __builtin_ia32_sqrtpd(x);
#elif defined(__aarch64__)
  return __builtin_aarch64_sqrtv2df(x);
#else
  return V{std::sqrt(x[0]), std::sqrt(x[1])};
#endif
}
// std::copysign(mag, sign).
V copysign2(V mag, V sign) {
  const M bit = M{INT64_MIN, INT64_MIN};
  return (V)(((M)mag & ~bit) | ((M)sign & bit));
}
// std::max(a, b) = (a < b) ? b : a and std::min(a, b) = (b < a) ? b : a, NaN and signed
// zeros included: SSE2's maxpd(x, y) = (x > y) ? x : y and minpd(x, y) = (x < y) ? x : y
// are exactly that with the operands swapped.
V max2(V a, V b) {
#if defined(__SSE2__)
  return __builtin_ia32_maxpd(b, a);
#else
  return pick(a < b, b, a);
#endif
}
V min2(V a, V b) {
#if defined(__SSE2__)
  return __builtin_ia32_minpd(b, a);
#else
  return pick(b < a, b, a);
#endif
}

V kernel2(V y) {
  const V s = 1.0 - y / kSupport2;
  return keep(s > 0.0, s * s * s);
}
V kernel_dy2(V y) {
  const V s = 1.0 - y / kSupport2;
  return keep(s > 0.0, -3.0 / kSupport2 * s * s);
}

// The support window, as support_window in primitive.cpp computes it, for A = 1 - (R k)^2
// away from 0 (vector_window()): `live` marks the lanes where it is not empty.
struct Window2 {
  V t0, t1;
  M live;
};
[[gnu::always_inline]] inline Window2 window2(const Primitive& s, V pw, V w2, V extra) {
  const V alpha = kSupport * (s.ra + extra);
  const double A = s.window_a;
  const V b = -(pw + alpha * s.support_slope);
  const V C = w2 - alpha * alpha;
  const V disc = b * b - A * C;
  if (A > 0.0) {
    const M some = ~(disc <= 0.0);  // as `if (disc <= 0.0) return {}`, NaN included
    const V sq = sqrt2(pick(some, disc, splat(0.0)));
    // Stable roots of A t^2 + 2 b t + C.
    const V q = -(b + copysign2(sq, b));
    const V r1 = q * s.inv_window_a;
    const V r2 = pick(q != 0.0, C / q, r1);
    // if (r1 > r2) swap: lo = (r2 < r1) ? r2 : r1, hi = (r2 < r1) ? r1 : r2.
    const V lo = min2(r1, r2), hi = max2(r2, r1);
    const V t0 = max2(splat(0.0), lo), t1 = min2(splat(s.length), hi);
    return {t0, t1, some & (t1 > t0)};
  }
  // A steep cone: the set is outside the roots, on the side where the radius is positive.
  const M some = disc > 0.0;
  const V sq = sqrt2(pick(some, disc, splat(0.0)));
  const V r1 = (-b + sq) / A, r2 = (-b - sq) / A;
  const V lo = min2(r1, r2), hi = max2(r2, r1);  // the sorted roots, as above
  V t0 = splat(0.0), t1 = splat(s.length);
  if (s.support_slope > 0.0) t0 = pick(some, max2(t0, hi), t0);
  else t1 = pick(some, min2(t1, lo), t1);
  return {t0, t1, t1 > t0};
}

// Whether the vector path covers this primitive (else: the one-point form, for the cone
// whose window equation degenerates to a linear one).
bool vector_window(const Primitive& s) { return !(std::abs(s.window_a) < 1e-12); }

// integrate() of primitive.cpp on two lanes: body(t, wq, active) for every node of every
// radius piece; a lane whose window has fewer pieces than the other is inactive in the
// extra ones (add only(active, term): its sums must not change there; active is null
// when both lanes take every node). Lanes with an empty window are left to the caller to
// drop.
template <class Body>
void integrate2(const Primitive& s, const Window2& w, Body&& body) {
  const auto gauss = [&](V ta, V tb, const M* active) {
    const V half = 0.5 * (tb - ta), mid = 0.5 * (ta + tb);
    for (int q = 0; q < 4; ++q) body(mid + half * kGaussX[q], half * kGaussW[q], active);
  };
  const M* all = nullptr;
  if (s.slope == 0.0) {
    gauss(w.t0, w.t1, all);
    return;
  }
  const V r0 = s.ra + s.slope * w.t0;
  const V r1 = s.ra + s.slope * w.t1;
  const V ratio = max2(r0, r1) / max2(min2(r0, r1), splat(1e-300));
  const M split = w.live & (kPieceRatio < ratio);
  if (!(split[0] | split[1])) {  // the common case: one piece in both lanes
    gauss(w.t0, w.t1, all);
    return;
  }
  int pieces[2] = {1, 1};
  for (int l = 0; l < 2; ++l) {
    if (!w.live[l]) continue;
    for (double reach = kPieceRatio; reach < ratio[l] && pieces[l] < kMaxPieces; reach *= kPieceRatio) ++pieces[l];
  }
  const int most = std::max(pieces[0], pieces[1]);
  if (most == 1) {
    gauss(w.t0, w.t1, all);
    return;
  }
  V q = splat(1.0);
  for (int l = 0; l < 2; ++l)
    if (pieces[l] > 1) q[l] = pieces[l] == 2 ? std::sqrt(r1[l] / r0[l]) : std::pow(r1[l] / r0[l], 1.0 / pieces[l]);
  const double inv_slope = 1.0 / s.slope;
  V ta = w.t0, ri = r0;
  for (int k = 0; k < most; ++k) {
    M active = M{0, 0}, last = M{0, 0};
    for (int l = 0; l < 2; ++l) {
      active[l] = w.live[l] && k < pieces[l] ? -1 : 0;
      last[l] = k + 1 == pieces[l] ? -1 : 0;
    }
    const V next = ri * q;
    const V tb = pick(last, w.t1, (next - s.ra) * inv_slope);
    ri = pick(last, ri, next);
    gauss(ta, tb, &active);
    ta = tb;
  }
}

// Caps (a free end's correction) and degenerate cones go through the one-point form.
bool vectorised(const Primitive& s) {
  return s.kind == Primitive::Kind::point || (s.kind == Primitive::Kind::segment && vector_window(s));
}

glm::dvec3 point_at(const double* x, const double* y, const double* z, std::size_t i) {
  return {x[i], y[i], z[i]};
}

}  // namespace

void add_primitive_values(const Primitive& s, std::size_t n, const double* x, const double* y, const double* z,
                          double* sum) {
  const bool vec = vectorised(s);
  if (!vec) {
    for (std::size_t i = 0; i < n; ++i) sum[i] += primitive_value(s, point_at(x, y, z, i));
    return;
  }
  for (std::size_t i = 0; i < n; i += 2) {
    const V wx = load2(x, i, n) - s.a.x, wy = load2(y, i, n) - s.a.y, wz = load2(z, i, n) - s.a.z;
    const V w2 = wx * wx + wy * wy + wz * wz;
    V value;
    if (s.kind == Primitive::Kind::point) {
      value = s.weight * kPointNorm * kernel2(w2 / (s.ra * s.ra));
    } else {
      const V pw = wx * s.u.x + wy * s.u.y + wz * s.u.z;
      const Window2 win = window2(s, pw, w2, splat(0.0));
      V acc = splat(0.0);
      integrate2(s, win, [&](V t, V wq, const M* active) {
        const V inv_r = 1.0 / (s.ra + s.slope * t);
        const V d2 = w2 - 2.0 * t * pw + t * t;
        acc += only(active, wq * kernel2(d2 * (inv_r * inv_r)) * inv_r);
      });
      // An empty window returns 0 there (not weight * 0, which is -0 for a hole).
      value = pick(win.live, s.weight * kSegNorm * acc, splat(0.0));
    }
    for (std::size_t l = 0; l < 2 && i + l < n; ++l) sum[i + l] += value[l];
  }
}

void add_primitive_value_gradients(const Primitive& s, std::size_t n, const double* x, const double* y,
                                   const double* z, double* sum, double* gx, double* gy, double* gz) {
  const auto one = [&](std::size_t i) {
    glm::dvec3 g(gx[i], gy[i], gz[i]);
    sum[i] += primitive_value_gradient(s, point_at(x, y, z, i), g);
    gx[i] = g.x;
    gy[i] = g.y;
    gz[i] = g.z;
  };
  const bool vec = vectorised(s);
  if (!vec) {
    for (std::size_t i = 0; i < n; ++i) one(i);
    return;
  }
  for (std::size_t i = 0; i < n; i += 2) {
    const V wx = load2(x, i, n) - s.a.x, wy = load2(y, i, n) - s.a.y, wz = load2(z, i, n) - s.a.z;
    const V w2 = wx * wx + wy * wy + wz * wz;
    V value, dx, dy, dz;
    M win_live = M{-1, -1};
    if (s.kind == Primitive::Kind::point) {
      const double inv_r2 = 1.0 / (s.ra * s.ra);
      const V yk = w2 * inv_r2;
      const V c = s.weight * kPointNorm * kernel_dy2(yk) * 2.0 * inv_r2;
      dx = c * wx;
      dy = c * wy;
      dz = c * wz;
      value = s.weight * kPointNorm * kernel2(yk);
    } else {
      const V pw = wx * s.u.x + wy * s.u.y + wz * s.u.z;
      const Window2 win = window2(s, pw, w2, splat(0.0));
      V acc = splat(0.0), ax = splat(0.0), ay = splat(0.0), az = splat(0.0);
      integrate2(s, win, [&](V t, V wq, const M* active) {
        const V inv_r = 1.0 / (s.ra + s.slope * t);
        const V inv_r2 = inv_r * inv_r;
        const V d2 = w2 - 2.0 * t * pw + t * t;
        const V yk = d2 * inv_r2;
        acc += only(active, wq * kernel2(yk) * inv_r);
        // d/dp g(|p - s|^2 / r^2) / r = g'(y) 2 (p - s) / r^3
        const V c = wq * kernel_dy2(yk) * 2.0 * inv_r2 * inv_r;
        const V ca = only(active, c);
        ax += ca * (wx - t * s.u.x);
        ay += ca * (wy - t * s.u.y);
        az += ca * (wz - t * s.u.z);
      });
      const double ws = s.weight * kSegNorm;
      win_live = win.live;
      value = ws * acc;
      dx = ws * ax;
      dy = ws * ay;
      dz = ws * az;
    }
    for (std::size_t l = 0; l < 2 && i + l < n; ++l) {
      if (!win_live[l]) continue;  // an empty window adds nothing
      gx[i + l] += dx[l];
      gy[i + l] += dy[l];
      gz[i + l] += dz[l];
      sum[i + l] += value[l];
    }
  }
}

void add_primitive_bounds(const Primitive& s, std::size_t n, const double* lox, const double* loy,
                          const double* loz, const double* hix, const double* hiy, const double* hiz, double* lo,
                          double* hi) {
  const auto one = [&](std::size_t i) {
    primitive_bounds(s, {lox[i], loy[i], loz[i]}, {hix[i], hiy[i], hiz[i]}, lo[i], hi[i]);
  };
  const bool vec = vectorised(s);
  if (!vec) {
    for (std::size_t i = 0; i < n; ++i) one(i);
    return;
  }
  // Squared nearest and farthest distances from q to the box, per axis as primitive.cpp.
  const auto axis = [](V q, V blo, V bhi, V& near2, V& far2) {
    const V below = blo - q, above = q - bhi;
    const V gap = pick(below > 0.0, below, pick(above > 0.0, above, splat(0.0)));
    const V span = max2(-below, -above);  // (below > above) ? -above : -below
    near2 += gap * gap;
    far2 += span * span;
  };
  for (std::size_t i = 0; i < n; i += 2) {
    const V bx0 = load2(lox, i, n), by0 = load2(loy, i, n), bz0 = load2(loz, i, n);
    const V bx1 = load2(hix, i, n), by1 = load2(hiy, i, n), bz1 = load2(hiz, i, n);
    V kmin, kmax;
    M live = M{-1, -1};
    if (s.kind == Primitive::Kind::point) {
      V near2 = splat(0.0), far2 = splat(0.0);
      axis(splat(s.a.x), bx0, bx1, near2, far2);
      axis(splat(s.a.y), by0, by1, near2, far2);
      axis(splat(s.a.z), bz0, bz1, near2, far2);
      const double inv_r2 = 1.0 / (s.ra * s.ra);
      kmax = kPointNorm * kernel2(near2 * inv_r2);
      kmin = kPointNorm * kernel2(far2 * inv_r2);
    } else {
      const V cx = 0.5 * (bx0 + bx1), cy = 0.5 * (by0 + by1), cz = 0.5 * (bz0 + bz1);
      const V ex = bx1 - bx0, ey = by1 - by0, ez = bz1 - bz0;
      const V reach = 0.5 * sqrt2(ex * ex + ey * ey + ez * ez);
      const V wx = cx - s.a.x, wy = cy - s.a.y, wz = cz - s.a.z;
      const V w2 = wx * wx + wy * wy + wz * wz;
      const V pw = wx * s.u.x + wy * s.u.y + wz * s.u.z;
      const Window2 win = window2(s, pw, w2, reach / kSupport);
      live = win.live;
      V smin = splat(0.0), smax = splat(0.0);
      integrate2(s, win, [&](V t, V wq, const M* active) {
        const V inv_r = 1.0 / (s.ra + s.slope * t);
        const V inv_r2 = inv_r * inv_r;
        V near2 = splat(0.0), far2 = splat(0.0);
        axis(s.a.x + t * s.u.x, bx0, bx1, near2, far2);
        axis(s.a.y + t * s.u.y, by0, by1, near2, far2);
        axis(s.a.z + t * s.u.z, bz0, bz1, near2, far2);
        const V wa = only(active, wq);
        smax += wa * kernel2(near2 * inv_r2) * inv_r;
        smin += wa * kernel2(far2 * inv_r2) * inv_r;
      });
      kmax = kSegNorm * smax;
      kmin = kSegNorm * smin;
    }
    for (std::size_t l = 0; l < 2 && i + l < n; ++l) {
      if (!live[l]) continue;  // an empty window adds nothing
      if (s.weight >= 0.0) {
        lo[i + l] += s.weight * kmin[l];
        hi[i + l] += s.weight * kmax[l];
      } else {
        lo[i + l] += s.weight * kmax[l];
        hi[i + l] += s.weight * kmin[l];
      }
    }
  }
}

}  // namespace bs
