#pragma once
// The polygonizer's work on one block of 8^3 lattice cells (internal to src/mesh; the
// contract is in polygonizer.hpp). A block's output depends only on the block and the
// field, never on which thread ran it or what ran before: that is what lets blocks be
// meshed in parallel and reused by the incremental polygonizer, bit for bit.
//
// Steps, per block:
//   1. cull: an octree (8 -> 4 -> 2 cells) drops boxes whose interval bounds (kernel at
//      the nearest and farthest points of the box, primitive.hpp) prove the field entirely
//      above or below the iso-value, with a 2% relative margin for quadrature error; the
//      8 children of a node are bounded together, primitive by primitive.
//   2. per remaining 2^3-cell leaf: the primitives whose box overlaps it; the values at its
//      27 corners not known yet (from this block, or from the job's CornerCache when
//      another block computed them), primitive by primitive over all of them
//      (primitive_batch.hpp);
//   3. the leaf's crossing cells (cube_topology.hpp), with one vertex per crossed lattice
//      edge at the linear guess; then one value-and-gradient sample per new vertex (again
//      all of them primitive by primitive) gives the normal and a Newton step;
//   4. the cells' loops are triangulated (shortest chord first, never a chord inside a
//      cube face; a loop that would need one is fanned around a centre vertex).
#include <array>
#include <atomic>
#include <bit>
#include <cstdint>
#include <limits>
#include <vector>

#include <glm/vec3.hpp>

#include "implicit/aabb.hpp"
#include "implicit/field.hpp"
#include "mesh/polygonizer.hpp"

namespace bs::detail {

inline constexpr int kBlock = 8;             // cells per block edge
inline constexpr int kCorners = kBlock + 1;  // corners per block edge
inline constexpr int kLeaf = 2;              // cells per octree leaf edge

struct Lattice {
  double h = 0.0;
  AABB clip;  // corners outside are outside the surface
  bool refine = true;

  glm::dvec3 corner(std::int64_t i, std::int64_t j, std::int64_t k) const {
    return {double(i) * h, double(j) * h, double(k) * h};
  }
  bool clipped(const glm::dvec3& p) const {
    return p.x < clip.min.x || p.y < clip.min.y || p.z < clip.min.z || p.x > clip.max.x ||
           p.y > clip.max.y || p.z > clip.max.z;
  }
};

AABB block_box(const Lattice& lat, BlockCoord b);

// Corner values shared by the blocks of one meshing job. The surface band is thin, so a
// good share of the corners a block evaluates lie on its faces, where up to 8 blocks need
// them (measured on the case-study vessel: 84.6k corner evaluations for 63.3k distinct
// corners without sharing). A corner's value depends only on the corner and the field
// (the primitives whose support holds it, summed in index order), so whichever block
// computes it first publishes the same bits as any other would: the mesh does not depend
// on which thread got there first. A face corner belongs to the block holding it at local
// coordinates 0..7 with at least one of them 0 (its "owner"); each owner has a slot of
// those 169 corners. A stored word is the bitwise NOT of the double's bits, so 0 means
// "not yet" (the NOT of a value is never 0: that would be an all-ones NaN).
class CornerCache {
public:
  static constexpr int kPerOwner = kBlock * kBlock * kBlock - (kBlock - 1) * (kBlock - 1) * (kBlock - 1);

  // Beyond this many owners (~16 MB of slots) nothing is shared: every block computes its
  // own face corners, as it would anyway (same values, bit for bit), and a huge job does
  // not pay for its slots in memory. The case-study vessel needs ~2.3k.
  static constexpr std::size_t kMaxOwners = 12288;

  explicit CornerCache(std::vector<BlockCoord> owners);

  // Owner slot of block b, or -1 (then its corners are not shared).
  std::int64_t owner(BlockCoord b) const;
  // Index in an owner's slot of its local corner (x, y, z) in 0..7, or -1 when no
  // coordinate is 0 (an inner corner, seen by this block only).
  static int face_index(int x, int y, int z) {
    if (z == 0) return y * kBlock + x;
    if (y == 0) return kBlock * kBlock + (z - 1) * kBlock + x;
    if (x == 0) return kBlock * kBlock + (kBlock - 1) * kBlock + (z - 1) * (kBlock - 1) + (y - 1);
    return -1;
  }
  bool load(std::int64_t cell, double& v) const {
    const std::uint64_t w = m_values[std::size_t(cell)].load(std::memory_order_relaxed);
    if (w == 0) return false;
    v = std::bit_cast<double>(~w);
    return true;
  }
  void store(std::int64_t cell, double v) {
    m_values[std::size_t(cell)].store(~std::bit_cast<std::uint64_t>(v), std::memory_order_relaxed);
  }

private:
  std::vector<BlockCoord> m_owners;
  std::vector<std::atomic<std::uint64_t>> m_values;
};

// The owners the blocks `todo` of `blocks` read: each block and its upper neighbours.
std::vector<BlockCoord> cache_owners(const std::vector<BlockCoord>& blocks, const std::vector<std::size_t>& todo);

// Per-thread scratch, reused across blocks (allocated once per worker).
struct Scratch {
  Scratch();
  std::vector<std::uint32_t> prims, leaf_prims;
  // Corner and edge slots of the current block; only the slots a block used are reset
  // after it (clearing all of them per block was a tenth of the meshing time).
  std::vector<double> values;
  std::vector<std::int32_t> edge_vertex;
  std::vector<std::int32_t> used_corners, used_edges;
  std::vector<std::array<int, 3>> leaves;
  // A leaf's pending corners and vertices, as arrays for the batch evaluation.
  std::vector<double> x, y, z, sum, gx, gy, gz;
  std::vector<std::int32_t> pending_corner;
  struct PendingVertex {
    std::uint32_t id;
    glm::dvec3 p0, p1;
    double f0, f1, t;
  };
  std::vector<PendingVertex> pending_vertex;
  std::vector<std::uint32_t> vertex_batch;  // the pending vertices sampled together
  struct CrossingCell {
    std::int8_t x, y, z;
    std::uint8_t mask, connect;
  };
  std::vector<CrossingCell> cells;
};

class BlockMesher {
public:
  BlockMesher(const Field& field, const Lattice& lat, BlockCoord block, Scratch& scratch, BlockMesh& out,
              CornerCache& cache);
  void run();

private:
  struct Polygon;

  static int corner_index(int x, int y, int z) { return (z * kCorners + y) * kCorners + x; }
  glm::dvec3 world(int x, int y, int z) const {
    return m_lat.corner(m_origin[0] + x, m_origin[1] + y, m_origin[2] + z);
  }
  std::int64_t shared_cell(int x, int y, int z) const;

  bool survives(double fmin, double fmax, const AABB& node) const;
  void cull_children(int x, int y, int z, int size);
  void leaf(const std::array<int, 3>& leaf);
  void corner_values(const std::array<int, 3>& leaf);
  void crossings(int x, int y, int z);
  std::uint32_t request_vertex(int x, int y, int z, int e, const double* f);
  void place_vertices();
  void clip_vertex(const Scratch::PendingVertex& v);
  void cell_corners(int x, int y, int z, double* f) const;
  void triangulate(Polygon& p, int x, int y, int z);
  void fan_around_centre(const Polygon& p, int x, int y, int z);
  double value_gradient(const glm::dvec3& p, glm::dvec3& grad) const;

  const Field& m_field;
  const Lattice& m_lat;
  BlockCoord m_block;
  std::int64_t m_origin[3];
  Scratch& m_s;
  BlockMesh& m_out;
  CornerCache& m_cache;
  std::int64_t m_owner[8];
};

}  // namespace bs::detail
