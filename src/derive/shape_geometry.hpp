#pragma once
// A shape's implicit field from its painted parts (paper §4): each part's region becomes a
// flat skeleton with radii (sketch/region_to_skeleton.hpp) in its own plane, is put into
// 3D through the part's PlaneFrame, and adds its SCALIS primitives to the shape's Field;
// all parts sum into one field, so parts painted from different viewpoints blend.
//
// Skeleton settings fitted to the part (all rules are in cells, so independent of the
// world unit and of the region's size on screen):
//   - raster: kTargetCellsAcross cells along the smaller extent of the region's bounds,
//     and at least kCellsPerThinRadius cells per radius of the THIN end of the painted
//     stamps (their 10th percentile radius, not the median region_raster uses by itself),
//     so a thin branch beside a thick trunk is resolved as finely as a lone thin stroke;
//     region_raster's cell and side caps (512^2 cells) bound the cost of huge regions;
//   - everything else at region_to_skeleton's defaults (exact radii from the stamps, spur
//     pruning at 0.8 of the junction radius, simplification in cells).
// Fitting (after region_to_skeleton): the skeleton is centred on the painted band, its
// chords split where they sag off a curved band, and its vertices moved outward against
// the SCALIS sum's pull toward the concave side (derive/part_skeleton.hpp).
//
// Placement in 3D: point p (plane coords) -> frame.to_world(p); radii unchanged (the plane
// coordinates are world units). Segments become segment primitives; a point used by no
// segment becomes a point primitive (a sphere: a painted dot or round blob).
//
// Free-end caps. A SCALIS segment is normalised for an infinite one: at a free end the
// field integrates only half a kernel, so the surface would stop 0.455 r inside the end
// and the tube narrow over its last two radii. Each free end (skeleton point of degree 1)
// gets a cap primitive (implicit/primitive.hpp) for its end radius and the direction of
// its segment, which makes a constant-radius segment exactly a capsule whatever its
// length (a short dab included). region_to_skeleton puts the end where the maximal disc
// touches the painted cap, so the hemisphere reaches the painted tip.
//
// Holes: each hole of a part's region gets negative primitives fitted so that its
// painted boundary is on the surface (derive/hole_field.hpp).
//
// Reuse: with `previous` (the ShapeField built for an earlier revision of the same shape),
// a part whose input (frame and stamps) is unchanged, bit for bit, at the same index
// keeps its skeleton instead of re-skeletonising it. The result is identical either way.
//
// Threads: with a pool, the parts that need a skeleton are skeletonised on parallel_for
// (core/parallel_for.hpp; the calling thread takes part). Parts are independent and each
// lands at its own index, so the result is the same on any number of threads; without a
// pool everything runs on the calling thread. Only the calling thread reports progress.
//
// Outputs: ShapeField.field (all parts), and per part its skeleton (plane coordinates and
// world points), its primitive range in field.primitives() (add order: part by part) and
// the union of its primitives' support boxes. A part whose region is empty, fully erased
// or degenerate yields an empty skeleton and no primitive (count 0, empty bounds).
// std::nullopt when `control` is cancelled (checked between parts and inside the
// skeletonisation).
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "core/job_control.hpp"
#include "core/parallel_for.hpp"
#include "implicit/aabb.hpp"
#include "implicit/field.hpp"
#include "model/shape.hpp"
#include "sketch/region_to_skeleton.hpp"
#include "sketch/skeleton_2d.hpp"

