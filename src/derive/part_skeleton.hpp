#pragma once
// A painted part's flat skeleton (sketch/region_to_skeleton.hpp) fitted to the painted
// stamps before it becomes SCALIS primitives (shape_geometry.hpp). Three steps, each
// against the stamps themselves (last stamp wins, brush_region.hpp), in plane units:
//
// 1. Centring. The skeleton's vertices sit on raster cell centres, up to ~0.6 cell off
//    the true axis (7% of r at 8 cells per radius), and region_to_skeleton refines radii
//    and free ends but not interior positions; a tube then bulges on one side by that much
//    (measured: up to 6% on diagonal bands). So every vertex of degree 2 moves to the
//    midpoint of the two boundary crossings along the perpendicular to its branch (chord
//    of its two neighbours), found by bisection, and takes half their distance as its
//    radius - unless that half-width differs from its radius by more than
//    kCentreMaxRadiusChange (not a band cross-section: near a junction, in a cap), when it
//    stays as it was. Junctions and free ends are left to region_to_skeleton.
// 2. Chord sag. The graph's simplification keeps a vertex where the raster axis leaves
//    the chord by more than max(0.75 cell, 0.15 r): on a curved band a chord then runs
//    up to 0.15 r inside the painted axis at its middle (the staircase of the raster
//    forbids a finer tolerance there). Each segment whose midpoint is a band
//    cross-section (as in 1) lying more than kChordSagRadii * r off the painted axis is
//    split there, at the centred point, until no chord sags more (or a piece is shorter
//    than kMinSplitRadii * r).
// 3. Curvature. A convolution surface is fatter on the concave side of a curved skeleton:
//    seen from a point at distance n from an arc of curvature k, the arc's kernel window
//    is stretched by 1 / sqrt(1 - k n), so at the inner surface (n = +r) the field is
//    1 + k r / 2 and at the outer one 1 - k r / 2 to first order. With the SCALIS profile's
//    slope |F'(1)| (scalis_kernel.hpp) both surfaces move toward the centre of curvature by
//    k r^2 / (2 |F'(1)|) = 4/7 k r^2 (measured on rings of skeleton radius 5 r to 20 r:
//    within 5% of that; 0.22 r at 3 r against 0.19 r predicted), while the width stays.
//    So each centred vertex of degree 2 moves that far outward, the curvature taken from
//    the circle through it and the points about r along the skeleton on either side, and
//    capped at k r = kMaxCurvatureRadius (tighter bends are not first order: a band
//    folded that tightly meets itself, which is the holes' business, see
//    shape_geometry.hpp).
#include "sketch/brush_region.hpp"
#include "sketch/skeleton_2d.hpp"

namespace bs {

inline constexpr float kCentreMaxRadiusChange = 0.2f;
inline constexpr float kChordSagRadii = 0.05f;
inline constexpr float kMinSplitRadii = 0.5f;
inline constexpr float kMaxCurvatureRadius = 1.0f / 3.0f;

void fit_part_skeleton(Skeleton2D& skeleton, const BrushRegion& region);

// The painted region near a point, for boundary searches: the stamps (in painting order)
// that can cover points within `reach` of `centre`.
class LocalRegion {
public:
  LocalRegion(const BrushRegion& region, glm::vec2 centre, float reach);
  bool inside(glm::vec2 q) const;
  // Distance from p (inside) along unit dir to the boundary, searched up to the reach
  // given at construction (less the distance from p to the centre); < 0 when still
  // inside there.
  float boundary(glm::vec2 p, glm::vec2 dir, float reach) const;
  // From p (outside) along unit dir, the distance to the first painted point within
  // `reach`, or < 0 (searched in steps of reach / 64, then bisected).
  float first_inside(glm::vec2 p, glm::vec2 dir, float reach) const;

private:
  std::vector<BrushStamp> m_stamps;
};

}  // namespace bs
