#pragma once
// Keeps the derived geometry of the document's shapes in step with their input: a Field
// per shape (synchronous, so that placing the next region can ray cast against it on the
// same step, deterministically) and a mesh per shape (polygonised off the UI thread, one
// job per shape on the shared bs::JobPool through core/job_slots.hpp, cancelled when a
// newer edit of the same shape supersedes it).
//
// sync(shapes): for each shape whose (id, revision) differs from what the service holds
// (any change, backwards too: undo restores older revisions):
//   - parts unchanged (a colour or category edit): nothing is rebuilt;
//   - otherwise the field is rebuilt at once (build_shape_field, reusing the skeletons of
//     unchanged parts) and a meshing job is submitted; the job of the previous revision
//     of that shape, if still queued or running, is cancelled.
// Shapes no longer listed drop their field, mesh and job. Shape order does not matter.
//
// Re-meshing no more than the edit requires: each shape has an IncrementalPolygonizer
// (mesh/polygonizer.hpp). Fields add, so a part changes the field only inside the support
// boxes of its own primitives; the dirty boxes of an edit are the primitive boxes of the
// parts that differ between the old and the new input, matched by index (appended parts:
// their new primitives; removed parts: their old ones; changed parts: both). Blocks
// overlapping none of them are reused. The dirty boxes of every edit since the mesher's
// cache was last brought up to date are passed on, so a cancelled job loses nothing.
//
// Lattice (cell size h) per shape, fixed while it stays adequate, since changing it
// re-meshes everything. The painting rule: h_base = shape_cell_size(field,
// painting_pixel_size(shape), rule) (derive/shape_geometry.hpp): a thin tube gets ~2 *
// cells_per_min_radius cells across, a lone needle tip does not set the lattice, a broad
// shape gets cells small enough that its silhouette stays within silhouette_px pixels of
// the exact surface at the view it was painted in (1280x800), and a huge shape costs at
// most ~max_cells_along_shape cells along its longest axis (the polygonizer's own
// 512-per-axis cap stays a backstop). The lattice is h_base / sqrt(2)^level, where the
// level (0 unless set_view asked for more) follows the camera. The current h is kept
// while h_target / 2 <= h <= 1.25 h_target (a new thinner part that needs a finer
// lattice, or a grown shape that would waste 8x the cells, triggers a full re-mesh).
//
// set_view(camera, viewport_height_px): the camera as it is now. For each meshed shape in
// view, the world size of a pixel where its outline is nearest to the camera (the nearest
// point of its mesh's bounds plus its reference radius: a painted shape's outline lies in
// its painting plane, about a radius behind its front; never nearer than the camera's
// near plane) gives the cell its silhouette needs there (the pixel bound of
// shape_cell_size, never coarser than the painting rule's radius bound); the level goes
// up at once, to the one meeting silhouette_px there, when the current one would let the
// silhouette stray past a pixel (a camera come close), and down only when it is two
// levels finer than needed (hysteresis: orbiting or a small zoom never re-meshes),
// never past kMaxViewLevel or past max_view_triangles (estimated from the current mesh:
// triangles grow as 1 / h^2). A level change re-meshes the shape on a fresh lattice, off
// the UI thread like any other job. Shapes out of view keep their level. Pure function of
// the calls' arguments: a replay that calls it at the same steps meshes the same.
//
// collect(): swaps in meshes of the latest submitted revision that have finished (older
// ones are dropped: a mesh always matches some complete revision of its shape); returns
// true if any mesh changed. wait_idle(): blocks until every job of this service has
// finished; the headless replay calls wait_idle() then collect() each step so meshes land
// at the same step on every run. mesh_revision(id): a service-wide counter value stamped on
// every mesh swapped in (0: no mesh yet), for renderer uploads.
//
// Threading: sync, collect, the accessors and the destructor are for one (UI) thread.
// Pointers returned by field()/mesh()/shape_field() stay valid until the next sync() or
// collect() respectively. The destructor cancels outstanding jobs and waits for them.
// The pool is also the one parallel_for (core/parallel_for.hpp) splits work on: sync's
// skeletons (build_shape_field) and a meshing job's blocks (PolygonizeSettings::pool).
// Each writes its results by index, so fields and meshes are the same, bit for bit, on a
// pool of any size.
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include "core/job_pool.hpp"
#include "core/job_slots.hpp"
#include "implicit/field.hpp"
#include "mesh/tri_mesh.hpp"
#include "model/camera.hpp"
#include "model/shape.hpp"
#include "derive/shape_geometry.hpp"