namespace bs {

struct PartGeometry {
  ShapePart source;               // the input it was built from (for reuse)
  Skeleton2D skeleton;            // plane coordinates (world units)
  std::vector<glm::vec3> points;  // skeleton.points in world space
  std::uint32_t first_primitive = 0;
  std::uint32_t primitive_count = 0;
  AABB bounds;  // union of this part's primitive support boxes
};

struct ShapeField {
  Field field;
  std::vector<PartGeometry> parts;  // one per Shape::parts entry, same order
};

inline constexpr int kTargetCellsAcross = 96;
inline constexpr float kCellsPerRadius = 2.8f;
inline constexpr float kCellsPerThinRadius = 8.0f;

// The settings build_shape_field uses for one part (exposed for tools and tests).
RegionToSkeletonSettings skeleton_settings_for(const BrushRegion& region, const JobControl& control);

bool same_part(const ShapePart& a, const ShapePart& b);

// The polygonizer lattice spacing for a shape's field, from two bounds:
//   - radius: r_ref / cells_per_radius, where r_ref (reference_radius) is the
//     length-weighted 10th percentile of the radii of the full-weight primitives (a
//     segment weighs its length, at its smaller radius; a point its diameter; the weak
//     free-end cap points are left out). Not the minimum: a painted stroke often ends in a
//     tip a fraction of its radius wide (pressure lifting, the raster's last cells), and
//     that one tip would otherwise set the lattice for the whole shape (5x the triangles
//     for a vessel); the tip is still meshed, closed and manifold, only more coarsely.
//     kCellsPerRadius = 2.8 rather than 3: with an integer ratio, a tube painted along a
//     lattice line (any horizontal stroke in the default view: plane z = 0, axis y =
//     const) has its surface through lattice corners, where the cubes make slivers with
//     unreliable face normals;
//   - pixels (when pixel_size > 0, the world size of a pixel where the shape is seen):
//     sqrt(silhouette_px / kFacetDepth * r_ref * pixel_size). A facet between vertices on
//     a surface of curvature radius R lies up to kFacetDepth h^2 / R inside it (measured
//     on painted plates, bands and strokes at 1280x800: 0.2 to 0.29 h^2 / R at the
//     silhouette), so this keeps the silhouette within silhouette_px pixels of the exact
//     one. The radius bound alone gives a broad region (a plate painted over half the
//     view, r ~ 180 px) cells of 64 px: 500 triangles, facets 6 px deep on its outline;
//     this bound gives it 22 px cells, 4,300 triangles, 0.6 px. It is the finer of the
//     two for shapes wider than ~20 px in radius at that view.
// and never finer than the field's longest extent / max_cells_along (bounds the cost of a
// huge shape; the polygonizer's own 512-per-axis cap stays a backstop). 0 for a field
// with no positive primitive.
inline constexpr float kSilhouettePx = 0.8f;
inline constexpr float kFacetDepth = 0.3f;

struct LatticeRule {
  float cells_per_radius = kCellsPerRadius;
  float max_cells_along = 256.0f;
  float silhouette_px = kSilhouettePx;
};

float reference_radius(const Field& field);
float shape_cell_size(const Field& field, float pixel_size = 0.0f, const LatticeRule& rule = {});
// The pixel bound above alone (0 when either input is not positive).
float pixel_cell_size(float radius, float pixel_size, float silhouette_px = kSilhouettePx);

// The view a shape was painted in, as the world size of one of its pixels in the plane of
// its parts, at the reference view height of kReferenceViewHeightPx pixels (the app's
// 1280x800 window); the smallest over the parts (the most zoomed-in painting sets the
// detail). From ShapePart::view_height where recorded; else recovered from the part's
// stamps, whose radius in view heights is the brush's, kBrushRadiusViewHeights at full
// pressure (edit/tools/brush_tool.hpp: BrushTool::kDefaultBaseRadius; a test keeps the
// two equal), so the largest paint stamp gives the view height in world units. A lighter
// touch only makes that estimate smaller, i.e. the mesh finer than needed (a pen held at
// 0.75 pressure: cells 0.9x, 1.2x the triangles), never coarser. 0 when no part has
// either.
inline constexpr float kReferenceViewHeightPx = 800.0f;
inline constexpr float kBrushRadiusViewHeights = 0.03f;
float painting_pixel_size(const Shape& shape);

std::optional<ShapeField> build_shape_field(const Shape& shape, const JobControl& control,
                                            const ShapeField* previous = nullptr, JobPool* pool = nullptr);

}  // namespace bs
