#pragma once
// Polygonizer: the iso-surface {value = scalis::kIso} of a Field as a closed, manifold,
// outward-oriented indexed TriMesh with normals from the field gradient.
//
// Method: marching cubes on a lattice of cubes of side h anchored at the world origin
// (corner (i, j, k) at (i h, j h, k h)), with a topologically consistent resolution of
// ambiguous faces (mesh/cube_topology.hpp: the asymptotic decider on the face's four
// values, the same in both cubes that share it), so the surface is a closed 2-manifold.
// A corner is inside iff value > iso (== counts as outside), so no vertex sits exactly on
// the surface; edge crossings are clamped to [1e-3, 1 - 1e-3] of the edge so no triangle
// collapses. One vertex per crossed lattice edge (welded across cubes and blocks by the
// edge key (lower corner, axis)): placed by one field sample (value and gradient) at the
// linear guess and a Newton step along the edge; its normal is -gradient there,
// normalised (the field decreases outward). A cube's loops of crossings are triangulated
// by shortest-chord ear clipping; a loop whose chords would lie in a cube face (only
// possible with an ambiguous face) is fanned around an extra vertex at its centre, so
// the triangle count is that of plain marching cubes (2 per crossed edge, less 2 per
// unit of Euler characteristic) plus 2 per such vertex. Why cubes and not the six Kuhn
// tetrahedra per cube used before: the same surface in a third of the triangles (the
// case-study vessel: 82,660 -> 27,116 at h = 0.53, what OpenVDB's volumeToMesh and VTK's
// Flying Edges make), which the GPU draws every frame.
//
// Work is organised in blocks of 8^3 cells (mesh/block_mesher.hpp). Only blocks
// overlapping the support of a positive primitive are visited; inside a block an octree
// (8 -> 4 -> 2 cells) discards boxes where interval bounds of the field prove it entirely
// above or below the iso-value, with a 2% relative margin for quadrature error. Corner
// values are computed only in the remaining 2^3-cell leaves, a leaf's at once with the
// batch evaluation (implicit/primitive_batch.hpp); values on block faces are shared
// between the blocks of a job (a corner's value depends only on the corner, so whichever
// block computes it publishes the same bits). Blocks are meshed on parallel_for
// (core/parallel_for.hpp) over settings.pool and assembled in block order, so the output
// is the same, bit for bit, on any number of threads and whatever their timing.
//
// Outputs: TriMesh positions/normals (one per vertex), indices (3 per triangle, CCW seen
// from outside). Empty field (or no positive primitive) -> empty mesh; cancelled -> nullopt.
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <vector>

#include "core/job_control.hpp"
#include "implicit/aabb.hpp"
#include "implicit/field.hpp"
#include "mesh/tri_mesh.hpp"

namespace bs {

class JobPool;

struct PolygonizeSettings {
  // Lattice spacing h. 0 = default_cell_size(field): a third of the smallest radius, so
  // the thinnest tube still spans ~6 cells across, but never finer than the field's
  // largest extent / 256 (bounds the cost when one radius is tiny). Any h giving more than
  // kMaxCellsPerAxis cells along an axis of the meshed box is coarsened, with a warning.
  float cell_size = 0.0f;
  // Region to mesh; empty = the field's bounds. The surface is closed along a clip
  // boundary that cuts it (corners outside count as outside), so the mesh stays closed.
  AABB bounds;
  // The pool whose threads help mesh blocks (the calling thread takes part; at most 8
  // threads in all); null, or a job under 256 blocks: the calling thread alone. Must
  // outlive the polygonizer.
  JobPool* pool = nullptr;
  // Newton step from the linear guess for each vertex; false = linear interpolation.
  bool refine = true;
  JobControl job;
};

inline constexpr int kMaxCellsPerAxis = 512;

float default_cell_size(const Field& field);

std::optional<TriMesh> polygonize(const Field& field, const PolygonizeSettings& settings);

namespace detail {
struct BlockCoord {
  std::int32_t x = 0, y = 0, z = 0;
  auto operator<=>(const BlockCoord&) const = default;
};
// Lattice edge: lower corner and direction bits (1..7, x | y << 1 | z << 2).
struct EdgeKey {
  std::int32_t x = 0, y = 0, z = 0;
  std::uint8_t dir = 0;
  bool operator==(const EdgeKey&) const = default;
};
// One block's triangles with block-local vertex indices; `shared` marks the vertices on
// the block's faces, welded with the neighbours' at assembly.
struct BlockMesh {
  std::vector<glm::vec3> positions, normals;
  std::vector<EdgeKey> keys;
  std::vector<std::uint8_t> shared;
  std::vector<std::uint32_t> indices;
};
}  // namespace detail

// Re-meshes only the blocks an edit touches. The lattice is fixed by the first update
// (settings.cell_size, or the default for that field), so that later blocks line up.
// update(field, dirty): `dirty` holds the support boxes (Primitive::box) of every primitive
// added, removed or changed since the previous update; blocks overlapping none of them are
// reused as they were. The result equals polygonize(field, same cell size) bit for bit
// (the tests check it), because a block's output depends only on the primitives reaching
// it, summed in index order. Cancelled updates return nullopt and keep only clean blocks.
class IncrementalPolygonizer {
public:
  explicit IncrementalPolygonizer(PolygonizeSettings settings = {});
  ~IncrementalPolygonizer();
  IncrementalPolygonizer(IncrementalPolygonizer&&) noexcept;
  IncrementalPolygonizer& operator=(IncrementalPolygonizer&&) noexcept;

  std::optional<TriMesh> update(const Field& field, std::span<const AABB> dirty);
  // Forgets every block (and the lattice): the next update meshes everything.
  void reset();

  float cell_size() const { return m_cell_size; }
  std::size_t cached_blocks() const { return m_cache.size(); }
  // Blocks meshed by the last update (the rest were reused).
  std::size_t last_meshed_blocks() const { return m_last_meshed; }

private:
  PolygonizeSettings m_settings;
  float m_cell_size = 0.0f;
  std::map<detail::BlockCoord, detail::BlockMesh> m_cache;
  std::size_t m_last_meshed = 0;
};

}  // namespace bs
