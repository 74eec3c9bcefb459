#pragma once
// Painted region -> flat skeleton with radii, the 2D half of sketch-based implicit
// modelling (paper §4, after Matisse / Scalix): rasterise (region_raster.hpp), exact
// distance transform (distance_transform.hpp), homotopic medial axis (medial_axis.hpp),
// graph, pruning and simplification (skeleton_graph.hpp), then back to the caller's unit.
//
// Radii. The EDT measures to the nearest outside cell CENTRE, which lies 0 to 1 cell
// beyond the true boundary depending on how the boundary crosses the lattice, and a
// skeleton cell lies up to ~0.7 cell off the true axis; both would cost up to ~6% at 8
// cells per radius. So (exact_radii, the default) the painted stamps themselves are
// queried (bucketed point-in-region test, same last-stamp-wins rule as the raster):
//   - every skeleton cell: boundary crossing by bisection along the ray to its nearest
//     outside cell; on a ridge (a neighbour's nearest outside cell lies across it) the
//     mean of the crossings on both sides, which does not depend on where in its cell
//     the true axis runs;
//   - cells near free ends, then every kept vertex (so the radius smoothing of
//     skeleton_graph.hpp only guides the simplification): the same with each crossing
//     minimised over a fan of rays (the nearest outside cell can be ~27 degrees off the
//     boundary normal);
//   - point primitives and free ends: moved sub-cell to the centre of the maximal disc
//     (refine_point in region_to_skeleton.cpp), so a dot gets its radius and a
//     stroke's end + radius reaches its painted tip.
// Measured on discs (radius 0.5..3 units) and bands of random direction at 48 and 96
// target cells: radius error within -0.16..+0.07 cell (2% at the minimum 8 cells per
// radius), discs within 0.001 cell. Without exact_radii (and in grid_to_skeleton, which
// has only the raster) a crossing is taken grid_boundary_offset_cells before the outside
// cell centre: mean errors within 0.25 cell, worst cases ~0.65 cell.
// Free ends are where the maximal disc touches the cap (skeleton_graph.hpp: trimming,
// then refine_point, which also walks an end the thinning stopped short of out to the cap
// centre), so a segment with that end radius closes the stroke with a hemispherical cap.
//
// Holes (region_holes.hpp): after rasterising, a hole narrower than min_hole_fraction of
// the band around it is filled as a gap between strokes (the sub-cell radius queries then
// count it as paint too); every other hole is skeletonised on its own from the raster
// and returned in Skeleton2D::holes, in the caller's unit, while the region's skeleton
// loops around it.
//
// Outcomes: std::nullopt when settings.control is cancelled (checked between stages and
// inside the thinning); an empty Skeleton2D (no points, component_count 0) when the
// region is empty, entirely erased or clipped away. A region of one cell, or any blob
// with no significant branch, gives one point (a point primitive).
//
// Cost (measured: Release, thread CPU time, min of 31 runs, on the 2-core dev VM while
// it was loaded): an arched band on a 258 x 130 grid 1.6 ms (1.2 ms without
// exact_radii); a two-branch vessel with pressure, 237 x 152, 2.0 ms; worst case, a
// complex blob of 300 stamps with holes at the 512 x 512 cap, 19 ms. Buffers are kept
// per thread between calls (re-entrant calls from a progress callback get their own).
#include <optional>

#include "core/job_control.hpp"
#include "sketch/brush_region.hpp"
#include "sketch/medial_axis.hpp"
#include "sketch/region_raster.hpp"
#include "sketch/skeleton_2d.hpp"
#include "sketch/skeleton_graph.hpp"

namespace bs {

struct RegionToSkeletonSettings {
  RegionRasterSettings raster;
  float ridge_gap = 1.0f;  // medial_axis.hpp
  // Radii from the painted stamps themselves (sub-cell boundary by bisection) rather
  // than from the raster alone.
  bool exact_radii = true;
  // Raster-only boundary estimate (see above), and a constant added to one-sided
  // radii (0: the exact crossing needs none; kept for tuning the raster-only path).
  float grid_boundary_offset_cells = 0.25f;
  float one_sided_offset_cells = 0.0f;
  SkeletonGraphSettings graph;  // prune fraction, simplification tolerances, in cells
  // Holes narrower than this fraction of the band around them are filled as gaps between
  // strokes (region_holes.hpp); the others get a skeleton each in Skeleton2D::holes.
  float min_hole_fraction = 0.25f;
  JobControl control;
};

std::optional<Skeleton2D> region_to_skeleton(const BrushRegion& region,
                                             const RegionToSkeletonSettings& settings);

// The same from an already rasterised grid (tests, tools). Units: the grid's.
std::optional<Skeleton2D> grid_to_skeleton(const RegionGrid& grid,
                                           const RegionToSkeletonSettings& settings);

}  // namespace bs
