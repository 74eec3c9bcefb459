#include "mesh/polygonizer.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <cmath>
#include <limits>
#include <string>
#include <thread>

#include <glm/geometric.hpp>

#include "core/log.hpp"
#include "implicit/scalis_kernel.hpp"
#include "mesh/cube_topology.hpp"

namespace bs {
namespace {

using detail::BlockCoord;
using detail::BlockMesh;
using detail::EdgeKey;

constexpr int kBlock = 8;                 // cells per block edge
static_assert(kBlock == 8, "BlockMesher::shared_cell splits corner coordinates by shifts of 3");
constexpr int kCorners = kBlock + 1;      // corners per block edge
constexpr int kLeaf = 2;                  // cells per octree leaf edge
constexpr std::size_t kMinBlocksPerThread = 256;
constexpr double kIso = scalis::kIso;
constexpr double kBoundMargin = 0.02;     // relative slack on the interval bounds
constexpr double kEdgeClamp = 1e-3;       // crossing kept this far (relative) from corners
// Value given to corners outside the clip region: clearly outside the surface.
constexpr double kClipped = -kIso;

struct EdgeKeyHash {
  std::size_t operator()(const EdgeKey& k) const {
    std::uint64_t h = std::uint64_t(std::uint32_t(k.x)) * 0x9E3779B97F4A7C15ULL;
    h ^= (std::uint64_t(std::uint32_t(k.y)) + 0x632BE59BD9B4E019ULL + (h << 6) + (h >> 2));
    h ^= (std::uint64_t(std::uint32_t(k.z)) * 0xC2B2AE3D27D4EB4FULL + (h << 6) + (h >> 2));
    h ^= std::uint64_t(k.dir) * 0x165667B19E3779F9ULL;
    return std::size_t(h ^ (h >> 29));
  }
};

// The crossing on an edge from the linear guess t (values f0, f1 at the ends), given the
// field fq and its derivative dq (per edge length) at t: one Newton step, kept inside the
// half of the edge that holds the crossing (the secant there when Newton leaves it).
double refine_root(double f0, double f1, double t, double fq, double dq) {
  double a = 0.0, b = 1.0, fa = f0, fb = f1;
  if ((fq > kIso) == (f0 > kIso)) {
    a = t;
    fa = fq;
  } else {
    b = t;
    fb = fq;
  }
  double next = dq != 0.0 ? t - (fq - kIso) / dq : a - 1.0;
  if (!(next > a && next < b)) next = fb != fa ? a + (kIso - fa) / (fb - fa) * (b - a) : 0.5 * (a + b);
  return std::clamp(next, kEdgeClamp, 1.0 - kEdgeClamp);
}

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

AABB block_box(const Lattice& lat, BlockCoord b) {
  const glm::dvec3 lo = lat.corner(std::int64_t(b.x) * kBlock, std::int64_t(b.y) * kBlock,
                                   std::int64_t(b.z) * kBlock);
  const glm::dvec3 hi = lat.corner(std::int64_t(b.x + 1) * kBlock, std::int64_t(b.y + 1) * kBlock,
                                   std::int64_t(b.z + 1) * kBlock);
  return AABB{glm::vec3(lo), glm::vec3(hi)};
}

// Corner values shared by the blocks of one meshing job. The surface band is thin, so a
// good share of the corners a block evaluates lie on its faces, where up to 8 blocks need
// them (measured on the case-study vessel: 84.6k corner evaluations for 63.3k distinct
// corners without sharing). A corner's value depends only on the corner and the field
// (the primitives whose box holds it, summed in index order), so whichever block
// computes it first publishes the same bits as any other would: the mesh does not depend
// on which thread got there first. A face corner belongs to the block holding it at local
// coordinates 0..7 with at least one of them 0 (its "owner"); each owner has a slot of
// those 169 corners. A stored word is the bitwise NOT of the double's bits, so 0 means
// "not yet" (the NOT of a value is never 0: that would be an all-ones NaN). Gradients are
// not shared: only a minority of the corners need one.
class CornerCache {
public:
  static constexpr int kPerOwner = kBlock * kBlock * kBlock - (kBlock - 1) * (kBlock - 1) * (kBlock - 1);

