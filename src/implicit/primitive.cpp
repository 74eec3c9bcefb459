#include "implicit/primitive.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "implicit/primitive_quadrature.hpp"
#include "implicit/scalis_kernel.hpp"

namespace bs {
namespace {

using scalis::kSupport;
using scalis::kSupport2;

using quadrature::kGaussW;
using quadrature::kGaussX;
using quadrature::kMaxPieces;
using quadrature::kPieceRatio;

const double kSegNorm = scalis::segment_normalisation();
const double kPointNorm = scalis::point_normalisation();

struct Window {
  double t0 = 0.0, t1 = -1.0;
  bool empty() const { return !(t1 > t0); }
};

// Part of [0, L] where |p - s(t)| < R (r(t) + extra): with w = p - a,
// (1 - (R k)^2) t^2 - 2 (w.u + R^2 (ra + extra) k) t + |w|^2 - R^2 (ra + extra)^2 < 0.
Window support_window(const Primitive& s, double pw, double w2, double extra) {
  const double alpha = kSupport * (s.ra + extra);
  const double beta = s.support_slope;
  const double A = s.window_a;
  const double b = -(pw + alpha * beta);
  const double C = w2 - alpha * alpha;
  double lo = 0.0, hi = s.length;
  if (std::abs(A) < 1e-12) {
    if (std::abs(b) < 1e-300) {
      if (C >= 0.0) return {};
    } else if (b > 0.0) {
      hi = std::min(hi, -C / (2.0 * b));
    } else {
      lo = std::max(lo, -C / (2.0 * b));
    }
  } else {
    const double disc = b * b - A * C;
    if (A > 0.0) {
      if (disc <= 0.0) return {};
      const double sq = std::sqrt(disc);
      // Stable roots of A t^2 + 2 b t + C.
      const double q = -(b + std::copysign(sq, b));
      double r1 = q * s.inv_window_a, r2 = (q != 0.0) ? C / q : r1;
      if (r1 > r2) std::swap(r1, r2);
      lo = std::max(lo, r1);
      hi = std::min(hi, r2);
    } else if (disc > 0.0) {
      // A steep cone: the set is outside the roots and the apex lies between them, so
      // the valid piece is the one on the side where the radius is positive.
      const double sq = std::sqrt(disc);
      double r1 = (-b + sq) / A, r2 = (-b - sq) / A;
      if (r1 > r2) std::swap(r1, r2);
      if (beta > 0.0) lo = std::max(lo, r2);
      else hi = std::min(hi, r1);
    }
  }
  return {lo, hi};
}

// Calls body(t, weight) on the quadrature nodes of the window split by radius ratio.
template <class Body>
void integrate(const Primitive& s, Window win, Body&& body) {
  const auto gauss = [&](double ta, double tb) {
    const double half = 0.5 * (tb - ta), mid = 0.5 * (ta + tb);
    for (int q = 0; q < 4; ++q) body(mid + half * kGaussX[q], half * kGaussW[q]);
  };
  if (s.slope == 0.0) {
    gauss(win.t0, win.t1);
    return;
  }
  const double r0 = s.ra + s.slope * win.t0;
  const double r1 = s.ra + s.slope * win.t1;
  const double ratio = std::max(r0, r1) / std::max(std::min(r0, r1), 1e-300);
  // pieces = ceil(log(ratio) / log(kPieceRatio)), by repeated multiplication: this runs
  // for every field sample near a tapered segment, and log/pow cost more than the
  // quadrature itself.
  int pieces = 1;
  for (double reach = kPieceRatio; reach < ratio && pieces < kMaxPieces; reach *= kPieceRatio) ++pieces;
  if (pieces == 1) {
    gauss(win.t0, win.t1);
    return;
  }
  double ta = win.t0;
  // Breakpoints at geometrically spaced radii keep every piece equally far (relatively)
  // from the pole of 1/r.
  const double q = pieces == 2 ? std::sqrt(r1 / r0) : std::pow(r1 / r0, 1.0 / pieces);
  const double inv_slope = 1.0 / s.slope;
  double ri = r0;
  for (int i = 0; i < pieces; ++i) {
    double tb = win.t1;
    if (i + 1 < pieces) {
      ri *= q;
      tb = (ri - s.ra) * inv_slope;
    }
    gauss(ta, tb);
    ta = tb;
  }
}

// The box is computed in float while the support test is in double: a few ulps of slack
// keep every point of the support inside the box.
float box_slack(const AABB& b) {
  const glm::vec3 m = glm::max(glm::abs(b.min), glm::abs(b.max));
  return 4e-7f * std::max({m.x, m.y, m.z}) + 1e-30f;
}

// The cap (primitive.hpp), in coordinates scaled by 1 / r: t along u from E, q the
// squared distance from the axis. With A = 1 - q / R^2 and a = R sqrt(A) (the kernel's
// reach along the axis at that distance), the kernel along the axis is (A - s^2 / R^2)^3
// and its integral from 0 to s is g(s); h(s) is the integral of (A - s^2 / R^2)^2, which
// gives the derivative in q.
struct CapTerms {
  double A = 0.0, a = 0.0;
  double g(double s) const {
    const double s2 = s * s;
    return s * (A * A * A - s2 * (A * A / kSupport2 - s2 * (0.6 * A / (kSupport2 * kSupport2) -
                                                            s2 / (7.0 * kSupport2 * kSupport2 * kSupport2))));
  }
  double h(double s) const {
    const double s2 = s * s;
    return s * (A * A - s2 * (2.0 * A / (3.0 * kSupport2) - s2 / (5.0 * kSupport2 * kSupport2)));
  }
  double k(double s) const {
    const double v = A - s * s / kSupport2;
    return v > 0.0 ? v * v * v : 0.0;
  }
};

// F(sqrt(x2)) of the infinite segment (scalis_kernel.hpp), and dF / d(x2).
const double kProfile = kSegNorm * (32.0 / 35.0) / (kSupport2 * kSupport2 * kSupport2);
double profile(double x2, double* d_dx2) {
  const double m = kSupport2 - x2;
  if (m <= 0.0) {
    if (d_dx2) *d_dx2 = 0.0;
    return 0.0;
  }
  const double m25 = m * m * std::sqrt(m);
  if (d_dx2) *d_dx2 = -3.5 * kProfile * m25;
  return kProfile * m25 * m;
}

// Unweighted cap value at (t, q); with grad, adds dC/dt and dC/dq to dt, dq.
double cap_value(double t, double q, double* dt, double* dq) {
  CapTerms c;
  c.A = 1.0 - q / kSupport2;
  if (c.A <= 0.0) return 0.0;
  c.a = kSupport * std::sqrt(c.A);
  if (t <= -c.a) return 0.0;
  if (t <= 0.0) {
    // Inside: the field of the missing half-line beyond E.
    if (dt) {
      *dt += kSegNorm * c.k(t);
      *dq += kSegNorm * (-3.0 / kSupport2) * (c.h(t) + c.h(c.a));
    }
    return kSegNorm * (c.g(t) + c.g(c.a));
  }
  // Beyond E: the sphere's profile minus the half-line's own field.
  const double x2 = t * t + q;
  double dprof = 0.0;
  const double target = profile(x2, dt ? &dprof : nullptr);
  const double s0 = std::min(t, c.a);
  if (dt) {
    // d(x2)/dt = 2t, d(x2)/dq = 1.
    *dt += dprof * 2.0 * t + (t < c.a ? kSegNorm * c.k(t) : 0.0);
    *dq += dprof + kSegNorm * (3.0 / kSupport2) * (c.h(c.a) - c.h(s0));
  }
  return target - kSegNorm * (c.g(c.a) - c.g(s0));
}

// Range of the unweighted cap over the ball of radius `reach` (scaled) around (t, q):
// the profile falls with the distance to the half-line, the half-line's field with t and
// with the distance from the axis; the bounds combine the extremes of each term.
void cap_range(double t, double q, double reach, double& lo, double& hi) {
  const double rho = std::sqrt(std::max(q, 0.0));
  const double d = t > 0.0 ? std::sqrt(t * t + q) : rho;
  const double dn = std::max(0.0, d - reach), df = d + reach;
  const double tmax = profile(dn * dn, nullptr), tmin = profile(df * df, nullptr);
  auto half_line = [](double tt, double rr) {
    CapTerms c;
    c.A = 1.0 - rr * rr / kSupport2;
    if (c.A <= 0.0) return 0.0;
    c.a = kSupport * std::sqrt(c.A);
    if (tt >= c.a) return 0.0;
    return kSegNorm * (c.g(c.a) - c.g(std::max(tt, -c.a)));
  };
  const double smax = half_line(t - reach, std::max(0.0, rho - reach));
  const double smin = half_line(t + reach, rho + reach);
  // The cap is never negative (inside it is the missing half-line's field; beyond the end
  // the half-line is farther from p than a line at distance |p - E| would be, so its field
  // is below half that line's), and never above the profile's extreme.
  lo = std::max(0.0, tmin - smax);
  hi = std::max(0.0, tmax - smin);
}

}  // namespace

Primitive Primitive::make_cap(const glm::vec3& end, const glm::vec3& outward, float r, float weight) {
  Primitive p;
  p.kind = Kind::cap;
  p.a = glm::dvec3(end);
  p.u = glm::normalize(glm::dvec3(outward));
  p.ra = r;
  p.weight = weight;
  const glm::vec3 back = glm::vec3(p.a - p.u * (kSupport * double(r)));
  const glm::vec3 e(float(kSupport * r));
  p.box = AABB{glm::min(end, back) - e, glm::max(end, back) + e};
  p.box = p.box.expanded(box_slack(p.box));
  return p;
}

Primitive Primitive::make_point(const glm::vec3& c, float r, float weight) {
  Primitive p;
  p.kind = Kind::point;
  p.a = glm::dvec3(c);
  p.ra = r;
  p.weight = weight;
  const glm::vec3 e(float(kSupport * r));
  p.box = AABB{c - e, c + e};
  p.box = p.box.expanded(box_slack(p.box));
  return p;
}

Primitive Primitive::make_segment(const glm::vec3& a, const glm::vec3& b, float ra, float rb,
                                  float weight) {
  const glm::dvec3 da(a), db(b);
  const double len = glm::length(db - da);
  if (!(len > 1e-6 * std::max(ra, rb))) return make_point(0.5f * (a + b), std::max(ra, rb), weight);
  Primitive p;
  p.kind = Kind::segment;
  p.a = da;
  p.u = (db - da) / len;
  p.length = len;
  p.ra = ra;
  p.slope = (double(rb) - double(ra)) / len;
  p.weight = weight;
  p.support_slope = kSupport * p.slope;
  p.window_a = 1.0 - p.support_slope * p.support_slope;
  p.inv_window_a = std::abs(p.window_a) < 1e-12 ? 0.0 : 1.0 / p.window_a;
  // The support is a union of balls whose centre and radius are linear in t: its extent
  // along every axis is reached at an end.
  const glm::vec3 ea(float(kSupport * ra)), eb(float(kSupport * rb));
  p.box = AABB{glm::min(a - ea, b - eb), glm::max(a + ea, b + eb)};
  p.box = p.box.expanded(box_slack(p.box));
  return p;
}

double primitive_value(const Primitive& s, const glm::dvec3& p) {
  const glm::dvec3 w = p - s.a;
  const double w2 = glm::dot(w, w);
  if (s.kind == Primitive::Kind::point) {
    return s.weight * kPointNorm * scalis::kernel(w2 / (s.ra * s.ra));
  }
  if (s.kind == Primitive::Kind::cap) {
    const double inv_r = 1.0 / s.ra;
    const double t = glm::dot(w, s.u) * inv_r;
    const double q = std::max(0.0, w2 * inv_r * inv_r - t * t);
    return s.weight * cap_value(t, q, nullptr, nullptr);
  }
  const double pw = glm::dot(w, s.u);
  const Window win = support_window(s, pw, w2, 0.0);
  if (win.empty()) return 0.0;
  double sum = 0.0;
  integrate(s, win, [&](double t, double wq) {
    const double inv_r = 1.0 / (s.ra + s.slope * t);
    const double d2 = w2 - 2.0 * t * pw + t * t;
    sum += wq * scalis::kernel(d2 * (inv_r * inv_r)) * inv_r;
  });
  return s.weight * kSegNorm * sum;
}

double primitive_value_gradient(const Primitive& s, const glm::dvec3& p, glm::dvec3& grad) {
  const glm::dvec3 w = p - s.a;
  const double w2 = glm::dot(w, w);
  if (s.kind == Primitive::Kind::point) {
    const double inv_r2 = 1.0 / (s.ra * s.ra);
    const double y = w2 * inv_r2;
    grad += (s.weight * kPointNorm * scalis::kernel_dy(y) * 2.0 * inv_r2) * w;
    return s.weight * kPointNorm * scalis::kernel(y);
  }
  if (s.kind == Primitive::Kind::cap) {
    const double inv_r = 1.0 / s.ra;
    const glm::dvec3 wn = w * inv_r;
    const double t = glm::dot(wn, s.u);
    const double q = std::max(0.0, glm::dot(wn, wn) - t * t);
    double dt = 0.0, dq = 0.0;
    const double v = cap_value(t, q, &dt, &dq);
    // dt/dp = u / r, dq/dp = 2 (wn - t u) / r.
    grad += (s.weight * inv_r) * (dt * s.u + 2.0 * dq * (wn - t * s.u));
    return s.weight * v;
  }
  const double pw = glm::dot(w, s.u);
  const Window win = support_window(s, pw, w2, 0.0);
  if (win.empty()) return 0.0;
  double sum = 0.0;
  glm::dvec3 g(0.0);
  integrate(s, win, [&](double t, double wq) {
    const double inv_r = 1.0 / (s.ra + s.slope * t);
    const double inv_r2 = inv_r * inv_r;
    const double d2 = w2 - 2.0 * t * pw + t * t;
    const double y = d2 * inv_r2;
    sum += wq * scalis::kernel(y) * inv_r;
    // d/dp g(|p - s|^2 / r^2) / r = g'(y) 2 (p - s) / r^3
    g += (wq * scalis::kernel_dy(y) * 2.0 * inv_r2 * inv_r) * (w - t * s.u);
  });
  grad += (s.weight * kSegNorm) * g;
  return s.weight * kSegNorm * sum;
}

namespace {

// Squared nearest and farthest distances from q to the box [lo, hi].
inline void box_distances2(const glm::dvec3& q, const glm::dvec3& lo, const glm::dvec3& hi, double& near2,
                           double& far2) {
  near2 = 0.0;
  far2 = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double below = lo[k] - q[k], above = q[k] - hi[k];  // at most one is positive
    const double gap = below > 0.0 ? below : (above > 0.0 ? above : 0.0);
    const double span = below > above ? -above : -below;     // to the farther face
    near2 += gap * gap;
    far2 += span * span;
  }
}

}  // namespace

