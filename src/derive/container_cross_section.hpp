#pragma once
// The skeleton of a container's cross-section in one plane, for the container synthesis
// (synth/container_distribution.hpp, derive/fill_service.hpp): what the field's inside
// (value > scalis::kIso) looks like at z = 0 of a frame, as a flat skeleton graph with
// radii.
//
// Why not the skeletons the container was painted as: they are the painted REGION's,
// and the field sums their primitives. Two strokes laid side by side, just touching, make
// a region with a crease down its middle whose medial axis is a ladder (two rails and
// rungs), while the field blends them into one round band with one axis; a branch painted
// in front of another is a skeleton in another plane, while its section in this one is a
// band of its own. The section is what the rows have to fit.
//
// Steps.
//   1. Raster: cell centres of a grid over lo..hi (x, y of the frame) at `cell`, inside
//      where the field's value is > iso and finite, with an empty border cell all round;
//      the cell grows so the grid stays within kCrossSectionMaxCells.
//   2. sketch's grid_to_skeleton (distance transform, homotopic medial axis, spur pruning,
//      simplification; raster-only radii), its Douglas-Peucker chords within
//      kCrossSectionChordTolerance x the radius (0.25 cell at least) instead of 0.15: a
//      bend's chords cut its axis by that much, which puts a row of cells along the axis
//      on both sides of the skeleton.
//   3. Centring on the field: the thinning puts a band whose axis falls between two rows
//      of cells on a one-cell zigzag between them, straightens a gentle bend into a pixel
//      diagonal, and raster radii are off by up to ~0.65 cell. So every segment is first
//      split into pieces at most its mean radius long, then every vertex of degree 2
//      moves to the midpoint of the field's iso crossings along the perpendicular to its
//      neighbours' chord (a march of 12 steps within two radii, then 10 halvings) and takes half their distance as its radius - unless that differs from its
//      radius by more than kCrossSectionMaxRadiusChange (not a band cross-section: near a junction, in
//      a cap), when it stays (the same rule as shape_geometry.hpp's axis centring against
//      the painted stamps).
//   4. Then each chain of degree-2 vertices is simplified again (Douglas-Peucker on
//      position and radius, within kCrossSectionCollinear x the radius): a straight
//      stretch is one segment, a bend or a widening keeps what it needs.
// Units: the frame's (world). Empty skeleton for empty or non-finite bounds; nullopt when
// `control` is cancelled (checked per raster row and inside the skeletonisation).
#include <optional>

#include <glm/vec3.hpp>

#include "core/job_control.hpp"
#include "implicit/field.hpp"
#include "sketch/skeleton_2d.hpp"

namespace bs {

struct CrossSectionFrame {
  glm::vec3 origin{0.0f}, x{1, 0, 0}, y{0, 1, 0};  // orthonormal x, y
  glm::vec3 to_world(float u, float v) const { return origin + u * x + v * y; }
};

inline constexpr int kCrossSectionMaxCells = 512 * 512;
inline constexpr float kCrossSectionMaxRadiusChange = 0.2f;
inline constexpr float kCrossSectionCollinear = 0.05f;
inline constexpr float kCrossSectionChordTolerance = 0.03f;

std::optional<Skeleton2D> cross_section_skeleton(const Field& field, const CrossSectionFrame& frame, glm::vec3 lo,
                                                 glm::vec3 hi, float cell, const JobControl& control);

}  // namespace bs
