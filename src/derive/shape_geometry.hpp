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
// Threads: when two or more parts need a skeleton, a second thread skeletonises every
// other one (parts are independent; the result is the same as on one thread). Only the
// calling thread reports progress.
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

// The polygonizer lattice spacing for a shape's field:
//   h = max(r_ref / cells_per_radius, longest extent of the field's bounds / max_cells_along)
// where r_ref is the length-weighted 10th percentile of the radii of the full-weight
// primitives (a segment weighs its length, at its smaller radius; a point its diameter;
// the weak free-end cap points are left out). Not the
// minimum: a painted stroke often ends in a tip a fraction of its radius wide (pressure
// lifting, the raster's last cells), and that one tip would otherwise set the lattice for
// the whole shape (5x the triangles for a vessel); the tip is still meshed, closed and
// manifold, only more coarsely. kCellsPerRadius = 2.8 rather than 3: with an integer
// ratio, a tube painted along a lattice line (any horizontal stroke in the default view:
// plane z = 0, axis y = const) has its surface through lattice corners, which the marching
// tetrahedra turn into slivers with unreliable face normals (measured: 60+ degrees off).
// 0 for a field with no positive primitive.
float shape_cell_size(const Field& field, float cells_per_radius = kCellsPerRadius,
                      float max_cells_along = 256.0f);

std::optional<ShapeField> build_shape_field(const Shape& shape, const JobControl& control,
                                            const ShapeField* previous = nullptr);

}  // namespace bs
