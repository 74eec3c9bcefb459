#include "mesh/polygonizer.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include <glm/geometric.hpp>

#include "core/log.hpp"
#include "core/parallel_for.hpp"
#include "mesh/block_mesher.hpp"

namespace bs {
namespace {

using detail::BlockCoord;
using detail::block_box;
using detail::BlockMesh;
using detail::BlockMesher;
using detail::cache_owners;
using detail::CornerCache;
using detail::EdgeKey;
using detail::kBlock;
using detail::Lattice;
using detail::Scratch;

constexpr std::size_t kMinBlocksPerThread = 256;

struct EdgeKeyHash {
  std::size_t operator()(const EdgeKey& k) const {
    std::uint64_t h = std::uint64_t(std::uint32_t(k.x)) * 0x9E3779B97F4A7C15ULL;
    h ^= (std::uint64_t(std::uint32_t(k.y)) + 0x632BE59BD9B4E019ULL + (h << 6) + (h >> 2));
    h ^= (std::uint64_t(std::uint32_t(k.z)) * 0xC2B2AE3D27D4EB4FULL + (h << 6) + (h >> 2));
    h ^= std::uint64_t(k.dir) * 0x165667B19E3779F9ULL;
    return std::size_t(h ^ (h >> 29));
  }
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
  // Small jobs (a cell: ~200 blocks, ~2 ms) stay on the calling thread: on a busy 2-core
  // board a helper's scheduling latency costs more than it saves.
  JobPool* pool = todo.size() >= kMinBlocksPerThread ? settings.pool : nullptr;
  constexpr unsigned kMaxHelpers = 7;  // 8 lanes at most, as when meshing started its own threads (not measured beyond)
  std::vector<std::optional<Scratch>> scratch(parallel_lanes(pool, kMaxHelpers));  // per lane, made on first use
  const bool complete = parallel_for(pool, todo.size(), settings.job, [&](std::size_t i, unsigned lane) {
    if (!scratch[lane]) scratch[lane].emplace();
    BlockMesher(field, lat, blocks[todo[i]], *scratch[lane], *results[i], cache).run();
    // Only the calling thread reports, so the callback never runs concurrently.
    if (lane == 0 && (i % 16 == 0)) settings.job.report(float(i) / float(todo.size()));
  }, kMaxHelpers);
  if (!complete || settings.job.cancelled()) return false;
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
