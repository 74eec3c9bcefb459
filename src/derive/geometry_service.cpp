#include "derive/geometry_service.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "core/log.hpp"
#include "mesh/polygonizer.hpp"

namespace bs {

// Per shape, shared between the service and that shape's jobs. JobSlots runs the jobs of
// one shape one after another, so `poly`, `poly_cell` and `cached_generation` need no lock;
// `log_mutex` guards the dirty log only briefly, so sync() never waits for a running job.
struct GeometryService::Mesher {
  std::unique_ptr<IncrementalPolygonizer> poly;
  float poly_cell = 0.0f;
  std::uint64_t cached_generation = 0;  // the job generation poly's cache reflects
  std::mutex log_mutex;
  std::vector<std::pair<std::uint64_t, std::vector<AABB>>> dirty_log;  // guarded by log_mutex
};

namespace {

// Support boxes of the primitives of part `i` of `sf` (none when out of range).
void part_boxes(const ShapeField* sf, std::size_t i, std::vector<AABB>& out) {
  if (!sf || i >= sf->parts.size()) return;
  const PartGeometry& g = sf->parts[i];
  const auto& prims = sf->field.primitives();
  for (std::uint32_t k = 0; k < g.primitive_count; ++k) out.push_back(prims[g.first_primitive + k].box);
}

bool same_parts(const std::vector<ShapePart>& a, const std::vector<ShapePart>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same_part(a[i], b[i])) return false;
  return true;
}

LatticeRule lattice_rule(const GeometryServiceSettings& s) {
  return LatticeRule{s.cells_per_min_radius, s.max_cells_along_shape, s.silhouette_px};
}

// h_base / sqrt(2)^level.
float level_cell(float base, int level) { return base * std::pow(0.5f, 0.5f * float(level)); }

// The smallest view level whose cell is at most `need` (2% of slack for rounding).
int level_for(float base, float need) {
  const double ratio = double(base) / (1.02 * double(need));
  if (!(need > 0.0f) || !(ratio > 1.0)) return 0;
  return int(std::ceil(2.0 * std::log2(ratio)));
}

// World size of a pixel at the depth of the shape's outline nearest to the camera: the
// nearest point of its mesh's bounds, plus half its depth or two reference radii if less
// (an outline lies behind the surface facing the viewer: a painted shape's outline is in
// its painting plane, where painting_pixel_size measured it; a tube seen end on has its
// nearest outline about a radius behind its tip), no nearer than the near plane; 0 when
// the box is out of view.
float pixel_size_at(const Camera& cam, float viewport_height_px, const AABB& box, float radius) {
  if (box.empty() || !(viewport_height_px > 0.0f)) return 0.0f;
  const glm::vec3 eye = cam.eye(), fwd = cam.forward(), right = cam.right(), up = cam.up();
  const float th = std::tan(0.5f * cam.fov_y), tw = th * cam.aspect;
  const float near = std::max(0.05f, cam.distance * 0.01f);  // as Camera::projection_matrix
  float zmin = std::numeric_limits<float>::max(), zmax = -std::numeric_limits<float>::max();
  bool behind = true, left = true, right_of = true, below = true, above = true;
  for (int c = 0; c < 8; ++c) {
    const glm::vec3 p((c & 1) ? box.max.x : box.min.x, (c & 2) ? box.max.y : box.min.y, (c & 4) ? box.max.z : box.min.z);
    const glm::vec3 d = p - eye;
    const float z = glm::dot(d, fwd), x = glm::dot(d, right), y = glm::dot(d, up);
    zmin = std::min(zmin, z);
    zmax = std::max(zmax, z);
    behind = behind && z < near;
    left = left && x < -z * tw;
    right_of = right_of && x > z * tw;
    below = below && y < -z * th;
    above = above && y > z * th;
  }
  if (behind || left || right_of || below || above || !std::isfinite(zmin)) return 0.0f;
  const float outline = zmin + std::min(0.5f * (zmax - zmin), 2.0f * radius);
  return std::max(outline, near) * 2.0f * th / viewport_height_px;
}

}  // namespace

GeometryService::GeometryService(JobPool& pool, GeometryServiceSettings settings)
    : m_pool(pool), m_settings(settings), m_jobs(pool) {}

GeometryService::~GeometryService() = default;

