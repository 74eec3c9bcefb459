#pragma once
// The skeleton a flow runs along in a painted container (anim/flow_skeleton.hpp), from the
// shape's field as derive/shape_geometry.hpp built it: one piece per painted part - its
// skeleton's points in world space (PartGeometry::points), its radii and segments - joined
// into one graph where a part's free end lies inside another part's tube (join_pieces), so
// a vessel painted in several passes or from several views carries one flow.
//
// Here in edit because it is the one place that sees both derive (ShapeField) and anim
// (FlowSkeleton), which sit side by side in the layer order; the story scene calls it.
//
// A part with an empty skeleton (erased, degenerate) adds nothing. The holes of a part's
// region are not part of its axis and are left out. An imported mesh has no ShapeField and
// so no flow skeleton.
#include "anim/flow_skeleton.hpp"
#include "derive/shape_geometry.hpp"

namespace bs {

anim::FlowSkeleton shape_flow_skeleton(const ShapeField& shape, anim::SkeletonReport* report = nullptr);

}  // namespace bs