void primitive_bounds(const Primitive& s, const glm::dvec3& box_lo, const glm::dvec3& box_hi, double& lo,
                      double& hi) {
  double kmin = 0.0, kmax = 0.0;
  if (s.kind == Primitive::Kind::point) {
    double near2, far2;
    box_distances2(s.a, box_lo, box_hi, near2, far2);
    const double inv_r2 = 1.0 / (s.ra * s.ra);
    kmax = kPointNorm * scalis::kernel(near2 * inv_r2);
    kmin = kPointNorm * scalis::kernel(far2 * inv_r2);
  } else if (s.kind == Primitive::Kind::cap) {
    // Over the box's circumscribed ball, as the segment below.
    const glm::dvec3 w = 0.5 * (box_lo + box_hi) - s.a;
    const double reach = 0.5 * glm::length(box_hi - box_lo);
    const double w2 = glm::dot(w, w);
    const double inv_r = 1.0 / s.ra;
    const double t = glm::dot(w, s.u) * inv_r;
    const double q = std::max(0.0, w2 * inv_r * inv_r - t * t);
    cap_range(t, q, reach * inv_r, kmin, kmax);
  } else {
    // The part of the axis that reaches the box's circumscribed ball (a superset of what
    // reaches the box).
    const glm::dvec3 centre = 0.5 * (box_lo + box_hi);
    const double reach = 0.5 * glm::length(box_hi - box_lo);
    const glm::dvec3 w = centre - s.a;
    const double w2 = glm::dot(w, w);
    const double pw = glm::dot(w, s.u);
    const Window win = support_window(s, pw, w2, reach / kSupport);
    if (win.empty()) return;
    double smin = 0.0, smax = 0.0;
    integrate(s, win, [&](double t, double wq) {
      const double inv_r = 1.0 / (s.ra + s.slope * t);
      const double inv_r2 = inv_r * inv_r;
      double near2, far2;
      box_distances2(s.a + t * s.u, box_lo, box_hi, near2, far2);
      smax += wq * scalis::kernel(near2 * inv_r2) * inv_r;
      smin += wq * scalis::kernel(far2 * inv_r2) * inv_r;
    });
    kmax = kSegNorm * smax;
    kmin = kSegNorm * smin;
  }
  if (s.weight >= 0.0) {
    lo += s.weight * kmin;
    hi += s.weight * kmax;
  } else {
    lo += s.weight * kmax;
    hi += s.weight * kmin;
  }
}

}  // namespace bs
