#pragma once
// One SCALIS primitive: a segment with linearly varying radius, or a point (sphere).
// Weight +1 adds matter, a negative weight digs a hole. Evaluation is in double: the
// mesher compares values at shared grid corners bit for bit, and the quadrature sums
// many small terms.
//
// Segment field: f(p) = w c_seg  int_{t0}^{t1} K(|p - s(t)| / r(t)) dt / r(t), where
// [t0, t1] is the part of [0, L] whose support ball (radius R r(t)) contains p, found in
// closed form (a quadratic in t). That interval is split where r varies by more than a
// factor 1.3 and each piece is integrated with 4-point Gauss-Legendre: for constant
// radius the integrand is a degree-6 polynomial, integrated exactly; for a taper the pole
// of 1/r^7 stays several piece lengths away (relative error < 1e-4 against a dense
// reference even for a 15:1 cone, see the tests).
#include <cstdint>

#include <glm/vec3.hpp>

#include "implicit/aabb.hpp"

namespace bs {

struct Primitive {
  enum class Kind : std::uint8_t { point, segment };
  Kind kind = Kind::point;
  glm::dvec3 a{0.0};     // segment start or point centre
  glm::dvec3 u{0.0};     // unit direction a -> b (segment)
  double length = 0.0;   // |b - a| (segment)
  double ra = 1.0;       // radius at a (the point's radius)
  double slope = 0.0;    // dr/dt, so r(t) = ra + slope t
  double weight = 1.0;   // signed
  AABB box;              // support bounds
  // Set by make_segment, for the support window (primitive.cpp): kSupport * slope and
  // 1 - (kSupport * slope)^2, and 1 / that (0 when it is ~0).
  double support_slope = 0.0;
  double window_a = 1.0;
  double inv_window_a = 1.0;

  double rb() const { return ra + slope * length; }
  double min_radius() const { return kind == Kind::point ? ra : std::min(ra, rb()); }
  double max_radius() const { return kind == Kind::point ? ra : std::max(ra, rb()); }

  static Primitive make_point(const glm::vec3& c, float r, float weight);
  // a == b (within 1e-6 of the radius) becomes a point of radius max(ra, rb).
  static Primitive make_segment(const glm::vec3& a, const glm::vec3& b, float ra, float rb,
                                float weight);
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