  // Beyond this many owners (~16 MB of slots) nothing is shared: every block computes its
  // own face corners, as it would anyway (same values, bit for bit), and a huge job does
  // not pay for its slots in memory. The case-study vessel needs ~2.3k.
  static constexpr std::size_t kMaxOwners = 12288;

  explicit CornerCache(std::vector<BlockCoord> owners) : m_owners(std::move(owners)) {
    std::sort(m_owners.begin(), m_owners.end());
    m_owners.erase(std::unique(m_owners.begin(), m_owners.end()), m_owners.end());
    if (m_owners.size() > kMaxOwners) m_owners.clear();
    m_values = std::vector<std::atomic<std::uint64_t>>(m_owners.size() * kPerOwner);
  }

  // Owner slot of block b, or -1 (then its corners are not shared).
  std::int64_t owner(BlockCoord b) const {
    auto it = std::lower_bound(m_owners.begin(), m_owners.end(), b);
    return it != m_owners.end() && *it == b ? std::int64_t(it - m_owners.begin()) : -1;
  }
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
std::vector<BlockCoord> cache_owners(const std::vector<BlockCoord>& blocks, const std::vector<std::size_t>& todo) {
  std::vector<BlockCoord> owners;
  owners.reserve(todo.size() * 8);
  for (std::size_t i : todo)
    for (int c = 0; c < 8; ++c)
      owners.push_back({blocks[i].x + (c & 1), blocks[i].y + ((c >> 1) & 1), blocks[i].z + ((c >> 2) & 1)});
  return owners;
}

// Per-thread scratch, reused across blocks.
struct Scratch {
  std::vector<std::uint32_t> prims, leaf_prims;
  // Corner and edge slots of the current block; only the slots a block used are reset
  // after it (clearing all of them per block was a tenth of the meshing time).
  std::vector<double> values =
      std::vector<double>(kCorners * kCorners * kCorners, std::numeric_limits<double>::quiet_NaN());
  std::vector<std::int32_t> edge_vertex = std::vector<std::int32_t>(kCorners * kCorners * kCorners * 3, -1);
  std::vector<std::int32_t> used_corners, used_edges;
  std::vector<std::array<int, 3>> leaves;
};

class BlockMesher {
public:
  BlockMesher(const Field& field, const Lattice& lat, BlockCoord block, Scratch& scratch, BlockMesh& out,
              CornerCache& cache)
      : m_field(field), m_lat(lat), m_block(block), m_s(scratch), m_out(out), m_cache(cache) {
    m_origin[0] = std::int64_t(block.x) * kBlock;
    m_origin[1] = std::int64_t(block.y) * kBlock;
    m_origin[2] = std::int64_t(block.z) * kBlock;
    for (int c = 0; c < 8; ++c)
      m_owner[c] = cache.owner({block.x + (c & 1), block.y + ((c >> 1) & 1), block.z + ((c >> 2) & 1)});
  }

  void run() {
    m_out = BlockMesh{};
    const AABB box = block_box(m_lat, m_block);
    if (!box.overlaps(m_lat.clip)) return;
    m_field.query(box.expanded(float(m_lat.h) * 1e-3f), m_s.prims);
    if (m_s.prims.empty()) return;
    m_s.leaves.clear();
    cull(0, 0, 0, kBlock);
    if (m_s.leaves.empty()) return;
    struct Reset {
      Scratch& s;
      ~Reset() {
        for (std::int32_t c : s.used_corners) {
          s.values[std::size_t(c)] = std::numeric_limits<double>::quiet_NaN();
        }
        for (std::int32_t e : s.used_edges) s.edge_vertex[std::size_t(e)] = -1;
        s.used_corners.clear();
        s.used_edges.clear();
      }
    } reset{m_s};
    for (const auto& leaf : m_s.leaves) {
      // Primitives reaching this leaf: every one whose support holds a point of the leaf
      // overlaps its box, so values are the same (bit for bit, same order) as with the
      // block's list, only cheaper.
      const glm::dvec3 lo = world(leaf[0], leaf[1], leaf[2]);
      const glm::dvec3 hi = world(leaf[0] + kLeaf, leaf[1] + kLeaf, leaf[2] + kLeaf);
      const AABB leaf_box = AABB{glm::vec3(lo), glm::vec3(hi)}.expanded(float(m_lat.h) * 1e-3f);
      m_s.leaf_prims.clear();
      for (std::uint32_t id : m_s.prims)
        if (m_field.primitives()[id].box.overlaps(leaf_box)) m_s.leaf_prims.push_back(id);
      for (int dz = 0; dz < kLeaf; ++dz)
        for (int dy = 0; dy < kLeaf; ++dy)
          for (int dx = 0; dx < kLeaf; ++dx) cell(leaf[0] + dx, leaf[1] + dy, leaf[2] + dz);
    }
  }

private:
  static int corner_index(int x, int y, int z) { return (z * kCorners + y) * kCorners + x; }

