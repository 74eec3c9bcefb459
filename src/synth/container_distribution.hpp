#pragma once
// Filling a container with bounded sub-shapes from a small exemplar (Bio-Sketch 4.2, a
// 2.5D extension of OMC22). The container is an abstract field (inside = value > iso) and
// the flat skeleton graphs that make it (FieldView::skeleton, synth/container_skeleton.hpp),
// so this does not depend on the implicit module. The synthesis plane is z = plane_z;
// (x, y) is the 2D analysis plane, z the depth axis.
//
// Iso-lines. Rows of elements follow iso-lines of the container's relative depth
// level = 1 - h / r (container_skeleton.hpp: 0 on the painted wall, 1 on the skeleton, the
// same in every branch whatever its width), the quantity the SCALIS kernel is a function
// of. Why not the summed field's own value (what this did first): a painted branch's
// field is nearly flat around its axis (|grad| ~ 0.001 of the value per unit on a
// four-stroke band) and its crest value differs from branch to branch and rises at a
// junction, so the iso-value of cells dabbed along a trunk's middle existed in the trunk
// and one arm only - the other arm's crest lay below it (issue 8: a Y filled in its trunk
// and upper arm, none in the lower arm) - and cells near a junction made clusters of
// their own.
//
// Analysis (in 3D, so elements in any painted plane are measured against their own
// branch). Each element's home (container_skeleton.hpp: nearest segment relative to its
// radius) gives its level, the container radius r there, its depth about the home plane,
// its side of the skeleton and the skeleton's direction. Elements within kRidgeFraction x
// their radius of the skeleton are the centre row (one cluster, `ridge`): its iso-line is
// the skeleton itself. The others, sorted by level, are split where consecutive levels
// differ by more than iso_gap x the mean element radius in distance (level difference x
// the local r): quasi-aligned = within a fraction of an element size of the same iso-line.
// Each cluster's ribbon: level mean and std; spacing along the row = each element's
// nearest cluster neighbour on the same side of the skeleton (any side for the centre
// row) lying roughly along the skeleton (mean, std), with the mean container radius there
// (radius_mean); orientation relative to the skeleton's direction; depth about the home
// plane (mean, std, per element). A cluster without such a pair spreads its elements
// over the exemplar's extent: spacing = (the elements' diameter + the others' mean
// spacing, or 2.5 element radii) / its element count.
// Level 1 (the root): with two or more off-centre rows and no centre row, the rows'
// level spacing (mean, std) continues inward above the highest, while the next level is
// at most 1 - 0.5 x that spacing (so a container wider than a row or two gets its middle
// filled, as the old value extension did).
//
// Synthesis, per cluster, never building the iso-line.
// - Centre row: the own segments are traversed as a graph (depth first from the
//   exemplar's elements' nearest segment, then from every segment not yet reached: every
//   connected branch), a clone every spacing of arc.
// - Other rows: walks along level = target from seeds on every own segment (both sides,
//   one every two radii along it: every branch has its piece of every iso-line) plus the
//   cluster's own exemplar elements first. A walk steps along t = normalize(cross(grad,
//   z)), in sub-steps of at most 0.2 / |curvature| (from the tangent's turn over a probe
//   step), each projected back to the target by newton_steps Newton steps along the
//   level's gradient, until it has covered one spacing; walks go both ways from the seed
//   and stop when they leave the bounds, loop back to their seed, reach a grid cell
//   (grid_resolution cells on the longer side of bounds) another walk of the cluster
//   marked, or lose the iso-line (a projection that does not converge, sub-steps that stop
//   advancing; 20000 sub-steps at most; at most max_walks_per_cluster walks).
// Spacing keeps the exemplar's density per unit area in every branch: a row's spacing at
// a point where the container radius is r is spacing_mean x radius_mean / r (clamped to
// [0.5, 2] x spacing_mean): the same rows across a wider branch are further apart, so
// they are closer along. Each clone gets a tangential perturbation N(0, perturb x spacing)
// and a lateral one N(0, level std x r); it copies a template element of the cluster
// (cycling), orientation = local tangent + the template's relative orientation +
// N(0, angle_std), depth = template depth + N(0, depth_jitter x cluster depth std). It is
// placed only where FieldView::run_at says the point is this plane's (the planes' runs do
// not fill each other's branches twice); if its bounding sphere is not inside (value > iso at the centre and at
// 26 points at 1.05 x its radius: cube corners, edge midpoints, faces) its depth is pulled
// halfway to plane_z up to 4 times, then it is dropped; a clone whose sphere penetrates an already placed one by more than
// overlap_tolerance x min radius is dropped. Exemplar elements are placed first, as they
// are (the user's own drawing).
//
// Incremental: on_clone is called for each accepted clone as soon as it is placed, from
// the calling thread, before the function returns (the UI can show clones at once);
// job.progress reports the fraction of clusters done.
//
// One call fills one skeleton plane; a container painted in several planes gets one call
// per plane from derive/fill_service.hpp, each with its own segments marked `own`.
// SIMPLIFICATION: a row's arc length is measured along the skeleton, not along the
// iso-line (on the outer side of a bend the row is longer by 1 + h x curvature).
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
