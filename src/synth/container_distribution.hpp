#pragma once
// Filling a container with bounded sub-shapes from a small exemplar (Bio-Sketch 4.2, a
// 2.5D extension of OMC22). The container is an abstract field (inside = value > iso) and
// the skeleton of its cross-section in each plane it is filled in (FieldView::skeleton,
// synth/container_skeleton.hpp), so this does not depend on the implicit module. The
// synthesis plane is z = plane_z; (x, y) is the 2D analysis plane, z the depth axis.
//
// Iso-lines. Rows of elements follow iso-lines of the container's relative depth
// level = 1 - h / r (container_skeleton.hpp: 0 on the wall, 1 on the skeleton, the same in
// every branch whatever its width), the quantity the SCALIS kernel is a function of. Why
// not the summed field's own value (what this did first): a painted branch's field is
// nearly flat around its axis (|grad| ~ 0.001 of the value per unit on a four-stroke
// band), its crest value differs from branch to branch and rises at a junction, so the
// iso-value of cells dabbed along a trunk's middle existed in the trunk and part of one
// arm only - the other arm's crest lay below it (issue 8: a Y filled in its trunk and
// upper arm, none in the lower arm) - its walks stalled on the crest, and cells near a
// junction made clusters of their own.
//
// Analysis, in 3D. Each element's home (container_skeleton.hpp: the segment nearest
// relative to its radius, among those of the plane FieldView::run_at gives the element's
// place) gives its distance h from the skeleton, the container radius r there, its level,
// its depth about the home plane, its side of the skeleton (seen along the first
// element's direction: a skeleton's segments run either way) and the skeleton's direction.
// Rows: elements sorted from the wall inward are split where h jumps by more than iso_gap
// x the mean element radius (quasi-aligned = within a fraction of an element size of the
// same iso-line); rows closer to each other than an element's diameter are then merged
// (they could not both hold elements side by side: one staggered band). The innermost
// row is the centre row (`ridge`: its iso-line is the skeleton itself) when its mean h is
// within kRidgeFraction x its elements' radius (the two sides of its iso-line could not
// both hold a row). Each row's ribbon: level mean and std (the centre row: its spread,
// rms h / r); spacing along it = each element's nearest row neighbour on the same side
// (any side for the centre row) lying roughly along the skeleton, measured along it
// (mean, std), with the mean container radius there (radius_mean); `one_sided` when all
// its elements are on one side; orientation relative to the skeleton's direction; depth
// about the home plane (mean, std, per element). A row without such a pair spreads its
// elements over the exemplar's extent: spacing = (the elements' diameter + the others'
// mean spacing, or 2.5 element radii) / its element count.
// Level 1 (the root): with two or more off-centre rows, their level spacing (mean, std)
// continues inward above the highest, while the next level is at most 1 - 0.5 x that
// spacing (1 - that spacing when there is a centre row).
// Density, measured against the exemplar's own: its n elements over their extent along
// the skeleton (span along their mean direction + the mean measured spacing) per unit
// length, against what the rows would lay along that branch (2 / spacing for an
// off-centre row - one on each side of the skeleton, at twice its spacing when one-sided
// - 1 / spacing for the centre row); every spacing is scaled so that the two agree. So
// whatever the analysis makes of an exemplar - a row split by where its cells sit about a
// wavy skeleton, a lone cell for a row of its own, rows added by level 1 - its branch
// gets the exemplar's density.
//
// Synthesis, per row, never building the iso-line.
// - Centre row: the own segments are traversed as a graph (depth first from the segments
//   nearest to the exemplar's elements, the row going on one spacing from each, then from
//   every segment not reached yet: every connected branch), a clone every spacing of arc,
//   on into the cap for one radius at a free end (the skeleton stops where the tip's disc
//   touches it).
// - Other rows: walks along level = target from the row's own exemplar elements first,
//   then from seeds on both sides of every own segment, one every two radii along it
//   (every branch has its pieces of every iso-line). A walk steps along t =
//   normalize(cross(grad, z)), in sub-steps of at most 0.2 / |curvature| (from the
//   tangent's turn over a probe step), each projected back to the target by newton_steps
//   Newton steps along the level's gradient, until it has covered one spacing; walks go
//   both ways from the seed and stop when they leave the bounds, loop back to their seed,
//   reach a cell of the mark grid (grid_resolution cells on the longer side of bounds)
//   another walk of the row marked (a walk marks the cells within one cell of its path),
//   or lose the iso-line (a projection that does not converge, sub-steps that stop
//   advancing; 20000 sub-steps at most; at most max_walks_per_cluster walks).
// Spacing keeps the exemplar's density per unit area in every branch: a row's spacing at a
// point where the container radius is r is spacing_mean x radius_mean / r (clamped to
// [0.5, 2] x spacing_mean; twice that for a one-sided row): the same rows across a wider
// branch are further apart, so they are closer along. Each clone gets a tangential
// perturbation N(0, perturb x spacing) and a lateral one N(0, level std x r); it copies a
// template element of the row (cycling), orientation = local tangent + the template's
// relative orientation + N(0, angle_std), depth = template depth + N(0, depth_jitter x the
// row's depth std). It is placed only where FieldView::run_at says the point is this
// plane's (the planes' runs do not fill each other's branches twice); if its bounding
// sphere is not inside (value > iso at the centre and at 26 points at 1.05 x its radius:
// cube corners, edge midpoints, faces) its depth is pulled halfway to plane_z up to 4
// times, then it is dropped; a clone whose sphere penetrates an already placed one by more
// than overlap_tolerance x min radius is dropped. Exemplar elements are placed first, as
// they are (the user's own drawing).
//
// Incremental: on_clone is called for each accepted clone as soon as it is placed, from
// the calling thread, before the function returns (the UI can show clones at once);
// job.progress reports the fraction of rows done.
//
// One call fills one plane; a container painted in several planes gets one call per plane
// from derive/fill_service.hpp (FieldView::run).
// SIMPLIFICATION: a row's arc length is measured along the skeleton, not along its
// iso-line (on the outer side of a bend the row is longer by h x the curvature).
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec2.hpp>
#include <glm/geometric.hpp>

