#pragma once
// Keeps the clones of the document's container fillings (scene/container_fill.hpp) in step
// with their input, like GeometryService does for meshes: for each fill whose input
// changed, a distribution job (synth::distribute_in_container, paper 4.2) runs on a
// JobPool, and the job it supersedes is cancelled.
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
// element whose centre is not inside the container (value <= iso) is skipped with a note.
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
// Streaming and determinism. The job appends clones, in placement order, to a buffer of
// its fill (mutex-protected, tagged with the job's generation so that a superseded job's
// clones never land); collect() (UI thread) moves them into FillGeometry::clones, so the
// first clones show at once. One job per fill at a time (a per-fill run lock), single-
// threaded inside: the same document gives the same clones bit for bit on any pool.
// wait_idle() then collect() gives the complete result (the headless replay does that).
// On an input change the fill's clones are cleared at sync() and refill from the new job.
//
// Fills no longer listed drop their results (their job is cancelled). Threading: sync,
// collect, the accessors and the destructor are for one (UI) thread; the destructor
// cancels outstanding jobs and waits for them.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/job_control.hpp"
#include "scene/container_fill.hpp"
#include "scene/shape.hpp"

namespace bs {

class GeometryService;
class JobPool;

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
  void sync(const std::vector<ContainerFill>& fills, const std::vector<Shape>& shapes,
            const GeometryService& geometry);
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
  struct Slot;     // per fill, shared with its jobs
  struct Counter;  // outstanding jobs of this service
  struct Entry {
    std::vector<std::uint64_t> key;  // the input signature (see above)
    std::shared_ptr<Slot> slot;
    JobControl job;
    std::uint64_t generation = 0;  // of the latest started job (0: none)
  };

  JobPool* m_pool;
  std::shared_ptr<Counter> m_counter;
  std::map<std::uint32_t, Entry> m_entries;
  std::vector<FillGeometry> m_fills;
};

}  // namespace bs