  glm::dvec3 world(int x, int y, int z) const {
    return m_lat.corner(m_origin[0] + x, m_origin[1] + y, m_origin[2] + z);
  }

  // Octree over the block: keeps the leaves where the surface may pass.
  void cull(int x, int y, int z, int size) {
    const glm::dvec3 lo = world(x, y, z), hi = world(x + size, y + size, z + size);
    const AABB node{glm::vec3(lo), glm::vec3(hi)};
    if (!node.overlaps(m_lat.clip)) return;
    const glm::dvec3 centre = 0.5 * (lo + hi);
    const double reach = 0.5 * glm::length(hi - lo);
    double fmin = 0.0, fmax = 0.0;
    for (std::uint32_t id : m_s.prims) {
      const Primitive& prim = m_field.primitives()[id];
      if (!prim.box.overlaps(node)) continue;
      primitive_bounds(prim, centre, reach, fmin, fmax);
    }
    if (fmax + kBoundMargin * std::abs(fmax) + 1e-9 < kIso) return;  // all outside
    const bool fully_clipped_in = m_lat.clip.contains(node.min) && m_lat.clip.contains(node.max);
    if (fully_clipped_in && fmin - kBoundMargin * std::abs(fmin) > kIso) return;  // all inside
    if (size <= kLeaf) {
      m_s.leaves.push_back({x, y, z});
      return;
    }
    const int half = size / 2;
    for (int c = 0; c < 8; ++c)
      cull(x + (c & 1) * half, y + ((c >> 1) & 1) * half, z + ((c >> 2) & 1) * half, half);
  }

  // Value at a block corner, computed once. Only a minority of the corners touch an edge
  // the surface crosses, so the gradient (for the vertices) is computed apart, on demand.
  double value(int x, int y, int z) {
    const int ci = corner_index(x, y, z);
    double& v = m_s.values[ci];
    if (std::isnan(v)) {
      m_s.used_corners.push_back(ci);
      const std::int64_t shared = shared_cell(x, y, z);
      if (shared >= 0 && m_cache.load(shared, v)) return v;
      const glm::dvec3 p = world(x, y, z);
      if (m_lat.clipped(p)) {
        v = kClipped;
      } else {
        double sum = 0.0;
        // Skipping primitives whose box misses p changes nothing (they add exact zeros).
        // The primitives whose box holds p are the same whichever leaf lists them, so a
        // corner shared by leaves or blocks gets the same value, bit for bit.
        const glm::vec3 pf(p);
        const Primitive* prims = m_field.primitives().data();
        for (std::uint32_t id : m_s.leaf_prims) {
          const Primitive& prim = prims[id];
          if (prim.box.contains(pf)) sum += primitive_value(prim, p);
        }
        v = sum;
      }
      if (shared >= 0) m_cache.store(shared, v);
    }
    return v;
  }

  // Slot of corner (x, y, z) (0..kBlock) in the shared cache, or -1.
  std::int64_t shared_cell(int x, int y, int z) const {
    const int ox = x >> 3, oy = y >> 3, oz = z >> 3;
    const std::int64_t o = m_owner[ox | (oy << 1) | (oz << 2)];
    const int f = CornerCache::face_index(x & 7, y & 7, z & 7);
    if (o < 0 || f < 0) return -1;
    return o * CornerCache::kPerOwner + f;
  }

  // Field value and gradient (added to `grad`) at a point of the current leaf.
  double value_gradient(const glm::dvec3& p, glm::dvec3& grad) const {
    const glm::vec3 pf(p);
    const Primitive* prims = m_field.primitives().data();
    double sum = 0.0;
    for (std::uint32_t id : m_s.leaf_prims) {
      const Primitive& prim = prims[id];
      if (prim.box.contains(pf)) sum += primitive_value_gradient(prim, p, grad);
    }
    return sum;
  }

