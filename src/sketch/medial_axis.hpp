#pragma once
// Medial axis of a binary region as a 1-cell-thin, 8-connected set of cells with the
// region's topology: distance-ordered homotopic thinning (Pudney 1998, "Distance-ordered
// homotopic thinning: a skeletonization algorithm for 3D digital images"), in 2D.
//
// Cells are peeled in increasing order of their distance to the outside; a cell is
// removed when it is SIMPLE (removing it changes neither the number of 8-connected
// inside components nor the 4-connected holes: a 256-entry table over its 8
// neighbours) unless it is an anchored end point. So every inside component keeps
// exactly one skeleton component and every hole keeps one loop around it, whatever the
// edge looks like; a region with no anchors shrinks to one cell at its deepest point.
//
// Anchors decide where branches may end. A cell is an anchor when, with a 4-neighbour
// inside cell, the two nearest outside cells (features, from the exact EDT) are more than
// max(ridge_gap * r, sqrt(2)) apart, r the larger of the two distances: the cell sits
// on a ridge where the nearest boundary jumps from one side to the other, i.e. the
// boundary points subtend an angle of at least 2 asin(ridge_gap / 2) there (60 degrees
// for 1.0). A bump on a ragged edge is small against r, so the cells under it are not
// anchors and the thinning retracts the branch it would have grown; what is left of
// larger bumps is pruned later by the graph (skeleton_graph.hpp). 1-cell-thin parts
// (both opposite neighbours outside along some axis or diagonal) are anchors too, since
// the features of a 1-cell line tie and would not show a gap.
//
// Input:  inside (w x h, row-major, != 0 inside); dt = distance_transform(inside, w, h,
//         true) (features required). Cells outside the grid count as outside.
// Output: w x h, 1 on skeleton cells; nullopt when control is cancelled.
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "core/job_control.hpp"
#include "sketch/distance_transform.hpp"

namespace bs {

struct MedialAxisSettings {
  float ridge_gap = 1.0f;
  JobControl control;
};

std::optional<std::vector<uint8_t>> medial_axis(std::span<const uint8_t> inside, int w, int h,
                                                const DistanceTransform& dt,
                                                const MedialAxisSettings& settings);
// The same into `out` (buffers reused); false when cancelled.
bool medial_axis(std::span<const uint8_t> inside, int w, int h, const DistanceTransform& dt,
                 const MedialAxisSettings& settings, std::vector<uint8_t>& out);

// True when removing the centre of a 3x3 neighbourhood preserves topology (8-connected
// foreground, 4-connected background). Bit k of `neighbours` is the neighbour at
// kNeighbourOffsets[k].
bool is_simple_point(uint8_t neighbours);
inline constexpr int kNeighbourOffsets[8][2] = {{1, 0},  {1, 1},   {0, 1},  {-1, 1},
                                                {-1, 0}, {-1, -1}, {0, -1}, {1, -1}};

}  // namespace bs