void GeometryService::sync(const std::vector<Shape>& shapes) {
  m_last_rebuilt.clear();
  std::map<std::uint32_t, const Shape*> wanted;
  for (const Shape& s : shapes) {
    if (!wanted.emplace(s.id, &s).second) log::warn("geometry: duplicate shape id " + std::to_string(s.id) + " ignored");
  }
  // Removed shapes.
  for (auto it = m_entries.begin(); it != m_entries.end();) {
    if (wanted.count(it->first)) {
      ++it;
      continue;
    }
    m_jobs.drop(it->first);
    it = m_entries.erase(it);
  }
  for (const auto& [id, shape] : wanted) {
    auto it = m_entries.find(id);
    const bool is_new = it == m_entries.end();
    if (!is_new && it->second.input.revision == shape->revision) continue;
    if (is_new) {
      it = m_entries.emplace(id, Entry{}).first;
      it->second.mesher = std::make_shared<Mesher>();
    }
    Entry& e = it->second;
    const bool geometry_changed = is_new || !same_parts(e.input.parts, shape->parts);
    if (!geometry_changed) {
      e.input = *shape;  // colour / category only
      continue;
    }
    // Synchronous, never cancelled: the next placement needs this field now.
    auto built = build_shape_field(*shape, JobControl{}, e.field.get(), &m_pool);
    if (!built) continue;  // cannot happen without a cancel flag
    auto field = std::make_shared<const ShapeField>(std::move(*built));
    std::vector<AABB> dirty;
    const std::size_t n = std::max(shape->parts.size(), e.input.parts.size());
    for (std::size_t i = 0; i < n && !is_new; ++i) {
      const bool in_old = i < e.input.parts.size(), in_new = i < shape->parts.size();
      if (in_old && in_new && same_part(e.input.parts[i], shape->parts[i])) continue;
      part_boxes(e.field.get(), i, dirty);
      part_boxes(field.get(), i, dirty);
    }
    e.base_cell = shape_cell_size(field->field, painting_pixel_size(*shape), lattice_rule(m_settings));
    e.ref_radius = reference_radius(field->field);
    e.input = *shape;
    e.field = std::move(field);
    const float h_target = target_cell(e);
    // A new cell size makes the job start a fresh polygonizer (everything re-meshed).
    if (h_target > 0.0f && !(e.cell_size >= 0.5f * h_target && e.cell_size <= 1.25f * h_target))
      e.cell_size = h_target;
    m_last_rebuilt.push_back(id);
    submit(id, e, std::move(dirty));
  }
}

float GeometryService::target_cell(const Entry& e) const { return level_cell(e.base_cell, e.view_level); }

void GeometryService::set_view(const Camera& camera, float viewport_height_px) {
  for (auto& [id, e] : m_entries) {
    if (!e.field || !(e.base_cell > 0.0f) || e.mesh_revision == 0 || e.mesh.empty()) continue;
    const float px = pixel_size_at(camera, viewport_height_px, e.mesh_bounds, e.ref_radius);
    if (!(px > 0.0f)) continue;
    // The level that meets the silhouette target here, and the one that still keeps the
    // silhouette within a pixel (the acceptance; the target leaves ~25% of pixel size
    // before that, so small zooms change nothing).
    const float radius_bound = e.ref_radius / m_settings.cells_per_min_radius;
    const float target = pixel_cell_size(e.ref_radius, px, m_settings.silhouette_px);
    const float limit = pixel_cell_size(e.ref_radius, px, std::max(m_settings.silhouette_px, 1.0f));
    if (!(target > 0.0f) || !(limit > 0.0f)) continue;
    // The triangle budget, from the current mesh: triangles ~ 1 / h^2.
    const double tris = double(e.mesh.triangle_count());
    const double h_min = double(e.mesh_cell) * std::sqrt(tris / double(std::max<std::size_t>(1, m_settings.max_view_triangles)));
    const int budget = h_min > 0.0 ? int(std::floor(2.0 * std::log2(double(e.base_cell) / h_min) + 1e-6)) : 0;
    const auto bounded = [&](int level) { return std::clamp(std::min(level, budget), 0, kMaxViewLevel); };
    const int wanted = bounded(level_for(e.base_cell, std::min(target, radius_bound)));
    const int needed = bounded(level_for(e.base_cell, std::min(limit, radius_bound)));
    int next = e.view_level;
    if (e.view_level < needed) next = wanted;               // closer: finer at once
    else if (e.view_level > wanted + 1) next = wanted + 1;  // farther: coarser, one level of slack
    if (next == e.view_level) continue;
    e.view_level = next;
    e.cell_size = target_cell(e);
    submit(id, e, {});
  }
}