  void cell(int x, int y, int z) {
    double f[8];
    unsigned mask = 0;
    for (int c = 0; c < 8; ++c) {
      f[c] = value(x + (c & 1), y + ((c >> 1) & 1), z + ((c >> 2) & 1));
      if (f[c] > kIso) mask |= 1u << c;
    }
    if (mask == 0 || mask == 255) return;
    unsigned connect = 0;
    for (unsigned amb = cube::ambiguous_faces(mask); amb != 0; amb &= amb - 1) {
      const int face = std::countr_zero(amb);
      const auto& q = face_corners()[std::size_t(face)];
      if (cube::face_connects_inside(f[q[0]], f[q[1]], f[q[2]], f[q[3]], kIso)) connect |= 1u << face;
    }
    const cube::Loops& loops = cube::loops(mask, connect);
    for (int l = 0, at = 0; l < loops.count; at += loops.size[std::size_t(l)], ++l) {
      Polygon poly;
      poly.n = loops.size[std::size_t(l)];
      for (int i = 0; i < poly.n; ++i) {
        poly.edge[i] = loops.edges[std::size_t(at + i)];
        poly.vid[i] = edge_vertex(x, y, z, poly.edge[i], f);
      }
      triangulate(poly, x, y, z, f);
    }
  }

  // One loop of crossings of a cube: its edges (cube::) and vertex ids, in loop order.
  struct Polygon {
    int n = 0;
    int edge[cube::kEdges];
    std::uint32_t vid[cube::kEdges];
  };

  // Ear clipping, shortest chord first (loops are small, nearly planar and convex). A
  // chord between two vertices on one cube face is never drawn (cube_topology.hpp); when
  // every remaining ear would need one, the rest is fanned around a vertex at its centre.
  void triangulate(Polygon& p, int x, int y, int z, const double* f) {
    const auto& P = m_out.positions;
    while (p.n > 3) {
      int best = -1;
      float best_len = std::numeric_limits<float>::max();
      for (int i = 0; i < p.n; ++i) {
        const int a = (i + p.n - 1) % p.n, b = (i + 1) % p.n;
        if (cube::share_face(p.edge[a], p.edge[b])) continue;
        const glm::vec3 d = P[p.vid[a]] - P[p.vid[b]];
        const float len = glm::dot(d, d);
        if (len < best_len) best_len = len, best = i;
      }
      if (best < 0) {
        fan_around_centre(p, x, y, z, f);
        return;
      }
      const int a = (best + p.n - 1) % p.n, b = (best + 1) % p.n;
      m_out.indices.insert(m_out.indices.end(), {p.vid[a], p.vid[best], p.vid[b]});
      for (int i = best; i + 1 < p.n; ++i) {
        p.vid[i] = p.vid[i + 1];
        p.edge[i] = p.edge[i + 1];
      }
      --p.n;
    }
    m_out.indices.insert(m_out.indices.end(), {p.vid[0], p.vid[1], p.vid[2]});
  }

  // A vertex at the mean of the polygon's vertices, with the field's normal there, and a
  // triangle from it to each polygon edge. Such a vertex is inside the cube, never shared.
  void fan_around_centre(const Polygon& p, int x, int y, int z, const double* f) {
    glm::dvec3 c(0.0), mean_normal(0.0);
    for (int i = 0; i < p.n; ++i) {
      c += glm::dvec3(m_out.positions[p.vid[i]]);
      mean_normal += glm::dvec3(m_out.normals[p.vid[i]]);
    }
    c /= double(p.n);
    glm::dvec3 normal = mean_normal;
    bool clipped = false;
    for (int k = 0; k < 8; ++k) clipped = clipped || f[k] == kClipped;
    if (!clipped) {
      glm::dvec3 grad(0.0);
      value_gradient(c, grad);
      if (glm::length(grad) > 1e-30) normal = -grad;
    }
    if (!(glm::length(normal) > 1e-30)) {
      // Newell's normal of the polygon: its orientation is the surface's.
      normal = glm::dvec3(0.0);
      for (int i = 0; i < p.n; ++i)
        normal += glm::cross(glm::dvec3(m_out.positions[p.vid[i]]), glm::dvec3(m_out.positions[p.vid[(i + 1) % p.n]]));
    }
    const std::uint32_t centre = std::uint32_t(m_out.positions.size());
    m_out.positions.push_back(glm::vec3(c));
    m_out.normals.push_back(glm::normalize(glm::vec3(normal)));
    m_out.keys.push_back(EdgeKey{std::int32_t(m_origin[0] + x), std::int32_t(m_origin[1] + y),
                                 std::int32_t(m_origin[2] + z), std::uint8_t(0)});
    m_out.shared.push_back(0);
    for (int i = 0; i < p.n; ++i) m_out.indices.insert(m_out.indices.end(), {centre, p.vid[i], p.vid[(i + 1) % p.n]});
  }

