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
// Several planes (paper 4.2: the container is an iso-surface of a field made by one or
// several flat skeleton graphs, each analysed in its own plane). After the first plane's
// run (above, unchanged: a single-plane container gives the same clones bit for bit),
// each further part, in part order, whose plane differs from every plane already filled
// (normals more than 10 degrees apart either sign, or origin off the plane by more than
// 0.25 x the elements' mean radius) and that has primitives gets its own run in the same
// job: FieldView in that part's frame, bounds = that part's primitive support boxes
// (ShapeField::parts[k].bounds, 8 corners into its frame), so the seed grid - which is
// what seeds the walks there - covers that branch only, not the whole container again.
// The exemplar is the SAME elements with the first plane's analysis, given to the run as
// it is (synth::ContainerSettings::analysis): each iso-line cluster keeps the values,
// spacing, tangent angles and depths (about its own plane) it had in the first run, and
// the synthesis walks the branch plane's iso-lines of the same field; the elements serve
// as templates only (not placed again, not walk seeds). Why not analyse the elements at
// their own 3D positions in the branch frame: their depth would be their distance to the
// branch plane (far along the band, many radii) and their in-plane positions the
// projection onto it (pairs one behind the other collapse, values fall outside the tube),
// which at 75-90 degrees gives meaningless clusters. Seed of run k: fill.seed +
// 0x9E3779B97F4A7C15 * k. A clone of a later run is dropped when its sphere is not inside
// (26 directions, as below) or penetrates a sphere already placed - the exemplar elements
// and every accepted clone of earlier runs, world space - by more than
// overlap_tolerance x the smaller radius (within a run, the synthesis checks its own). Its
// model maps the element's first-frame axes onto the branch frame's, then turns it in
// that plane (frames_rotation). The note says how many clones each later plane placed and
// how many overlapping ones were dropped. Progress: the runs share [0, 1] equally.
//
// Still simplified: one flat skeleton per PART (a part is one plane; the paper's graphs
// are the same thing); the exemplar is analysed in the first part's plane only (cells
// painted next to a later branch are measured against the first plane's field); a later
// run's bounds are the part's support boxes, so near a junction they overlap the earlier
// planes' region and fill only the gaps the overlap test leaves; parts whose skeleton lies
// in the same plane as an earlier one are not run again (the first plane's bounds already
// cover them); iso-line cluster ids (CloneInstance::cluster) are per run.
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
// seed-grid cell is ~0.5 x the elements' mean radius (in [96, 384]): at the default 96
// cells over the container's bounds, a long vessel's rows of cells stopped each other's
// walks and filled at half density (see grid_resolution_for).
//
// Clones. settings.seed = fill.seed. Clones with from_exemplar are the person's own
// sub-shapes and are not repeated. Each other accepted clone whose bounding sphere is
// inside the container at 26 sample points (the synthesis checks its 6 axis points only;
// a cell against a wall at 45 degrees in the frame could poke out by ~0.3 r) becomes a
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
