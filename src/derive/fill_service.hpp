#pragma once
// Keeps the clones of the document's container fillings (model/container_fill.hpp) in step
// with their input, like GeometryService does for meshes: for each fill whose input
// changed, a distribution job (synth::distribute_in_container, paper 4.2) runs on the
// shared JobPool (one slot per fill, core/job_slots.hpp), and the job it supersedes is
// cancelled.
//
// Input of a fill (any change, backwards too, restarts it): the fill's revision, seed,
// container id and element list, and the revision of the container and of every element
// shape (and whether GeometryService has a field for each).
//
// Frame. The container's SCALIS field (GeometryService::field) is the FieldView, in the
// frame of the container's FIRST painted part (its skeleton plane): (x, y) along the
// part's x_axis / y_axis, z along its normal(), plane_z = 0; bounds = the field's bounds
// (supports of its positive primitives) with all 8 corners taken into that frame; iso =
// scalis::kIso. The job works on its own copy of the Field (a few hundred primitives, a
// copy costs microseconds), so GeometryService may rebuild or drop it meanwhile.
//
// Runs. The container is filled plane by plane (paper 4.2: an iso-surface of a field made
// by one or several flat skeleton graphs). Parts are grouped, in part order, by plane: a
// part joins the first run whose plane is the same (normals within 10 degrees either sign
// and origin within 0.25 x the elements' mean radius of it), else it starts one. Run 0 is
// the first part's: the FieldView above. Each further run: FieldView in the frame of its
// first part, bounds = that part's primitive support boxes (ShapeField::parts[k].bounds,
// 8 corners into its frame). A branch painted over the vessel lies in a plane at the depth
// of the surface under the pen (edit/shape_placement.hpp), so one painted in a later pass
// from the same view has a run of its own too. Seed of a run (first part p): fill.seed +
// 0x9E3779B97F4A7C15 * p; run 0's is fill.seed.
//
// Skeleton. Each run's view gets the skeleton of the container's cross-section in every
// run's plane (derive/container_cross_section.hpp: the field's inside at z = 0 of that
// frame over its bounds, skeletonised and centred on the field; raster cell = the run's
// mark-grid cell, or an eighth of the container's thin radius - the 10th percentile of
// its painted skeletons' radii - when that is coarser), in its own frame, each segment
// tagged with its run; the synthesis walks its own
// run's. Why the section and not the painted skeletons: see container_cross_section.hpp
// (two strokes side by side skeletonise to a ladder; the field blends them into one band).
// Which run fills a point (FieldView::run_at, with several runs): the run of the painted
// skeleton segment (ShapeField::parts[k]: world points, radii) nearest to it relative to
// its radius - a branch belongs to the pass that painted it, although its section shows
// in the other runs' planes too. So each run fills its own branches, and each exemplar
// element is measured against the section of its own branch's plane.
//
// Several planes. The exemplar is the SAME elements with the first run's analysis, given
// as it is (synth::ContainerSettings::analysis): it is made in 3D against every run's
// section (relative depth, spacing, angle to the skeleton, depth about the branch's
// plane), so it holds in any plane; the elements serve as templates only there (not
// placed again, not walk seeds). A clone of a later run is dropped when its sphere
// penetrates a sphere already placed - the exemplar elements and every accepted clone of
// earlier runs, world space - by more than overlap_tolerance x the smaller radius (within
// a run, the synthesis checks its own). Its model maps the element's first-frame axes
// onto the branch frame's, then turns it in that plane (frames_rotation). The note says
// how many clones each later plane placed and how many overlapping ones were dropped.
// Progress: the runs share [0, 1] equally.
//
// Still simplified: one flat skeleton per PART (a part is one plane; the paper's graphs
// are the same thing); where two runs' branches meet, each fills up to where its own
// painted skeleton stops being the nearest and the overlap test settles the seam; a later
// run's section covers its part's support boxes only; iso-line cluster ids
// (CloneInstance::cluster) are per run.
//
// Elements (the exemplar). Each listed element shape that exists, is not the container,
// has painted parts and a non-empty field becomes a ContainerElement, taken from its
// PAINTED STAMPS (paint stamps of all parts, each a sphere of its radius at its world
// centre, expressed in the container's frame):
//   centre      = centre of the box around those spheres;
//   radius      = max over stamps of |stamp centre - centre| + stamp radius: a bound on
//                 the surface (each skeleton ball lies inside the painted region, so inside
//                 this sphere; SCALIS blending bulges by a few percent at most);
//   orientation = in-plane principal axis of the stamps' discs (weights r^2, each disc's
//                 own inertia r^2/4 included), 0 when the minor principal moment is
//                 above 0.8 of the major (a round cell has no direction).
// Why not the field bounds: they are the primitives' SUPPORTS, 3 radii wide (SCALIS
// kSupport), so half their extent would make a cell's sphere three times too big. Why not
// the mesh: it arrives asynchronously, so results would depend on thread timing (or need a
// second run when the mesh lands); the stamps are input, there on the same step. An
// imported (glTF) shape has no stamps but its mesh is loaded synchronously with the shape:
// it is described from its vertices (see sync's `imported`). An element whose centre is
// not inside the container (value <= iso) is skipped with a note.
//
// Synthesis settings: the defaults, but seed = fill.seed and grid_resolution such that a
// cell of the walks' mark grid is ~0.5 x the elements' mean radius (in [96, 384]): the
// two sides of a row, and neighbouring rows, must be cells apart or their walks stop each
// other (see grid_resolution_for).
//
// Clones. settings.seed = fill.seed. Clones with from_exemplar are the person's own
// sub-shapes and are not repeated. Each other accepted clone (the synthesis checked its
// bounding sphere at the centre and 26 points) becomes a
// CloneInstance: model = world translation to the clone's position * rotation about the
// plane normal by (clone.orientation - element.orientation) * translation taking the
// element's centre to the origin. So the element's own mesh (world coordinates) drawn with
// `model` is the clone.
//
// Streaming and determinism. The job publishes clones, in placement order, into its fill's
// slot (JobRun::publish: refused once a newer job has superseded it, so a superseded
// job's clones never land); collect() (UI thread) moves them into FillGeometry::clones, so
// the first clones show at once. One job per fill at a time (JobSlots runs a key's jobs
// one after another), single-threaded inside: the same document gives the same clones bit
// for bit on any pool.
// wait_idle() then collect() gives the complete result (the headless replay does that).
// On an input change the fill's clones are cleared at sync() and refill from the new job.
//
// Fills no longer listed drop their results (their job is cancelled). Threading: sync,
// collect, the accessors and the destructor are for one (UI) thread; the destructor
// cancels outstanding jobs and waits for them.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/job_slots.hpp"
#include "model/container_fill.hpp"
#include "model/shape.hpp"

