#pragma once
// Placing a committed view-space region in 3D (paper §4: "more complex shapes can be
// created by sketching parts from different viewpoints and blending them by summing their
// fields"). A region painted over an existing shape extends it, in a plane through the
// middle of that shape under it (halfway between where the view rays enter and leave it,
// but no deeper than the local skeleton radius past the entry: a branch painted out of a
// tube continues at the tube's axis, and one painted over a tube seen end on starts at its
// near end); a
// region over empty space makes a new shape in the plane through the camera's target.
//
// Input: view_region stamps in view units (u = x * aspect, v = y; edit/region_brush.hpp),
// the aspect it was painted at, the camera it was painted through, and the shapes that
// may be extended (the caller picks them, e.g. only shapes of the brush's category, so
// that a cell painted over a vessel does not merge into the vessel).
//
// 1. Samples: up to settings.max_samples paint-stamp centres, evenly by stamp index
//    (index floor(k n / m), k = 0..m-1): deterministic and spread along the strokes in
//    painting order.
// 2. Each sample casts cam.ray_through(x, y) against every target Field (mesh/ray_cast.hpp)
//    and keeps its nearest hit: the surface seen under the brush (equal distances: the
//    smaller shape id).
// 3. The target seen by the most samples wins (ties: the smaller median hit depth, then the
//    smaller id). When its sample count is at least settings.min_hit_fraction of the
//    samples (default 25%: a region that only grazes a shape's silhouette, or mostly lies
//    beside it, makes a new shape), the region extends it and the plane depth is the
//    median, over its hits, of the depth along cam.forward() halfway between the hit and
//    where that ray leaves the shape again, or one local skeleton radius past the hit if
//    that is nearer; otherwise a new shape with depth =
//    cam.distance (the plane through cam.target). (It was the surface's depth: a vessel
//    extended pass by pass then stepped toward the camera by a radius per pass.)
// 4. Plane frame: origin = eye + forward * depth, x_axis = cam.right(), y_axis = -cam.up().
//    Every stamp, paint and erase, in order: centre = where its view ray meets the plane,
//    in plane coordinates; radius * world_per_view_height(depth). The plane is
//    perpendicular to the view axis, so the view -> plane map is a similarity (uniform
//    scale world_per_view_height(depth) about the view centre): centres AND radii are
//    exact everywhere on the plane, not only at its centre. What perspective does change
//    is the 3D result seen off-axis: a sphere away from the view centre projects to a
//    slightly wider ellipse than the disc painted there.
//
// The camera is used with aspect = the region's aspect (when finite and > 0), so a region
// committed just before a resize still lands where it was painted.
//
// Outcomes: an empty region (no paint stamp) gives a new-shape placement with an empty
// part region; stamps that do not map to a finite plane point are dropped by BrushRegion.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

#include "implicit/field.hpp"
#include "model/camera.hpp"
#include "model/shape.hpp"
#include "sketch/brush_region.hpp"

namespace bs {

struct PlacementTarget {
  std::uint32_t shape_id = 0;
  const Field* field = nullptr;  // null or empty: never hit
};

struct PlacementSettings {
  std::size_t max_samples = 64;
  float min_hit_fraction = 0.25f;
};

struct Placement {
  std::optional<std::uint32_t> extend_shape_id;  // none: make a new shape
  ShapePart part;
  float depth = 0.0f;         // plane depth along cam.forward() from the eye
  std::size_t samples = 0;    // rays cast
  std::size_t hits = 0;       // of those, hits on the chosen shape
};

Placement place_region(const BrushRegion& view_region, float aspect, const Camera& cam,
                       std::span<const PlacementTarget> shapes,
                       const PlacementSettings& settings = {});

}  // namespace bs
