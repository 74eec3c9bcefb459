#pragma once
// One SCALIS primitive: a segment with linearly varying radius, a point (sphere), or the
// cap of a free segment end. Weight +1 adds matter, a negative weight digs a hole.
// Evaluation is in double: the mesher compares values at shared grid corners bit for
// bit, and the quadrature sums many small terms.
//
// Segment field: f(p) = w c_seg  int_{t0}^{t1} K(|p - s(t)| / r(t)) dt / r(t), where
// [t0, t1] is the part of [0, L] whose support ball (radius R r(t)) contains p, found in
// closed form (a quadratic in t). That interval is split where r varies by more than a
// factor 1.3 and each piece is integrated with 4-point Gauss-Legendre: for constant
// radius the integrand is a degree-6 polynomial, integrated exactly; for a taper the pole
// of 1/r^7 stays several piece lengths away (relative error < 1e-4 against a dense
// reference even for a 15:1 cone, see the tests).
//
// Cap (the free end E of a segment, outward direction u, end radius r). A SCALIS segment
// is normalised for an infinite one, so at a free end its field is that of a kernel window
// cut in half: the surface stops 0.45 r short of E on the axis and the tube narrows over
// the last ~2 r before it. The cap adds what turns the end into a hemisphere:
//     cap(p) = F(d(p) / r) - S(p)
// where F is the infinite segment's radial profile (scalis::infinite_segment_field),
// d(p) the distance from p to the half-line that ends at E and runs back along -u, and S
// the field of that half-line at constant radius r (closed form: the kernel is a
// polynomial in the distance squared). A segment [A, B] of constant radius with caps at
// both ends then has exactly the field F(distance to [A, B] / r): the field of [A, B] is
// S_A + S_B - (field of the whole line), and the line's terms cancel. Its surface is the
// capsule of radius r, for any length from 0 up. Tapered or bent ends get the correction
// for their end radius and last direction (close, not exact). The cap's support is the
// ball of radius 3 r around E and the cylinder of that radius 3 r back along -u; it
// depends on p / r only, so it is scale-invariant like the rest.
#include <cstdint>

#include <glm/vec3.hpp>

#include "implicit/aabb.hpp"

namespace bs {

struct Primitive {
  enum class Kind : std::uint8_t { point, segment, cap };
  Kind kind = Kind::point;
  glm::dvec3 a{0.0};     // segment start, point centre or the cap's end point E
  glm::dvec3 u{0.0};     // unit direction a -> b (segment), outward direction (cap)
  double length = 0.0;   // |b - a| (segment)
  double ra = 1.0;       // radius at a (the point's or the cap's radius)
  double slope = 0.0;    // dr/dt, so r(t) = ra + slope t
  double weight = 1.0;   // signed
  AABB box;              // support bounds
  // Set by make_segment, for the support window (primitive.cpp): kSupport * slope and
  // 1 - (kSupport * slope)^2, and 1 / that (0 when it is ~0).
  double support_slope = 0.0;
  double window_a = 1.0;
  double inv_window_a = 1.0;

  double rb() const { return ra + slope * length; }
  double min_radius() const { return kind == Kind::segment ? std::min(ra, rb()) : ra; }
  double max_radius() const { return kind == Kind::segment ? std::max(ra, rb()) : ra; }

  static Primitive make_point(const glm::vec3& c, float r, float weight);
  // a == b (within 1e-6 of the radius) becomes a point of radius max(ra, rb).
  static Primitive make_segment(const glm::vec3& a, const glm::vec3& b, float ra, float rb,
                                float weight);
  // `outward` must be non-zero (it is normalised).
  static Primitive make_cap(const glm::vec3& end, const glm::vec3& outward, float r, float weight);
};

// The weighted contribution of one primitive at p (0 outside its support).
double primitive_value(const Primitive& prim, const glm::dvec3& p);
// Value, and the weighted gradient added to `grad`.
double primitive_value_gradient(const Primitive& prim, const glm::dvec3& p, glm::dvec3& grad);
// Adds to [lo, hi] a lower and an upper bound of the weighted contribution over the box
// [box_lo, box_hi] (kernel evaluated at the nearest and the farthest distance from s(t) to
// the box). The bounds are quadratures too, not exact: callers keep a relative safety
// margin.
void primitive_bounds(const Primitive& prim, const glm::dvec3& box_lo, const glm::dvec3& box_hi, double& lo,
                      double& hi);

}  // namespace bs
