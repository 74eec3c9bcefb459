#include "edit/shape_flow_skeleton.hpp"

#include <vector>

namespace bs {

anim::FlowSkeleton shape_flow_skeleton(const ShapeField& shape, anim::SkeletonReport* report) {
  std::vector<anim::FlowSkeleton> pieces;
  pieces.reserve(shape.parts.size());
  for (const PartGeometry& part : shape.parts) {
    if (part.skeleton.segments.empty() || part.points.size() != part.skeleton.points.size()) continue;
    anim::FlowSkeleton piece;
    piece.points = part.points;
    piece.radii = part.skeleton.radii;
    piece.segments = part.skeleton.segments;
    pieces.push_back(std::move(piece));
  }
  return anim::join_pieces(pieces, report);
}

}  // namespace bs