#include "core/job_control.hpp"
#include "synth/container_skeleton.hpp"

namespace bs::synth {

struct FieldView {
  std::function<float(glm::vec3)> value;
  std::function<glm::vec3(glm::vec3)> gradient;
  float iso = 0.5f;
  glm::vec3 bounds_min{-1.0f}, bounds_max{1.0f};
  // The container's skeleton in this frame (container_skeleton.hpp): the section's of
  // every plane it is filled in, those of plane `run` walked here. Without a segment of
  // `run` nothing is distributed (a note says so).
  std::vector<SkeletonSegment> skeleton;
  int run = 0;
  // Which plane's run fills a point (this frame), when the container is filled plane by
  // plane (derive/fill_service.hpp); null: `run` fills every point. An exemplar element
  // is measured against that plane's section, a clone is placed only where it is `run`.
  std::function<int(glm::vec3)> run_at;
};

struct ContainerElement {
  glm::vec3 position{0.0f};  // x, y in the skeleton plane, z depth
  float radius = 1.0f;       // bounding sphere
  float orientation = 0.0f;  // radians, in the plane
  int shape_id = 0;          // which sub-shape to clone
};

struct ContainerClone {
  glm::vec3 position{0.0f};
  float radius = 1.0f;
  float orientation = 0.0f;
  int shape_id = 0;
  int cluster = -1;          // iso-line cluster (>= exemplar clusters: extension clusters)
  int source_element = -1;   // template exemplar element
  bool from_exemplar = false;
};

struct IsoCluster {
  std::vector<int> elements;
  float level_mean = 0.0f, level_std = 0.0f;  // relative depth 1 - h / r (container_skeleton.hpp)
  float spacing_mean = 0.0f, spacing_std = 0.0f;  // along the row, where the container radius is radius_mean
  float radius_mean = 0.0f;                   // container radius at the elements
  float depth_mean = 0.0f, depth_std = 0.0f;  // about the elements' home planes
  float angle_std = 0.0f;
  std::vector<float> relative_angles;         // per element, to the skeleton's direction
  std::vector<float> depths;                  // per element, about its home plane
  bool ridge = false;                         // the centre row: walked along the skeleton
  bool one_sided = false;                     // the exemplar's row on one side of its branch only
  bool extension = false;                     // made by the level-1 extension
};

struct ContainerAnalysis {
  std::vector<IsoCluster> clusters;           // ascending level; the centre row last
  float level_spacing_mean = 0.0f, level_spacing_std = 0.0f;
  float mean_radius = 0.0f;
};

struct ContainerSettings {
  float plane_z = 0.0f;
  std::uint64_t seed = 1;
  float iso_gap = 0.5f;            // x mean element radius, in distance
  float overlap_tolerance = 0.1f;  // x min radius of the two spheres
  float perturb = 0.1f;            // x spacing, tangential
  float depth_jitter = 1.0f;       // x the cluster's depth std
  int grid_resolution = 96;        // of the walks' mark grid
  int newton_steps = 3;
  int max_walks_per_cluster = 64;
  std::size_t max_clones = 20000;
  bool extend_levels = true;       // level 1: rows continue inward (see above)
  std::function<void(const ContainerClone&)> on_clone;
  JobControl job;
  // A further skeleton plane of the same container (derive/fill_service.hpp): the analysis
  // made in the exemplar's own plane, used as it is. The elements then only serve as
  // templates (radius, depth about their plane, orientation, shape): they are neither
  // placed nor used as walk seeds, since they lie in another plane. Null: analyse here.
  const ContainerAnalysis* analysis = nullptr;
};

struct ContainerResult {
  ContainerAnalysis analysis;
  std::vector<ContainerClone> clones;  // exemplar elements first
  int walks = 0;
  std::string note;
};

// Never fails on bad input: elements with non-finite data or radius <= 0 are skipped
// (noted); missing field callbacks or no own skeleton segment give an empty result with a
// note.
ContainerAnalysis analyse_container(const FieldView& field, const std::vector<ContainerElement>& elements,
                                    const ContainerSettings& settings);

// std::nullopt only when settings.job was cancelled.
std::optional<ContainerResult> distribute_in_container(const FieldView& field,
                                                       const std::vector<ContainerElement>& elements,
                                                       const ContainerSettings& settings);

}  // namespace bs::synth