  static const std::array<std::array<int, 4>, cube::kFaces>& face_corners() {
    static const std::array<std::array<int, 4>, cube::kFaces> q = [] {
      std::array<std::array<int, 4>, cube::kFaces> out{};
      for (int face = 0; face < cube::kFaces; ++face) out[std::size_t(face)] = cube::face_corners(face);
      return out;
    }();
    return q;
  }

  // Vertex on cube edge `e` (cube_topology.hpp) of cell (x, y, z), corner values f.
  std::uint32_t edge_vertex(int x, int y, int z, int e, const double* f) {
    const int lo_c = cube::edge_lower(e), axis = cube::edge_axis(e), dir = 1 << axis;
    const int lx = x + (lo_c & 1), ly = y + ((lo_c >> 1) & 1), lz = z + ((lo_c >> 2) & 1);
    const int slot_index = corner_index(lx, ly, lz) * 3 + axis;
    std::int32_t& slot = m_s.edge_vertex[std::size_t(slot_index)];
    if (slot >= 0) return std::uint32_t(slot);
    m_s.used_edges.push_back(slot_index);
    const int hi_c = lo_c | dir;
    const double f0 = f[lo_c], f1 = f[hi_c];
    const glm::dvec3 p0 = world(lx, ly, lz);
    const glm::dvec3 p1 = world(lx + (dir & 1), ly + ((dir >> 1) & 1), lz + ((dir >> 2) & 1));
    double t = std::clamp((kIso - f0) / (f1 - f0), kEdgeClamp, 1.0 - kEdgeClamp);
    glm::dvec3 normal(0.0);
    const bool clip_edge = f0 == kClipped || f1 == kClipped;
    if (!clip_edge) {
      // One sample at the linear guess gives the normal and a Newton step: half as many
      // field samples with a gradient as taking them at the edge's ends.
      glm::dvec3 grad(0.0);
      const double fq = value_gradient(p0 + t * (p1 - p0), grad);
      if (m_lat.refine) t = refine_root(f0, f1, t, fq, glm::dot(grad, p1 - p0));
      normal = -grad;
    } else if ((f0 > kIso) != (f1 > kIso)) {
      // The clip region cuts the surface here. The vertex goes where the edge leaves the
      // clip box (a flat cap, with the clip face's normal), unless the real surface comes
      // first along the edge.
      const bool out_is_1 = f1 == kClipped;
      const glm::dvec3 pin = out_is_1 ? p0 : p1, pout = out_is_1 ? p1 : p0;
      const double fin = out_is_1 ? f0 : f1;
      double t_exit = 1.0;
      int axis = 0;
      double side = 1.0;
      for (int a = 0; a < 3; ++a) {
        const double d = pout[a] - pin[a];
        if (pout[a] < m_lat.clip.min[a] && d != 0.0) {
          const double ta = (m_lat.clip.min[a] - pin[a]) / d;
          if (ta < t_exit) t_exit = ta, axis = a, side = -1.0;
        } else if (pout[a] > m_lat.clip.max[a] && d != 0.0) {
          const double ta = (m_lat.clip.max[a] - pin[a]) / d;
          if (ta < t_exit) t_exit = ta, axis = a, side = 1.0;
        }
      }
      double freal = 0.0;
      for (std::uint32_t id : m_s.leaf_prims) freal += primitive_value(m_field.primitives()[id], pout);
      double t_in = t_exit;
      if (freal <= kIso && freal != fin) t_in = std::min(t_exit, (kIso - fin) / (freal - fin));
      if (t_in < t_exit) {
        glm::dvec3 grad(0.0);
        const glm::dvec3 x1 = pin + t_in * (pout - pin);
        for (std::uint32_t id : m_s.leaf_prims)
          primitive_value_gradient(m_field.primitives()[id], x1, grad);
        normal = -grad;
      } else {
        normal[axis] = side;
      }
      t = std::clamp(out_is_1 ? t_in : 1.0 - t_in, kEdgeClamp, 1.0 - kEdgeClamp);
    }
    const double len = glm::length(normal);
    if (!(len > 1e-30)) normal = (f0 > kIso) ? (p1 - p0) : (p0 - p1);  // inside -> outside
    const glm::vec3 pos(p0 + t * (p1 - p0));
    const std::uint32_t id = std::uint32_t(m_out.positions.size());
    m_out.positions.push_back(pos);
    m_out.normals.push_back(glm::normalize(glm::vec3(normal)));
    m_out.keys.push_back(EdgeKey{std::int32_t(m_origin[0] + lx), std::int32_t(m_origin[1] + ly),
                                 std::int32_t(m_origin[2] + lz), std::uint8_t(dir)});
    // On a block face (a coordinate the edge does not move along is 0 or kBlock): the
    // neighbour block may make the same vertex.
    bool shared = false;
    const int local[3] = {lx, ly, lz};
    for (int a = 0; a < 3; ++a)
      if (!((dir >> a) & 1) && (local[a] == 0 || local[a] == kBlock)) shared = true;
    m_out.shared.push_back(shared ? 1 : 0);
    slot = std::int32_t(id);
    return id;
  }

