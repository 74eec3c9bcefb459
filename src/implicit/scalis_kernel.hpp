#pragma once
// The SCALIS kernel and its normalisation (Zanni, Bernhardt, Quiblier, Cani 2013,
// "SCALe-Invariant Integral Surfaces").
//
// A segment primitive with radius r(t) = ra + k t (t = arc length in [0, L]) has the field
//     f(p) = c_seg * integral_0^L K(|p - s(t)| / r(t)) dt / r(t)
// where dt / r(t) is the homothetic measure: scaling the skeleton and its radii by s scales
// |p - s(t)| and r(t) alike and leaves f unchanged at the scaled point, so the surface is
// scale-invariant and a thin branch is not swallowed by a thick one.
//
// Kernel: K(x) = (1 - x^2 / R^2)^3 for x < R, 0 beyond; R = kSupport. Written as g(y) with
// y = x^2 so that no square root is needed. It is C2 at the support boundary, which keeps
// the quadrature on the clipped interval accurate and the surface smooth.
//
// Normalisation (closed form, checked numerically by the tests): for an infinite segment
// of constant radius r at distance d = x r,
//     F(x) = c_seg * integral K(sqrt(x^2 + u^2)) du = c_seg * (32/35) (R^2 - x^2)^(7/2) / R^6,
// so F(1) = kIso gives c_seg = kIso * 35 R^6 / (32 (R^2 - 1)^(7/2)). A point primitive
// c_pt K(|p - c| / r) has its iso-surface at r when c_pt = kIso / K(1).
#include <cmath>

namespace bs::scalis {

// Support ratio R: a primitive of radius r influences points up to R r away. Smaller R
// means less volume to mesh and more local blending; 3 keeps blends smooth while a thin
// branch regains its radius about 3 thick radii away from the thick one.
inline constexpr double kSupport = 3.0;
inline constexpr double kSupport2 = kSupport * kSupport;
// The iso-value of every surface.
inline constexpr double kIso = 1.0;

// g(y) = K(sqrt(y)).
inline double kernel(double y) {
  const double s = 1.0 - y / kSupport2;
  return s > 0.0 ? s * s * s : 0.0;
}
// dg/dy.
inline double kernel_dy(double y) {
  const double s = 1.0 - y / kSupport2;
  return s > 0.0 ? -3.0 / kSupport2 * s * s : 0.0;
}

inline double segment_normalisation() {
  const double a2 = kSupport2 - 1.0;
  return kIso * 35.0 * kSupport2 * kSupport2 * kSupport2 / (32.0 * std::pow(a2, 3.5));
}
inline double point_normalisation() { return kIso / kernel(1.0); }

// Field of an infinite constant-radius segment at distance x * r (x >= 0): used by the
// tests and by callers that want the fall-off profile (e.g. iso-value ↔ distance).
inline double infinite_segment_field(double x) {
  const double d = kSupport2 - x * x;
  if (d <= 0.0) return 0.0;
  return segment_normalisation() * (32.0 / 35.0) * std::pow(d, 3.5) /
         (kSupport2 * kSupport2 * kSupport2);
}

// dF/dx of infinite_segment_field: at x = 1 it says how far the surface moves when the
// field there changes (-7/8 for R = 3).
inline double infinite_segment_slope(double x) {
  const double d = kSupport2 - x * x;
  if (d <= 0.0) return 0.0;
  return -segment_normalisation() * (32.0 / 35.0) * 7.0 * x * std::pow(d, 2.5) /
         (kSupport2 * kSupport2 * kSupport2);
}

}  // namespace bs::scalis
