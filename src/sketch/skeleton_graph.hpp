#pragma once
// From a thin skeleton (medial_axis.hpp) with a radius per cell to a simplified graph of
// segments with radii (skeleton_2d.hpp). All lengths here are in cells; the caller maps
// cells to its unit (region_to_skeleton.hpp).
//
// 1. build_skeleton_graph: cells are joined by m-adjacency (4-neighbours, and diagonal
//    neighbours only when they share no 4-neighbour in the skeleton), so a staircase
//    line has degree 2 everywhere. Nodes: clusters of adjacent cells of degree >= 3 (one
//    node each, placed at the cluster cell of largest radius), end cells (degree 1) and
//    isolated cells (degree 0). Branches: the cell chains between nodes, node positions
//    included at both ends. A component made only of degree-2 cells (the skeleton of an
//    annulus) becomes one closed branch on a node of its own (branch.a == branch.b).
// 2. prune_skeleton_graph then trim_skeleton_ends; pruning is repeated until nothing changes:
//    - spurs: a terminal branch (one end of degree 1, the other a junction of degree >= 3
//      and radius R) is removed when its discs reach less than prune_fraction * R beyond
//      the junction's disc: max over its vertices of (|p_i - p_junction| + r_i) - R. This
//      measures what the branch adds to the shape; a plain length test would keep the
//      branch into a bump on a ragged edge, which is always longer than R although the
//      bump adds only its height. All spurs of a pass are removed together, so a star of
//      short spurs (the centre of a disc) leaves its junction as a point;
//    - nodes left with degree 2 are merged away (their two branches joined);
//    - corner tails: once no spur is left, the last part of a branch beyond vertex j
//      (within corner_window * r_j of arclength from a free end) is cut when it is what a
//      spur at j would be - its discs reach less than prune_fraction * r_j beyond the
//      disc at j - and it does not carry the branch forward: beyond the hemisphere at j,
//      along the branch's direction at j, its discs reach at most
//      min(corner_side_ratio * that excess, corner_forward_tolerance * r_j). The medial
//      axis of a band's square end forks into its two corners; when thinning on the raster
//      keeps only one of the two forks (a corner a little rounder, or squarer, than the
//      other, as back-and-forth strokes often leave them), the axis runs on into the other
//      corner without a junction, and the band would bend there and narrow toward the
//      corner's radius. Cut at the fork, the end is the disc that touches the square end,
//      whose hemisphere reaches it. A tail that goes on along the branch (a tapering tip, a
//      curve, a hook longer than prune_fraction * r_j) is kept.
//    Then each free end is trimmed while its end disc is nested in the disc of a vertex
//    further in (r_end + |p_end - p_i| <= r_i + trim_tolerance, for |p_end - p_i| <=
//    trim_window): the end then lies where the maximal disc touches the boundary, so
//    that a segment primitive with that end
//    radius gives the hemispherical cap of the painted stroke, not a thin cone toward
//    the EDT's zero at the tip. Finally an isolated branch (two free ends) shorter than
//    collapse_fraction times its largest radius becomes a point at its widest vertex.
// 3. skeleton_from_graph: radii smoothed along branches with radius_smoothing_passes of
//    a [1 2 1]/4 filter (ends kept: they are shared with other branches); each branch
//    simplified by Douglas-Peucker on (position, radius): a vertex is kept when it lies
//    farther than max(min_tolerance, tolerance * r) from the chord, or its radius differs
//    from the one interpolated along the chord by more than max(min_radius_tolerance,
//    radius_tolerance * r). Closed branches keep at least 3 vertices; two branches
//    between the same two nodes keep their farthest vertex, so a loop never collapses.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec2.hpp>

#include "sketch/skeleton_2d.hpp"

namespace bs {

struct SkeletonGraph {
  struct Node {
    glm::vec2 pos{0.0f};  // cell coordinates (i, j)
    float radius = 0.0f;  // cells
    bool alive = true;
  };
  struct Branch {
    uint32_t a = 0, b = 0;  // node indices; points.front() is node a, points.back() node b
    std::vector<glm::vec2> points;
    std::vector<float> radii;
    bool alive = true;
  };
  std::vector<Node> nodes;
  std::vector<Branch> branches;

  // Branch ends at each node (a branch with a == b counts twice); dead nodes give 0.
  std::vector<int> degrees() const;
};

struct SkeletonGraphSettings {
  float prune_fraction = 0.8f;
  float corner_window = 2.0f;             // in r_j
  float corner_side_ratio = 0.5f;
  float corner_forward_tolerance = 0.1f;  // in r_j
  float collapse_fraction = 0.5f;
  float trim_tolerance = 0.1f;  // cells
  // Only vertices this close (cells) to the end are compared with it. Nesting needs the
  // radius to grow as fast as the distance, which happens only in an end cap, so a short
  // window sees all of it; it also keeps the comparison among the few cells whose radii
  // region_to_skeleton has made precise. Trimming repeats, so a longer cap still goes.
  float trim_window = 6.0f;
  int radius_smoothing_passes = 2;
  float tolerance = 0.15f;
  float min_tolerance = 0.75f;  // cells: staircase of the raster line is not shape
  float radius_tolerance = 0.025f;
  float min_radius_tolerance = 0.25f;  // cells
};

// skeleton: w x h, != 0 on skeleton cells; radius: w x h, radius (cells) at those cells.
SkeletonGraph build_skeleton_graph(std::span<const uint8_t> skeleton, std::span<const float> radius,
                                   int w, int h);
// Spur pruning and merging of degree-2 nodes (step 2 up to "Then").
void prune_skeleton_graph(SkeletonGraph& graph, const SkeletonGraphSettings& settings);
// End trimming and collapse of short isolated branches (the rest of step 2). Separate so
// that a caller can refine the radii near free ends first (region_to_skeleton does).
void trim_skeleton_ends(SkeletonGraph& graph, const SkeletonGraphSettings& settings);
// In cell coordinates; map to the caller's unit afterwards.
Skeleton2D skeleton_from_graph(const SkeletonGraph& graph, const SkeletonGraphSettings& settings);

// Connected components of points and segments (union-find).
std::size_t count_components(const Skeleton2D& skeleton);

}  // namespace bs
