#include "mesh/block_mesher.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "implicit/primitive_batch.hpp"
#include "implicit/scalis_kernel.hpp"
#include "mesh/cube_topology.hpp"

namespace bs::detail {
namespace {

static_assert(kBlock == 8, "BlockMesher::shared_cell splits corner coordinates by shifts of 3");
constexpr double kIso = scalis::kIso;
constexpr double kBoundMargin = 0.02;  // relative slack on the interval bounds
constexpr double kEdgeClamp = 1e-3;    // crossing kept this far (relative) from corners
// Value given to corners outside the clip region: clearly outside the surface.
constexpr double kClipped = -kIso;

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

const std::array<std::array<int, 4>, cube::kFaces>& face_corners() {
  static const std::array<std::array<int, 4>, cube::kFaces> q = [] {
    std::array<std::array<int, 4>, cube::kFaces> out{};
    for (int face = 0; face < cube::kFaces; ++face) out[std::size_t(face)] = cube::face_corners(face);
    return out;
  }();
  return q;
}

// The ambiguous faces of a crossing cell whose inside corners the asymptotic decider joins.
unsigned connected_faces(unsigned mask, const double* f) {
  unsigned connect = 0;
  for (unsigned amb = cube::ambiguous_faces(mask); amb != 0; amb &= amb - 1) {
    const int face = std::countr_zero(amb);
    const auto& q = face_corners()[std::size_t(face)];
    if (cube::face_connects_inside(f[q[0]], f[q[1]], f[q[2]], f[q[3]], kIso)) connect |= 1u << face;
  }
  return connect;
}

}  // namespace

AABB block_box(const Lattice& lat, BlockCoord b) {
  const glm::dvec3 lo = lat.corner(std::int64_t(b.x) * kBlock, std::int64_t(b.y) * kBlock,
                                   std::int64_t(b.z) * kBlock);
  const glm::dvec3 hi = lat.corner(std::int64_t(b.x + 1) * kBlock, std::int64_t(b.y + 1) * kBlock,
                                   std::int64_t(b.z + 1) * kBlock);
  return AABB{glm::vec3(lo), glm::vec3(hi)};
}

CornerCache::CornerCache(std::vector<BlockCoord> owners) : m_owners(std::move(owners)) {
  std::sort(m_owners.begin(), m_owners.end());
  m_owners.erase(std::unique(m_owners.begin(), m_owners.end()), m_owners.end());
  if (m_owners.size() > kMaxOwners) m_owners.clear();
  m_values = std::vector<std::atomic<std::uint64_t>>(m_owners.size() * kPerOwner);
}

std::int64_t CornerCache::owner(BlockCoord b) const {
  auto it = std::lower_bound(m_owners.begin(), m_owners.end(), b);
  return it != m_owners.end() && *it == b ? std::int64_t(it - m_owners.begin()) : -1;
}

std::vector<BlockCoord> cache_owners(const std::vector<BlockCoord>& blocks, const std::vector<std::size_t>& todo) {
  std::vector<BlockCoord> owners;
  owners.reserve(todo.size() * 8);
  for (std::size_t i : todo)
    for (int c = 0; c < 8; ++c)
      owners.push_back({blocks[i].x + (c & 1), blocks[i].y + ((c >> 1) & 1), blocks[i].z + ((c >> 2) & 1)});
  return owners;
}

Scratch::Scratch()
    : values(kCorners * kCorners * kCorners, std::numeric_limits<double>::quiet_NaN()),
      edge_vertex(kCorners * kCorners * kCorners * 3, -1) {}

// One loop of crossings of a cube: its edges (cube::) and vertex ids, in loop order.
struct BlockMesher::Polygon {
  int n = 0;
  int edge[cube::kEdges];
  std::uint32_t vid[cube::kEdges];
};

BlockMesher::BlockMesher(const Field& field, const Lattice& lat, BlockCoord block, Scratch& scratch,
                         BlockMesh& out, CornerCache& cache)
    : m_field(field), m_lat(lat), m_block(block), m_s(scratch), m_out(out), m_cache(cache) {
  m_origin[0] = std::int64_t(block.x) * kBlock;
  m_origin[1] = std::int64_t(block.y) * kBlock;
  m_origin[2] = std::int64_t(block.z) * kBlock;
  for (int c = 0; c < 8; ++c)
    m_owner[c] = cache.owner({block.x + (c & 1), block.y + ((c >> 1) & 1), block.z + ((c >> 2) & 1)});
}

void BlockMesher::run() {
  m_out = BlockMesh{};
  const AABB box = block_box(m_lat, m_block);
  if (!box.overlaps(m_lat.clip)) return;
  m_field.query(box.expanded(float(m_lat.h) * 1e-3f), m_s.prims);
  if (m_s.prims.empty()) return;
  m_s.leaves.clear();
  const glm::dvec3 lo = world(0, 0, 0), hi = world(kBlock, kBlock, kBlock);
  double fmin = 0.0, fmax = 0.0;
  for (std::uint32_t id : m_s.prims) {
    const Primitive& prim = m_field.primitives()[id];
    if (prim.box.overlaps(box)) primitive_bounds(prim, lo, hi, fmin, fmax);
  }
  if (!survives(fmin, fmax, box)) return;
  cull_children(0, 0, 0, kBlock);
  if (m_s.leaves.empty()) return;
  struct Reset {
    Scratch& s;
    ~Reset() {
      for (std::int32_t c : s.used_corners) s.values[std::size_t(c)] = std::numeric_limits<double>::quiet_NaN();
      for (std::int32_t e : s.used_edges) s.edge_vertex[std::size_t(e)] = -1;
      s.used_corners.clear();
      s.used_edges.clear();
    }
  } reset{m_s};
  for (const auto& l : m_s.leaves) leaf(l);
}

std::int64_t BlockMesher::shared_cell(int x, int y, int z) const {
  const int ox = x >> 3, oy = y >> 3, oz = z >> 3;
  const std::int64_t o = m_owner[ox | (oy << 1) | (oz << 2)];
  const int f = CornerCache::face_index(x & 7, y & 7, z & 7);
  if (o < 0 || f < 0) return -1;
  return o * CornerCache::kPerOwner + f;
}

// False when the bounds [fmin, fmax] of a node prove it all outside, or all inside (the
// latter only where the clip region holds the whole node).
bool BlockMesher::survives(double fmin, double fmax, const AABB& node) const {
  if (fmax + kBoundMargin * std::abs(fmax) + 1e-9 < kIso) return false;
  const bool fully_clipped_in = m_lat.clip.contains(node.min) && m_lat.clip.contains(node.max);
  return !(fully_clipped_in && fmin - kBoundMargin * std::abs(fmin) > kIso);
}

// The octree below a node that survived: its 8 children are bounded together, each with
// the primitives whose box overlaps it (in index order, as one child at a time would).
void BlockMesher::cull_children(int x, int y, int z, int size) {
  if (size <= kLeaf) {
    m_s.leaves.push_back({x, y, z});
    return;
  }
  const int half = size / 2;
  struct Child {
    glm::dvec3 lo, hi;
    AABB box;
    bool in_clip;
    double fmin = 0.0, fmax = 0.0;
  };
  Child c[8];
  for (int k = 0; k < 8; ++k) {
    const int cx = x + (k & 1) * half, cy = y + ((k >> 1) & 1) * half, cz = z + ((k >> 2) & 1) * half;
    c[k].lo = world(cx, cy, cz);
    c[k].hi = world(cx + half, cy + half, cz + half);
    c[k].box = AABB{glm::vec3(c[k].lo), glm::vec3(c[k].hi)};
    c[k].in_clip = c[k].box.overlaps(m_lat.clip);
  }
  double lx[8], ly[8], lz[8], hx[8], hy[8], hz[8], fmin[8], fmax[8];
  int which[8];
  for (std::uint32_t id : m_s.prims) {
    const Primitive& prim = m_field.primitives()[id];
    std::size_t n = 0;
    for (int k = 0; k < 8; ++k) {
      if (!c[k].in_clip || !prim.box.overlaps(c[k].box)) continue;
      lx[n] = c[k].lo.x, ly[n] = c[k].lo.y, lz[n] = c[k].lo.z;
      hx[n] = c[k].hi.x, hy[n] = c[k].hi.y, hz[n] = c[k].hi.z;
      fmin[n] = c[k].fmin, fmax[n] = c[k].fmax;
      which[n++] = k;
    }
    add_primitive_bounds(prim, n, lx, ly, lz, hx, hy, hz, fmin, fmax);
    for (std::size_t i = 0; i < n; ++i) {
      c[which[i]].fmin = fmin[i];
      c[which[i]].fmax = fmax[i];
    }
  }
  for (int k = 0; k < 8; ++k)
    if (c[k].in_clip && survives(c[k].fmin, c[k].fmax, c[k].box))
      cull_children(x + (k & 1) * half, y + ((k >> 1) & 1) * half, z + ((k >> 2) & 1) * half, half);
}

void BlockMesher::leaf(const std::array<int, 3>& leaf) {
  // Primitives reaching this leaf: every one whose support holds a point of the leaf
  // overlaps its box, so values are the same (bit for bit, same order) as with the
  // block's list, only cheaper.
  const glm::dvec3 lo = world(leaf[0], leaf[1], leaf[2]);
  const glm::dvec3 hi = world(leaf[0] + kLeaf, leaf[1] + kLeaf, leaf[2] + kLeaf);
  const AABB leaf_box = AABB{glm::vec3(lo), glm::vec3(hi)}.expanded(float(m_lat.h) * 1e-3f);
  m_s.leaf_prims.clear();
  for (std::uint32_t id : m_s.prims)
    if (m_field.primitives()[id].box.overlaps(leaf_box)) m_s.leaf_prims.push_back(id);
  corner_values(leaf);
  m_s.cells.clear();
  m_s.pending_vertex.clear();
  for (int dz = 0; dz < kLeaf; ++dz)
    for (int dy = 0; dy < kLeaf; ++dy)
      for (int dx = 0; dx < kLeaf; ++dx) crossings(leaf[0] + dx, leaf[1] + dy, leaf[2] + dz);
  place_vertices();
  for (const Scratch::CrossingCell& c : m_s.cells) {
    double f[8];
    cell_corners(c.x, c.y, c.z, f);
    const cube::Loops& loops = cube::loops(c.mask, c.connect);
    for (int l = 0, at = 0; l < loops.count; at += loops.size[std::size_t(l)], ++l) {
      Polygon poly;
      poly.n = loops.size[std::size_t(l)];
      for (int i = 0; i < poly.n; ++i) {
        poly.edge[i] = loops.edges[std::size_t(at + i)];
        poly.vid[i] = request_vertex(c.x, c.y, c.z, poly.edge[i], f);
      }
      triangulate(poly, c.x, c.y, c.z);
    }
  }
}

// The leaf's corner values not known yet, primitive by primitive over all of them. A
// primitive whose support misses a corner adds an exact zero there, so the sums have the
// bits of a corner-by-corner loop over the primitives whose box holds the corner.
void BlockMesher::corner_values(const std::array<int, 3>& leaf) {
  m_s.pending_corner.clear();
  m_s.x.clear();
  m_s.y.clear();
  m_s.z.clear();
  for (int dz = 0; dz <= kLeaf; ++dz)
    for (int dy = 0; dy <= kLeaf; ++dy)
      for (int dx = 0; dx <= kLeaf; ++dx) {
        const int x = leaf[0] + dx, y = leaf[1] + dy, z = leaf[2] + dz;
        const int ci = corner_index(x, y, z);
        double& v = m_s.values[std::size_t(ci)];
        if (!std::isnan(v)) continue;
        m_s.used_corners.push_back(ci);
        const std::int64_t shared = shared_cell(x, y, z);
        if (shared >= 0 && m_cache.load(shared, v)) continue;
        const glm::dvec3 p = world(x, y, z);
        if (m_lat.clipped(p)) {
          v = kClipped;
          if (shared >= 0) m_cache.store(shared, v);
          continue;
        }
        m_s.pending_corner.push_back(ci);
        m_s.x.push_back(p.x);
        m_s.y.push_back(p.y);
        m_s.z.push_back(p.z);
      }
  const std::size_t n = m_s.pending_corner.size();
  if (n == 0) return;
  m_s.sum.assign(n, 0.0);
  for (std::uint32_t id : m_s.leaf_prims)
    add_primitive_values(m_field.primitives()[id], n, m_s.x.data(), m_s.y.data(), m_s.z.data(), m_s.sum.data());
  for (std::size_t i = 0; i < n; ++i) {
    const int ci = m_s.pending_corner[i];
    m_s.values[std::size_t(ci)] = m_s.sum[i];
    const int x = ci % kCorners, y = (ci / kCorners) % kCorners, z = ci / (kCorners * kCorners);
    const std::int64_t shared = shared_cell(x, y, z);
    if (shared >= 0) m_cache.store(shared, m_s.sum[i]);
  }
}

void BlockMesher::cell_corners(int x, int y, int z, double* f) const {
  for (int c = 0; c < 8; ++c)
    f[c] = m_s.values[std::size_t(corner_index(x + (c & 1), y + ((c >> 1) & 1), z + ((c >> 2) & 1)))];
}

// A crossing cell: its loops' vertices are requested now (placed by place_vertices), its
// triangles made once they are.
void BlockMesher::crossings(int x, int y, int z) {
  double f[8];
  cell_corners(x, y, z, f);
  unsigned mask = 0;
  for (int c = 0; c < 8; ++c)
    if (f[c] > kIso) mask |= 1u << c;
  if (mask == 0 || mask == 255) return;
  const unsigned connect = connected_faces(mask, f);
  m_s.cells.push_back({std::int8_t(x), std::int8_t(y), std::int8_t(z), std::uint8_t(mask), std::uint8_t(connect)});
  const cube::Loops& loops = cube::loops(mask, connect);
  const int total = loops.size[0] + loops.size[1] + loops.size[2] + loops.size[3];
  for (int i = 0; i < total; ++i) request_vertex(x, y, z, loops.edges[std::size_t(i)], f);
}

// The vertex on cube edge `e` (cube_topology.hpp) of cell (x, y, z), corner values f: its
// id, made (and queued for place_vertices) on the first request.
std::uint32_t BlockMesher::request_vertex(int x, int y, int z, int e, const double* f) {
  const int lo_c = cube::edge_lower(e), axis = cube::edge_axis(e), dir = 1 << axis;
  const int lx = x + (lo_c & 1), ly = y + ((lo_c >> 1) & 1), lz = z + ((lo_c >> 2) & 1);
  const int slot_index = corner_index(lx, ly, lz) * 3 + axis;
  std::int32_t& slot = m_s.edge_vertex[std::size_t(slot_index)];
  if (slot >= 0) return std::uint32_t(slot);
  m_s.used_edges.push_back(slot_index);
  const double f0 = f[lo_c], f1 = f[lo_c | dir];
  const glm::dvec3 p0 = world(lx, ly, lz);
  const glm::dvec3 p1 = world(lx + (dir & 1), ly + ((dir >> 1) & 1), lz + ((dir >> 2) & 1));
  const double t = std::clamp((kIso - f0) / (f1 - f0), kEdgeClamp, 1.0 - kEdgeClamp);
  const std::uint32_t id = std::uint32_t(m_out.positions.size());
  m_out.positions.emplace_back(0.0f);
  m_out.normals.emplace_back(0.0f);
  m_out.keys.push_back(EdgeKey{std::int32_t(m_origin[0] + lx), std::int32_t(m_origin[1] + ly),
                               std::int32_t(m_origin[2] + lz), std::uint8_t(dir)});
  // On a block face (a coordinate the edge does not move along is 0 or kBlock): the
  // neighbour block may make the same vertex.
  bool shared = false;
  const int local[3] = {lx, ly, lz};
  for (int a = 0; a < 3; ++a)
    if (!((dir >> a) & 1) && (local[a] == 0 || local[a] == kBlock)) shared = true;
  m_out.shared.push_back(shared ? 1 : 0);
  m_s.pending_vertex.push_back({id, p0, p1, f0, f1, t});
  slot = std::int32_t(id);
  return id;
}

// Positions and normals of the leaf's new vertices. One sample at the linear guess gives
// the normal and a Newton step (half as many samples with a gradient as taking them at
// both ends of each crossed edge); all of them go through the batch evaluation together.
void BlockMesher::place_vertices() {
  m_s.x.clear();
  m_s.y.clear();
  m_s.z.clear();
  std::vector<std::uint32_t>& which = m_s.vertex_batch;
  which.clear();
  for (std::uint32_t k = 0; k < m_s.pending_vertex.size(); ++k) {
    const Scratch::PendingVertex& v = m_s.pending_vertex[k];
    if (v.f0 == kClipped || v.f1 == kClipped) {
      clip_vertex(v);
      continue;
    }
    const glm::dvec3 q = v.p0 + v.t * (v.p1 - v.p0);
    m_s.x.push_back(q.x);
    m_s.y.push_back(q.y);
    m_s.z.push_back(q.z);
    which.push_back(k);
  }
  const std::size_t n = which.size();
  if (n == 0) return;
  m_s.sum.assign(n, 0.0);
  m_s.gx.assign(n, 0.0);
  m_s.gy.assign(n, 0.0);
  m_s.gz.assign(n, 0.0);
  for (std::uint32_t id : m_s.leaf_prims)
    add_primitive_value_gradients(m_field.primitives()[id], n, m_s.x.data(), m_s.y.data(), m_s.z.data(),
                                  m_s.sum.data(), m_s.gx.data(), m_s.gy.data(), m_s.gz.data());
  for (std::size_t i = 0; i < n; ++i) {
    const Scratch::PendingVertex& v = m_s.pending_vertex[which[i]];
    const glm::dvec3 grad(m_s.gx[i], m_s.gy[i], m_s.gz[i]);
    double t = v.t;
    if (m_lat.refine) t = refine_root(v.f0, v.f1, t, m_s.sum[i], glm::dot(grad, v.p1 - v.p0));
    glm::dvec3 normal = -grad;
    if (!(glm::length(normal) > 1e-30)) normal = (v.f0 > kIso) ? (v.p1 - v.p0) : (v.p0 - v.p1);  // in -> out
    m_out.positions[v.id] = glm::vec3(v.p0 + t * (v.p1 - v.p0));
    m_out.normals[v.id] = glm::normalize(glm::vec3(normal));
  }
}

// A vertex on an edge with a clipped end: the clip region cuts the surface here. The
// vertex goes where the edge leaves the clip box (a flat cap, with the clip face's
// normal), unless the real surface comes first along the edge.
void BlockMesher::clip_vertex(const Scratch::PendingVertex& v) {
  const bool out_is_1 = v.f1 == kClipped;
  const glm::dvec3 pin = out_is_1 ? v.p0 : v.p1, pout = out_is_1 ? v.p1 : v.p0;
  const double fin = out_is_1 ? v.f0 : v.f1;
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
  glm::dvec3 normal(0.0);
  if (t_in < t_exit) {
    glm::dvec3 grad(0.0);
    const glm::dvec3 x1 = pin + t_in * (pout - pin);
    for (std::uint32_t id : m_s.leaf_prims) primitive_value_gradient(m_field.primitives()[id], x1, grad);
    normal = -grad;
  } else {
    normal[axis] = side;
  }
  const double t = std::clamp(out_is_1 ? t_in : 1.0 - t_in, kEdgeClamp, 1.0 - kEdgeClamp);
  if (!(glm::length(normal) > 1e-30)) normal = (v.f0 > kIso) ? (v.p1 - v.p0) : (v.p0 - v.p1);  // in -> out
  m_out.positions[v.id] = glm::vec3(v.p0 + t * (v.p1 - v.p0));
  m_out.normals[v.id] = glm::normalize(glm::vec3(normal));
}

// Ear clipping, shortest chord first (loops are small, nearly planar and convex). A chord
// between two vertices on one cube face is never drawn (cube_topology.hpp); when every
// remaining ear would need one, the rest is fanned around a vertex at its centre.
void BlockMesher::triangulate(Polygon& p, int x, int y, int z) {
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
      fan_around_centre(p, x, y, z);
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
void BlockMesher::fan_around_centre(const Polygon& p, int x, int y, int z) {
  glm::dvec3 c(0.0), mean_normal(0.0);
  for (int i = 0; i < p.n; ++i) {
    c += glm::dvec3(m_out.positions[p.vid[i]]);
    mean_normal += glm::dvec3(m_out.normals[p.vid[i]]);
  }
  c /= double(p.n);
  glm::dvec3 normal = mean_normal;
  double f[8];
  cell_corners(x, y, z, f);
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

// Field value and gradient (added to `grad`) at a point of the current leaf.
double BlockMesher::value_gradient(const glm::dvec3& p, glm::dvec3& grad) const {
  const glm::vec3 pf(p);
  const Primitive* prims = m_field.primitives().data();
  double sum = 0.0;
  for (std::uint32_t id : m_s.leaf_prims) {
    const Primitive& prim = prims[id];
    if (prim.box.contains(pf)) sum += primitive_value_gradient(prim, p, grad);
  }
  return sum;
}

}  // namespace bs::detail