namespace bs {

class GeometryService;
struct TriMesh;

struct FillGeometry {
  std::uint32_t id = 0;          // ContainerFill::id
  std::uint64_t revision = 0;    // ContainerFill::revision of the input these clones come from
  std::vector<CloneInstance> clones;  // exemplar elements themselves are NOT repeated here
  std::vector<std::uint32_t> elements;  // element shapes used as the exemplar (inside, with a field)
  bool done = false;
  std::string note;              // why a fill gave nothing or less (no container field, element outside, ...)
};

class FillService {
public:
  explicit FillService(JobPool& pool);  // `pool` must outlive the service
  ~FillService();  // cancels and waits
  FillService(const FillService&) = delete;
  FillService& operator=(const FillService&) = delete;

  // Starts / cancels jobs so that every fill of `fills` is (being) computed from the
  // current shapes and their fields in `geometry` (fields must exist: call after
  // GeometryService::sync).
  // The mesh of an imported (glTF) shape by id, null when it has none: such an element is
  // described from its mesh vertices instead of paint stamps (same centre / radius /
  // principal-axis rules). Read during sync() only.
  using ImportedMeshes = std::function<const TriMesh*(std::uint32_t)>;
  void sync(const std::vector<ContainerFill>& fills, const std::vector<Shape>& shapes,
            const GeometryService& geometry, const ImportedMeshes& imported = {});
  // Picks up clones placed since the last call; true if any fill's clones or state changed.
  bool collect();
  void wait_idle();
  bool busy() const;
  float progress() const;  // [0, 1]; 1 when idle
  const std::vector<FillGeometry>& fills() const { return m_fills; }  // in the order of the last sync
  // Distribution jobs that reached the synthesis (superseded ones cancelled while queued
  // never do): for tests.
  std::uint64_t jobs_started() const;

private:
  // What a fill's latest job has handed over and collect() not yet taken (JobSlots' result).
  struct FillResult {
    std::vector<CloneInstance> pending;  // placed, not yet collected
    bool finished = false;               // the job has returned with all its clones
    std::string note;                    // the job's notes, with `finished`
  };
  struct Entry {
    std::vector<std::uint64_t> key;  // the input signature (see above)
  };

  std::map<std::uint32_t, Entry> m_entries;
  std::vector<FillGeometry> m_fills;
  JobSlots<FillResult> m_jobs;  // keyed by fill id; last, so its jobs end before the rest goes
};

}  // namespace bs
