#pragma once
// Painted holes kept open. The fields of the sides of a hole add up across it (a SCALIS
// primitive reaches 3 r): a ring whose hole is about as wide as its band fills in (a solid
// disc), a wider hole comes out ~25% smaller than painted, and a hole through a broad
// plate is a shaft that the plate's thick parts close above and below the plane. Each
// hole of a part's region (Skeleton2D::holes from region_to_skeleton: the hole's own medial
// axis, radii = distance to the painted boundary around it) is dug out with negative
// primitives, fitted to it:
//   - stations along the hole's axis, at most kHoleStationSpacing hole radii apart (its
//     vertices, and points along its segments), and beside each, half a hole radius off
//     the axis with half its radius (across it; around a free end also ahead and at 45
//     degrees; all around a lone point), so the weights can vary across the hole too;
//     spaced wider along the segments when there would be more than kMaxHoleStations;
//   - at each station a shaft: a segment along the part's plane normal, of the station's
//     hole radius, capped at both ends (a capsule: its field is its weight at one hole
//     radius from its axis and fades within two more), reaching on either side as far as
//     the field so far stays above the iso-value on that normal (at least half a hole
//     radius), so the hole is open through the whole thickness of the shape around it;
//   - one weight per station, >= 0, by least squares with a smoothness term between
//     neighbouring stations: over the hole's painted boundary, sampled from every station
//     in kHoleSampleRays directions (the first painted point within kHoleSampleReach hole
//     radii), the field so far less the shafts' field should be the iso-value.
// So in the painting plane the hole's boundary lies on the surface (within 1% on rings,
// 3% on a plate, 5% on a vessel window: tests/derive/shape_fidelity_test.cpp); above and
// below the plane the hole widens as the shape's own surface curves away. Negative
// primitives also dig into whatever else of the same shape passes through the hole.
#include "implicit/field.hpp"
#include "model/shape.hpp"
#include "sketch/skeleton_2d.hpp"

namespace bs {

inline constexpr float kHoleStationSpacing = 0.5f;
inline constexpr int kMaxHoleStations = 64;
inline constexpr int kHoleSampleRays = 16;
inline constexpr float kHoleSampleReach = 3.0f;
// Smoothness weight, relative to the mean diagonal of the least-squares system.
inline constexpr double kHoleSmoothing = 0.05;

// Adds the negative primitives of one hole of `part` (its skeleton, in plane units) to
// `field`, which holds the shape's field so far (this part's positive primitives
// included). Adds nothing where the field has no excess on the hole's boundary.
void add_hole_primitives(Field& field, const Skeleton2D& hole, const ShapePart& part);

}  // namespace bs