  const Field& m_field;
  const Lattice& m_lat;
  BlockCoord m_block;
  std::int64_t m_origin[3];
  Scratch& m_s;
  BlockMesh& m_out;
  CornerCache& m_cache;
  std::int64_t m_owner[8];
};

// Blocks overlapping the support of some positive primitive, inside the clip, sorted.
std::vector<BlockCoord> candidate_blocks(const Field& field, const Lattice& lat) {
  std::vector<BlockCoord> blocks;
  const double bs = lat.h * kBlock;
  for (const Primitive& p : field.primitives()) {
    if (p.weight <= 0.0 || !p.box.overlaps(lat.clip)) continue;
    const glm::vec3 lo = glm::max(p.box.min, lat.clip.min), hi = glm::min(p.box.max, lat.clip.max);
    const auto b0 = glm::ivec3(glm::floor(glm::dvec3(lo) / bs));
    const auto b1 = glm::ivec3(glm::floor(glm::dvec3(hi) / bs));
    for (int z = b0.z; z <= b1.z; ++z)
      for (int y = b0.y; y <= b1.y; ++y)
        for (int x = b0.x; x <= b1.x; ++x) blocks.push_back({x, y, z});
  }
  std::sort(blocks.begin(), blocks.end());
  blocks.erase(std::unique(blocks.begin(), blocks.end()), blocks.end());
  return blocks;
}

// Meshes `todo` (indices into `blocks`) into `results`; false when cancelled.
bool mesh_blocks(const Field& field, const Lattice& lat, const std::vector<BlockCoord>& blocks,
                 const std::vector<std::size_t>& todo, std::vector<BlockMesh*>& results,
                 const PolygonizeSettings& settings) {
  CornerCache cache(cache_owners(blocks, todo));
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  auto worker = [&](bool reporter) {
    Scratch scratch;
    for (;;) {
      if (settings.job.cancelled()) {
        stop = true;
        return;
      }
      const std::size_t i = next.fetch_add(1);
      if (i >= todo.size()) return;
      BlockMesher(field, lat, blocks[todo[i]], scratch, *results[i], cache).run();
      // Only the calling thread reports, so the callback never runs concurrently.
      if (reporter && (i % 16 == 0)) settings.job.report(float(i) / float(todo.size()));
    }
  };
  // Small jobs (a cell: ~200 blocks, ~2 ms) stay on the calling thread: on a busy 2-core
  // board the second thread's start and scheduling latency costs more than it saves.
  const unsigned extra = todo.size() >= kMinBlocksPerThread ? std::min(7u, std::max(1u, settings.threads) - 1) : 0;
  std::vector<std::thread> threads;
  for (unsigned t = 0; t < extra; ++t) threads.emplace_back(worker, false);
  worker(true);
  for (auto& t : threads) t.join();
  if (stop || settings.job.cancelled()) return false;
  settings.job.report(1.0f);
  return true;
}

constexpr std::uint32_t kEmptySlot = std::numeric_limits<std::uint32_t>::max();

TriMesh assemble(const std::vector<const BlockMesh*>& meshes) {
  TriMesh mesh;
  std::size_t nv = 0, ni = 0, nshared = 0;
  for (const BlockMesh* b : meshes) {
    nv += b->positions.size();
    ni += b->indices.size();
    for (auto s : b->shared) nshared += s;
  }
  mesh.positions.reserve(nv);
  mesh.normals.reserve(nv);
  mesh.indices.reserve(ni);
  // Lookups only: indices are assigned in block order, never by table iteration. An
  // open-addressing table (linear probing, at most half full) rather than a node-based
  // map: one allocation instead of one per shared vertex.
  std::size_t capacity = 16;
  while (capacity < 2 * nshared) capacity *= 2;
  struct Slot {
    EdgeKey key;
    std::uint32_t index = kEmptySlot;
  };
  std::vector<Slot> welded(capacity);
  const EdgeKeyHash hash;
  std::vector<std::uint32_t> remap;
  for (const BlockMesh* b : meshes) {
    remap.resize(b->positions.size());
    for (std::size_t v = 0; v < b->positions.size(); ++v) {
      if (b->shared[v]) {
        const EdgeKey& key = b->keys[v];
        std::size_t at = hash(key) & (capacity - 1);
        while (welded[at].index != kEmptySlot && !(welded[at].key == key)) at = (at + 1) & (capacity - 1);
        if (welded[at].index != kEmptySlot) {
          remap[v] = welded[at].index;
          continue;
        }
        welded[at].key = key;
        welded[at].index = remap[v] = std::uint32_t(mesh.positions.size());
      } else {
        remap[v] = std::uint32_t(mesh.positions.size());
      }
      mesh.positions.push_back(b->positions[v]);
      mesh.normals.push_back(b->normals[v]);
    }
    for (std::uint32_t i : b->indices) mesh.indices.push_back(remap[i]);
  }
  return mesh;
}

// The lattice for `settings`, or nullopt when there is nothing to mesh.
std::optional<Lattice> make_lattice(const Field& field, const PolygonizeSettings& settings, float cell) {
  if (!field.has_positive()) return std::nullopt;
  Lattice lat;
  lat.refine = settings.refine;
  // Without a clip region nothing is clipped: outside every positive support the field
  // is <= 0 anyway, and a clip that followed the field's bounds would move with every edit
  // (changing blocks the edit did not touch).
  AABB region = field.bounds();
  lat.clip = AABB{glm::vec3(-std::numeric_limits<float>::max()), glm::vec3(std::numeric_limits<float>::max())};
  if (!settings.bounds.empty()) {
    const AABB& b = settings.bounds;
    region = AABB{glm::max(region.min, b.min), glm::min(region.max, b.max)};
    if (region.empty()) return std::nullopt;
    lat.clip = b;
  }
  double h = cell > 0.0f && std::isfinite(cell) ? cell : default_cell_size(field);
  const glm::vec3 ext = region.size();
  const double longest = std::max({ext.x, ext.y, ext.z});
  if (!(h > 0.0) || !std::isfinite(longest)) return std::nullopt;
  if (longest / h > kMaxCellsPerAxis) {
    log::warn("polygonize: cell size " + std::to_string(h) + " coarsened to keep " +
              std::to_string(kMaxCellsPerAxis) + " cells per axis");
    h = longest / kMaxCellsPerAxis;
  }
  const glm::vec3 far = glm::max(glm::abs(region.min), glm::abs(region.max));
  if (std::max({far.x, far.y, far.z}) / h > 1e9) {
    log::warn("polygonize: field too far from the origin for its cell size; nothing meshed");
    return std::nullopt;
  }
  lat.h = h;
  // A clip face on a lattice plane, up to rounding, cuts there: corners a hair outside it
  // (6 * float(1/6) > 1) would otherwise count as clipped, and the cut would move a whole
  // cell inward (the cubes chamfer the rim across the cell).
  if (!settings.bounds.empty()) lat.clip = settings.bounds.expanded(float(1e-4 * h));
  return lat;
}

}  // namespace

float default_cell_size(const Field& field) {
  const glm::vec3 ext = field.bounds().size();
  const float longest = std::max({ext.x, ext.y, ext.z});
  return std::max(field.min_radius() / 3.0f, longest / 256.0f);
}

std::optional<TriMesh> polygonize(const Field& field, const PolygonizeSettings& settings) {
  if (settings.job.cancelled()) return std::nullopt;
  const auto lat = make_lattice(field, settings, settings.cell_size);
  if (!lat) return TriMesh{};
  const std::vector<BlockCoord> blocks = candidate_blocks(field, *lat);
  std::vector<BlockMesh> meshes(blocks.size());
  std::vector<std::size_t> todo(blocks.size());
  std::vector<BlockMesh*> out(blocks.size());
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    todo[i] = i;
    out[i] = &meshes[i];
  }
  if (!mesh_blocks(field, *lat, blocks, todo, out, settings)) return std::nullopt;
  std::vector<const BlockMesh*> ordered(meshes.size());
  for (std::size_t i = 0; i < meshes.size(); ++i) ordered[i] = &meshes[i];
  return assemble(ordered);
}

IncrementalPolygonizer::IncrementalPolygonizer(PolygonizeSettings settings)
    : m_settings(std::move(settings)), m_cell_size(m_settings.cell_size) {}
IncrementalPolygonizer::~IncrementalPolygonizer() = default;
IncrementalPolygonizer::IncrementalPolygonizer(IncrementalPolygonizer&&) noexcept = default;
IncrementalPolygonizer& IncrementalPolygonizer::operator=(IncrementalPolygonizer&&) noexcept = default;

void IncrementalPolygonizer::reset() {
  m_cache.clear();
  m_cell_size = m_settings.cell_size;
  m_last_meshed = 0;
}

std::optional<TriMesh> IncrementalPolygonizer::update(const Field& field, std::span<const AABB> dirty) {
  if (m_settings.job.cancelled()) return std::nullopt;
  m_last_meshed = 0;
  if (!field.has_positive()) {
    m_cache.clear();
    return TriMesh{};
  }
  if (!(m_cell_size > 0.0f)) m_cell_size = default_cell_size(field);
  const auto lat = make_lattice(field, m_settings, m_cell_size);
  if (!lat) {
    m_cache.clear();
    return TriMesh{};
  }
  // The lattice may have been coarsened: a different h invalidates every cached block.
  if (float(lat->h) != m_cell_size) {
    m_cache.clear();
    m_cell_size = float(lat->h);
  }
  const std::vector<BlockCoord> blocks = candidate_blocks(field, *lat);
  std::map<BlockCoord, BlockMesh> cache;
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    const AABB box = block_box(*lat, blocks[i]).expanded(float(lat->h) * 1e-3f);
    auto it = m_cache.find(blocks[i]);
    bool reuse = it != m_cache.end();
    for (const AABB& d : dirty)
      if (reuse && d.overlaps(box)) reuse = false;
    if (reuse) {
      cache.emplace(blocks[i], std::move(it->second));
    } else {
      cache.emplace(blocks[i], BlockMesh{});
      todo.push_back(i);
    }
  }
  std::vector<BlockMesh*> out;
  out.reserve(todo.size());
  for (std::size_t i : todo) out.push_back(&cache[blocks[i]]);
  if (!mesh_blocks(field, *lat, blocks, todo, out, m_settings)) {
    // The half-done blocks must not be reused: drop them, keep the clean ones.
    for (std::size_t i : todo) cache.erase(blocks[i]);
    m_cache = std::move(cache);
    return std::nullopt;
  }
  m_last_meshed = todo.size();
  m_cache = std::move(cache);
  std::vector<const BlockMesh*> ordered;
  ordered.reserve(m_cache.size());
  for (const auto& [coord, mesh] : m_cache) ordered.push_back(&mesh);
  return assemble(ordered);
}

}  // namespace bs
