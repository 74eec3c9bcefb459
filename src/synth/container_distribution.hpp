#pragma once
// Filling a container with bounded sub-shapes from a small exemplar (Bio-Sketch 4.2, a
// 2.5D extension of OMC22). The container is an abstract field so this does not depend on
// the implicit module: inside = value > iso. The skeleton plane is z = plane_z; (x, y) is
// the 2D analysis plane, z the depth axis.
//
// Analysis. Each exemplar element sits on the iso-value v = value(x, y, plane_z).
// Level 0 (iso-lines): elements sorted by v are split where consecutive values differ by
// more than iso_gap * r * |grad| (r the mean element radius, |grad| the mean in-plane
// gradient magnitude of the two): "quasi-aligned" = within a fraction of an element
// size of the same iso-line, the clustering distance being the difference of iso-value.
// Each cluster's ribbon: mean and std of v (lateral); spacing along the iso-line (each
// element's nearest cluster neighbour roughly along its local tangent, mean and std: one
// value can be several pieces of iso-line, e.g. both sides of a tube); each element's
// orientation relative to the tangent; the cluster's depth mean and std about plane_z.
// A cluster of one element borrows the mean spacing of the others (or 2.5 r when none has two).
// Level 1 (the root): the iso-line clusters with the spacing of their values (mean, std).
// It extends the exemplar across: values continue with that spacing above the highest
// cluster up to the field's maximum on the grid (so a thicker branch gets its centre
// filled); below the lowest, the inside test rejects what would not fit anyway.
//
// Synthesis, per cluster, never building the iso-line: a grid (grid_resolution cells on
// the longer side of bounds) of in-plane values seeds walks from every connected
// component of the superlevel set {v >= target} (each boundary is a piece of the
// iso-line: the Y's branches each have theirs near a ridge), plus the cluster's own
// exemplar elements. A walk steps along t = normalize(cross(grad, z)), in sub-steps of
// at most 0.2 / |curvature| (curvature from the tangent's turn over a probe step), each
// projected back to the target by newton_steps Newton steps along the gradient, until it
// has covered one spacing N(mean, std) of arc; the clone position gets a tangential
// perturbation N(0, perturb * spacing) and a value perturbation drawn from the cluster's
// iso std. Walks go both ways from the seed and stop when they leave the bounds, loop
// back to their seed, enter grid cells another walk of the cluster already marked, or
// lose the iso-line (a Newton projection that does not converge, or sub-steps that stop
// advancing, as in the crotch of a Y; 20000 sub-steps at most). Afterwards, any still
// unmarked boundary node of a component seeds a new walk (at most max_walks_per_cluster):
// every branch is reached.
// Each clone copies a template element of the cluster (cycling), orientation = local
// tangent + template's relative orientation + N(0, angle_std), and recovers its exemplar
// depth: z = template z + N(0, depth_jitter * cluster depth std); if its bounding sphere
// is not inside (value > iso at the centre and at the 6 axis points of the sphere) z is
// pulled halfway to plane_z up to 4 times, then the clone is dropped. A clone whose
// sphere penetrates an already placed one by more than overlap_tolerance * min radius is
// dropped. Exemplar elements are placed first, as they are (the user's own drawing).
//
// Incremental: on_clone is called for each accepted clone as soon as it is placed, from
// the calling thread, before the function returns (the UI can show clones at once);
// job.progress reports the fraction of clusters done.
//
// One call fills one skeleton plane; a container with several flat skeleton graphs (parts
// painted from different viewpoints) gets one call per plane from derive/fill_service.hpp.
// SIMPLIFICATION: the value spacing of the level-1 extension is in value units, so it is
// only as uniform as the field is linear across.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec2.hpp>
#include <glm/geometric.hpp>

#include "core/job_control.hpp"

namespace bs::synth {

struct FieldView {
  std::function<float(glm::vec3)> value;
  std::function<glm::vec3(glm::vec3)> gradient;
  float iso = 0.5f;
  glm::vec3 bounds_min{-1.0f}, bounds_max{1.0f};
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
  float value_mean = 0.0f, value_std = 0.0f;
  float spacing_mean = 0.0f, spacing_std = 0.0f;
  float depth_mean = 0.0f, depth_std = 0.0f;  // about plane_z
  float angle_std = 0.0f;
  std::vector<float> relative_angles;         // per element, to the local tangent
  bool extension = false;                     // made by the level-1 extension
};

struct ContainerAnalysis {
  std::vector<IsoCluster> clusters;           // ascending value
  float value_spacing_mean = 0.0f, value_spacing_std = 0.0f;
  float mean_radius = 0.0f;
};

struct ContainerSettings {
  float plane_z = 0.0f;
  std::uint64_t seed = 1;
  float iso_gap = 0.5f;            // x mean radius, in distance units via |grad|
  float overlap_tolerance = 0.1f;  // x min radius of the two spheres
  float perturb = 0.1f;            // x spacing, tangential
  float depth_jitter = 1.0f;       // x the cluster's depth std
  int grid_resolution = 96;
  int newton_steps = 3;
  int max_walks_per_cluster = 64;
  std::size_t max_clones = 20000;
  bool extend_values = true;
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
// (noted); missing field callbacks give an empty result with a note.
ContainerAnalysis analyse_container(const FieldView& field, const std::vector<ContainerElement>& elements,
                                    const ContainerSettings& settings);

// std::nullopt only when settings.job was cancelled.
std::optional<ContainerResult> distribute_in_container(const FieldView& field,
                                                       const std::vector<ContainerElement>& elements,
                                                       const ContainerSettings& settings);

}  // namespace bs::synth