namespace bs {

struct GeometryServiceSettings {
  float cells_per_min_radius = kCellsPerRadius;  // per reference radius, see shape_cell_size
  float max_cells_along_shape = 256.0f;
  float silhouette_px = kSilhouettePx;  // allowed silhouette deviation, see shape_cell_size
  std::size_t max_view_triangles = 150000;  // per shape, for set_view's finer lattices
};

// Each view level halves the cell area (h / sqrt(2)); 6 levels: cells 8x finer.
inline constexpr int kMaxViewLevel = 6;

class GeometryService {
public:
  // Runs its jobs on `pool`, which must outlive the service.
  explicit GeometryService(JobPool& pool, GeometryServiceSettings settings = {});
  ~GeometryService();  // cancels and waits
  GeometryService(const GeometryService&) = delete;
  GeometryService& operator=(const GeometryService&) = delete;

  void sync(const std::vector<Shape>& shapes);
  void set_view(const Camera& camera, float viewport_height_px);
  bool collect();
  void wait_idle();

  const Field* field(std::uint32_t id) const;
  const ShapeField* shape_field(std::uint32_t id) const;
  const TriMesh* mesh(std::uint32_t id) const;
  std::uint64_t mesh_revision(std::uint32_t id) const;
  // The cell size the shape is meshed with (0 when it has none), and its view level.
  float cell_size(std::uint32_t id) const;
  int view_level(std::uint32_t id) const;
  // Blocks meshed by the shape's latest finished job (the rest were reused).
  std::size_t last_meshed_blocks(std::uint32_t id) const;
  std::vector<std::uint32_t> ids() const;  // ascending

  // Fraction of the outstanding meshing work done, in [0, 1]; 1 when idle.
  float progress() const;
  bool busy() const;
  // Meshing jobs that reached the polygonizer (superseded ones that were cancelled while
  // queued never do): for tests and the bench.
  std::uint64_t jobs_meshed() const;

  // Shapes whose fields were rebuilt by the last sync() (ascending ids).
  const std::vector<std::uint32_t>& last_rebuilt() const { return m_last_rebuilt; }

private:
  struct Mesher;  // per shape, shared with its jobs
  // What a shape's latest meshing job hands over (JobSlots' result).
  struct MeshResult {
    bool ready = false;
    TriMesh mesh;
    float cell = 0.0f;  // the cell size `mesh` was made with
    std::size_t meshed_blocks = 0;
  };
  struct Entry {
    Shape input;
    std::shared_ptr<const ShapeField> field;
    std::shared_ptr<Mesher> mesher;
    float cell_size = 0.0f;        // of the latest submitted job
    float base_cell = 0.0f;        // the painting rule's h
    float ref_radius = 0.0f;       // reference_radius of the field
    int view_level = 0;
    TriMesh mesh;
    float mesh_cell = 0.0f;        // the cell size `mesh` was made with
    AABB mesh_bounds;              // of `mesh`
    std::uint64_t mesh_revision = 0;
    std::size_t last_meshed_blocks = 0;
  };

  void submit(std::uint32_t id, Entry& e, std::vector<AABB> dirty);
  float target_cell(const Entry& e) const;

  JobPool& m_pool;
  GeometryServiceSettings m_settings;
  std::map<std::uint32_t, Entry> m_entries;
  std::uint64_t m_next_mesh_revision = 1;
  std::vector<std::uint32_t> m_last_rebuilt;
  JobSlots<MeshResult> m_jobs;  // keyed by shape id; last, so its jobs end before the rest goes
};

}  // namespace bs