void GeometryService::submit(std::uint32_t id, Entry& e, std::vector<AABB> dirty) {
  {
    std::lock_guard lock(e.mesher->log_mutex);
    e.mesher->dirty_log.emplace_back(m_jobs.next_generation(id), std::move(dirty));
  }
  // Supersedes the previous job of this shape.
  m_jobs.submit(id, [mesher = e.mesher, field = e.field, cell = e.cell_size, pool = &m_pool](JobRun<MeshResult>& run) {
    const std::uint64_t gen = run.generation();
    if (!mesher->poly || mesher->poly_cell != cell) {
      PolygonizeSettings ps;
      ps.cell_size = cell;
      ps.pool = pool;
      ps.job = run.control();  // the shape's, for every later job too
      mesher->poly = std::make_unique<IncrementalPolygonizer>(std::move(ps));
      mesher->poly_cell = cell;
    }
    std::vector<AABB> boxes;
    {
      std::lock_guard lock(mesher->log_mutex);
      for (const auto& [g, b] : mesher->dirty_log)
        if (g > mesher->cached_generation && g <= gen) boxes.insert(boxes.end(), b.begin(), b.end());
    }
    auto mesh = mesher->poly->update(field->field, boxes);
    // Cancelled: the polygonizer's cache is still consistent, but whether it got past its
    // first check is unknown, so keep the log: re-dirtying more than needed is harmless.
    if (!mesh) return;
    mesher->cached_generation = gen;
    {
      std::lock_guard lock(mesher->log_mutex);
      std::erase_if(mesher->dirty_log, [gen](const auto& entry) { return entry.first <= gen; });
    }
    run.publish([&](MeshResult& r) {
      r.mesh = std::move(*mesh);
      r.cell = mesher->poly->cell_size();
      r.meshed_blocks = mesher->poly->last_meshed_blocks();
      r.ready = true;
    });
  });
}

bool GeometryService::collect() {
  bool changed = false;
  for (auto& [id, e] : m_entries) {
    m_jobs.take(id, [&](MeshResult& r) {
      if (!r.ready) return;
      r.ready = false;
      e.mesh = std::move(r.mesh);
      r.mesh = TriMesh{};
      e.mesh_cell = r.cell;
      e.mesh_bounds = AABB{};
      for (const glm::vec3& p : e.mesh.positions) e.mesh_bounds.grow(p);
      e.last_meshed_blocks = r.meshed_blocks;
      e.mesh_revision = m_next_mesh_revision++;
      changed = true;
    });
  }
  return changed;
}

void GeometryService::wait_idle() { m_jobs.wait_idle(); }

const Field* GeometryService::field(std::uint32_t id) const {
  auto it = m_entries.find(id);
  return it == m_entries.end() || !it->second.field ? nullptr : &it->second.field->field;
}

const ShapeField* GeometryService::shape_field(std::uint32_t id) const {
  auto it = m_entries.find(id);
  return it == m_entries.end() ? nullptr : it->second.field.get();
}

const TriMesh* GeometryService::mesh(std::uint32_t id) const {
  auto it = m_entries.find(id);
  return it == m_entries.end() || it->second.mesh_revision == 0 ? nullptr : &it->second.mesh;
}

std::uint64_t GeometryService::mesh_revision(std::uint32_t id) const {
  auto it = m_entries.find(id);
  return it == m_entries.end() ? 0 : it->second.mesh_revision;
}

float GeometryService::cell_size(std::uint32_t id) const {
  auto it = m_entries.find(id);
  return it == m_entries.end() ? 0.0f : it->second.cell_size;
}

int GeometryService::view_level(std::uint32_t id) const {
  auto it = m_entries.find(id);
  return it == m_entries.end() ? 0 : it->second.view_level;
}

std::size_t GeometryService::last_meshed_blocks(std::uint32_t id) const {
  auto it = m_entries.find(id);
  return it == m_entries.end() ? 0 : it->second.last_meshed_blocks;
}

std::vector<std::uint32_t> GeometryService::ids() const {
  std::vector<std::uint32_t> out;
  for (const auto& [id, e] : m_entries) out.push_back(id);
  return out;
}

float GeometryService::progress() const { return m_jobs.progress(); }

std::uint64_t GeometryService::jobs_meshed() const { return m_jobs.jobs_run(); }

bool GeometryService::busy() const { return m_jobs.busy(); }

}  // namespace bs
