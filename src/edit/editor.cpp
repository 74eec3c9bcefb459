#include "edit/editor.hpp"

#include <cmath>
#include <filesystem>

#include <glm/geometric.hpp>
#include <string>

#include "core/job_pool.hpp"
#include "core/log.hpp"
#include "io/scene_file.hpp"
#include "derive/fill_service.hpp"
#include "derive/geometry_service.hpp"
#include "io/scene_export.hpp"
#include "edit/shape_placement.hpp"

namespace bs {

namespace {

struct ToolEntry {
  Tool tool;
  const char* name;
  bool implemented;
};

// Tools that later capabilities fill in still select (so the toolbox highlights them),
// but ignore canvas input until they exist.
constexpr ToolEntry kTools[] = {
    {Tool::ink, "ink", true},        {Tool::brush, "brush", true},     {Tool::eraser, "eraser", true},
    {Tool::texture, "texture", true}, {Tool::fill, "fill", true},       {Tool::arrow, "arrow", false},
    {Tool::flow, "flow", false},
    {Tool::gradient, "gradient", false}, {Tool::cut, "cut", false},     {Tool::cells, "cells", false},
    {Tool::navigate, "navigate", false},
};

bool finite(glm::vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

float dist_to_segment(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
  const glm::vec2 ab = b - a;
  const float len2 = ab.x * ab.x + ab.y * ab.y;
  float t = len2 > 0 ? ((p.x - a.x) * ab.x + (p.y - a.y) * ab.y) / len2 : 0.0f;
  t = std::fmax(0.0f, std::fmin(1.0f, t));
  const glm::vec2 d = p - (a + t * ab);
  return std::sqrt(d.x * d.x + d.y * d.y);
}

}  // namespace

const char* tool_name(Tool t) {
  for (const auto& e : kTools)
    if (e.tool == t) return e.name;
  return "?";
}

std::optional<Tool> tool_from_action(std::string_view action) {
  if (!action.starts_with("tool.")) return std::nullopt;
  const auto name = action.substr(5);
  for (const auto& e : kTools)
    if (name == e.name) return e.tool;
  return std::nullopt;
}

bool tool_is_implemented(Tool t) {
  for (const auto& e : kTools)
    if (e.tool == t) return e.implemented;
  return false;
}

// JobPool::default_threads(): hardware_concurrency, at least 2, for meshing jobs and
// fillings alike (a meshing job splits its blocks over the idle ones).
Editor::Editor(bool synchronous_geometry)
    : m_pool(std::make_unique<JobPool>(JobPool::default_threads())),
      m_geometry(std::make_unique<GeometryService>(*m_pool)),
      m_synchronous_geometry(synchronous_geometry),
      m_fills(std::make_unique<FillService>(*m_pool)) {}

// m_geometry and m_fills are declared after m_pool, so they cancel and wait for their
// jobs before the pool's threads are joined.
Editor::~Editor() = default;

const std::vector<FillGeometry>& Editor::fill_geometry() const { return m_fills->fills(); }
float Editor::fill_progress() const { return m_fills->progress(); }
bool Editor::fill_busy() const { return m_fills->busy(); }

void Editor::wait_for_geometry() {
  m_geometry->wait_idle();
  m_geometry->collect();
}

const TriMesh* Editor::shape_mesh(std::uint32_t id) const {
  if (auto it = m_asset_meshes.find(id); it != m_asset_meshes.end()) return &it->second.mesh;
  return m_geometry->mesh(id);
}

std::uint64_t Editor::shape_mesh_revision(std::uint32_t id) const {
  if (auto it = m_asset_meshes.find(id); it != m_asset_meshes.end()) return it->second.mesh_revision;
  return m_geometry->mesh_revision(id);
}

std::expected<void, std::string> Editor::export_gltf(const std::string& path) {
  wait_for_geometry();
  m_fills->wait_idle();
  m_fills->collect();
  return export_scene_glb(path, m_doc,
                          {[this](std::uint32_t id) { return shape_mesh(id); }, m_fibres.fields(), m_fills->fills()});
}

void Editor::sync_assets() {
  std::map<std::uint32_t, AssetMesh> next;
  for (const auto& shape : m_doc.shapes) {
    if (shape.asset.empty()) continue;
    if (auto it = m_asset_meshes.find(shape.id); it != m_asset_meshes.end() && it->second.shape_revision == shape.revision) {
      next[shape.id] = std::move(it->second);
      continue;
    }
    // Files were checked when imported; one that has since gone bad leaves the shape empty.
    auto mesh = m_assets.get(shape.asset);
    if (!mesh) {
      log::error("imported shape " + std::to_string(shape.id) + ": " + mesh.error());
      continue;
    }
    next[shape.id] = AssetMesh{shape.revision, m_next_asset_revision++, translated(**mesh, shape.asset_offset)};
  }
  m_asset_meshes = std::move(next);
}

bool Editor::import_asset(const std::string& name) {
  const auto path = AssetLibrary::resolve(name);
  auto mesh = m_assets.get(path);
  if (!mesh) {
    // Refused files change nothing: no shape, no undo step.
    log::error("shape.import: " + mesh.error());
    return false;
  }
  begin_edit();
  Shape shape;
  shape.id = m_doc.next_shape_id++;
  shape.category = m_category;
  shape.color = category_info(m_category).color;
  shape.asset = path.string();
  shape.asset_offset = m_camera.target;
  shape.revision = 1;
  m_doc.shapes.push_back(std::move(shape));
  ++m_doc.revision;
  sync_geometry();
  return true;
}

void Editor::sync_geometry() {
  sync_assets();
  m_geometry->sync(m_doc.shapes);
  if (m_synchronous_geometry) m_geometry->wait_idle();
  m_geometry->collect();
  sync_derived();
}

void Editor::sync_derived() {
  m_fibres.sync(m_doc.fibres);
  // Fills read the shapes' fields, which sync() above has just brought up to date.
  m_fills->sync(m_doc.fills, m_doc.shapes, *m_geometry, [this](std::uint32_t id) -> const TriMesh* {
    auto it = m_asset_meshes.find(id);
    return it == m_asset_meshes.end() ? nullptr : &it->second.mesh;
  });
  if (m_synchronous_geometry) m_fills->wait_idle();
  m_fills->collect();
}

void Editor::commit_region(const CommittedRegion& c) {
  // A region blends only into a shape of the category being painted (a vessel grows by
  // more vessel). Over a shape of another category it makes a new shape nested inside,
  // in the plane through that shape's middle: cells painted over a vessel sit in the
  // vessel, as in the paper's container exemplars.
  std::vector<PlacementTarget> same, other;
  for (const auto& shape : m_doc.shapes)
    (shape.category == m_category ? same : other).push_back({shape.id, m_geometry->field(shape.id)});
  // A region that starts over a shape and reaches out of it (a branch painted from a new
  // viewpoint) is mostly over empty space: a few hits are enough to mean "extend this".
  PlacementSettings extend;
  extend.min_hit_fraction = kMinExtendHitFraction;
  Placement placed = place_region(c.region, c.aspect, m_camera, same, extend);
  if (!placed.extend_shape_id) {
    const Placement over = place_region(c.region, c.aspect, m_camera, other);
    if (over.extend_shape_id) {
      const Field* host = m_geometry->field(*over.extend_shape_id);
      const float depth = glm::dot(host->bounds().center() - m_camera.eye(), m_camera.forward());
      Camera at_host = m_camera;
      at_host.target = m_camera.eye() + m_camera.forward() * depth;
      at_host.distance = depth;
      if (depth > 0) placed = place_region(c.region, c.aspect, at_host, {});
    }
  }
  begin_edit();
  Shape* target = nullptr;
  if (placed.extend_shape_id)
    for (auto& shape : m_doc.shapes)
      if (shape.id == *placed.extend_shape_id) target = &shape;
  if (!target) {
    Shape shape;
    shape.id = m_doc.next_shape_id++;
    shape.category = m_category;
    shape.color = category_info(m_category).color;
    m_doc.shapes.push_back(std::move(shape));
    target = &m_doc.shapes.back();
  }
  target->parts.push_back(std::move(placed.part));
  ++target->revision;
  ++m_doc.revision;
  // The field is rebuilt now (the next region's placement ray-casts it); the mesh follows.
  sync_geometry();
}

bool Editor::save_scene(const std::string& path) {
  if (const auto dir = std::filesystem::path(path).parent_path(); !dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);  // a failure is reported by the save itself
  }
  if (auto r = save_document(path, m_doc); !r) {
    log::error("scene.save: " + r.error());
    return false;
  }
  m_scene_path = path;
  log::info("scene saved to " + path);
  return true;
}

bool Editor::load_scene(const std::string& path) {
  auto doc = load_document(path);
  if (!doc) {
    // A refused file changes nothing: the scene on the table stays as it was.
    log::error("scene.load: " + doc.error());
    return false;
  }
  m_brush.discard();
  m_live.clear();
  // Derived geometry is cached by (id, revision): the file's revisions come from another
  // editing history, so they are moved past every revision this session has seen.
  std::uint64_t seen = 0;
  auto see = [&](const Document& d) {
    seen = std::max(seen, d.revision);
    for (const auto& x : d.shapes) seen = std::max(seen, x.revision);
    for (const auto& x : d.fibres) seen = std::max(seen, x.revision);
    for (const auto& x : d.fills) seen = std::max(seen, x.revision);
  };
  see(m_doc);
  for (const auto& d : m_undo) see(d);
  for (const auto& d : m_redo) see(d);
  begin_edit();  // loading is undoable: the scene it replaced is one undo away
  m_doc = std::move(*doc);
  m_doc.revision += seen + 1;
  for (auto& x : m_doc.shapes) x.revision += seen + 1;
  for (auto& x : m_doc.fibres) x.revision += seen + 1;
  for (auto& x : m_doc.fills) x.revision += seen + 1;
  m_open_fibre = 0;
  m_fill_container = 0;
  m_texture_frame.reset();
  if (m_tool == Tool::texture) open_texture_frame();
  m_scene_path = path;
  sync_geometry();
  log::info("scene loaded from " + path);
  return true;
}

void Editor::select_tool(Tool t) {
  // The eraser tool carves a region being painted (like the pen's eraser end), so picking
  // it does not commit the region; any other tool does.
  const bool painting = m_tool == Tool::brush || m_tool == Tool::fill;
  if (painting && t != Tool::brush && t != Tool::eraser) m_brush.commit_now();
  m_tool = t;
  m_live.clear();
  // Each pick of the texture tool opens a new exemplar frame facing the current view;
  // each pick of the fill tool starts by choosing a container.
  m_texture_frame.reset();
  if (t == Tool::texture) open_texture_frame();
  if (t == Tool::fill) m_fill_container = 0;
  if (!tool_is_implemented(t)) log::info(std::string("tool '") + tool_name(t) + "' is not available yet");
}

void Editor::begin_edit() {
  m_undo.push_back(m_doc);
  if (m_undo.size() > kUndoLimit) m_undo.erase(m_undo.begin());
  m_redo.clear();
}

std::vector<Stroke> Editor::live_strokes() const {
  std::vector<Stroke> out;
  out.reserve(m_live.size());
  for (const auto& [id, s] : m_live) out.push_back(s);
  return out;
}

std::size_t Editor::erase_at(glm::vec2 pos, bool snapshot_first) {
  // Positions are normalised per axis and the eraser radius is in view units, so the
  // eraser is slightly elliptical on wide views: fine for whole-stroke erasing.
  auto& ink = m_doc.ink;
  std::size_t removed = 0;
  for (std::size_t i = ink.size(); i-- > 0;) {
    const auto& s = ink[i].samples;
    bool hit = false;
    for (std::size_t k = 0; k < s.size() && !hit; ++k) {
      const glm::vec2 b = s[k].pos, a = k ? s[k - 1].pos : b;
      hit = dist_to_segment(pos, a, b) <= kEraserRadius + 0.5f * ink[i].width;
    }
    if (!hit) continue;
    if (removed == 0 && snapshot_first) begin_edit();
    ++removed;
    ink.erase(ink.begin() + std::ptrdiff_t(i));
  }
  if (removed) ++m_doc.revision;
  return removed;
}

void Editor::apply(const PointerEvent& e) {
  if (!finite(e.pos)) return;  // validated upstream; a NaN must still never reach the document
  // Touch navigates (camera gestures come with the 3D view); only pen and mouse edit.
  if (e.source == PointerSource::touch) return;

  if (m_tool == Tool::brush) {
    m_brush.apply(e);  // the eraser end carves the live region
    return;
  }
  if (m_tool == Tool::texture && !e.eraser) {
    apply_texture(e);
    return;
  }
  if (m_tool == Tool::fill) {
    apply_fill(e);
    return;
  }
  if (m_tool == Tool::eraser && m_brush.has_live_region()) {
    PointerEvent carve = e;
    carve.eraser = true;
    m_brush.apply(carve);
    return;
  }
  const bool erasing = e.eraser || m_tool == Tool::eraser;
  if (erasing) {
    switch (e.phase) {
      case PointerPhase::down:
        m_erasing[e.id] = false;
        [[fallthrough]];
      case PointerPhase::move: {
        auto it = m_erasing.find(e.id);
        if (it == m_erasing.end()) return;  // hover
        // One undo step per eraser contact, however many strokes it removes.
        if (erase_at(e.pos, !it->second) > 0) it->second = true;
        return;
      }
      case PointerPhase::up:
      case PointerPhase::cancel:
        m_erasing.erase(e.id);
        return;
    }
  }

  if (m_tool != Tool::ink) return;  // other tools arrive with their capabilities
  const float pressure = std::isfinite(e.pressure) ? std::fmax(0.0f, std::fmin(1.0f, e.pressure)) : 1.0f;
  const StrokeSample sample{e.pos, pressure, e.time};
  switch (e.phase) {
    case PointerPhase::down: {
      Stroke s;
      s.samples.push_back(sample);
      m_live[e.id] = std::move(s);
      return;
    }
    case PointerPhase::move: {
      auto it = m_live.find(e.id);
      if (it != m_live.end()) it->second.samples.push_back(sample);
      return;
    }
    case PointerPhase::up: {
      auto it = m_live.find(e.id);
      if (it == m_live.end()) return;
      it->second.samples.push_back(sample);
      begin_edit();
      m_doc.ink.push_back(std::move(it->second));
      ++m_doc.revision;
      m_live.erase(it);
      return;
    }
    case PointerPhase::cancel:
      m_live.erase(e.id);  // a cancelled contact (e.g. a palm) leaves no ink
      return;
  }
}

void Editor::set_view_aspect(float aspect) {
  if (!std::isfinite(aspect) || aspect <= 0) return;
  m_camera.aspect = aspect;
  m_brush.set_aspect(aspect);
}

namespace {

// "dx dy" as the camera actions carry it.
std::optional<glm::vec2> parse_pair(const std::string& v) {
  char* end = nullptr;
  const float x = std::strtof(v.c_str(), &end);
  if (end == v.c_str()) return std::nullopt;
  char* end2 = nullptr;
  const float y = std::strtof(end, &end2);
  if (end2 == end || !std::isfinite(x) || !std::isfinite(y)) return std::nullopt;
  return glm::vec2{x, y};
}

}  // namespace

bool Editor::apply_camera(const ActionEvent& a) {
  if (a.name == "camera.reset") {
    m_camera.reset();
    return true;
  }
  if (a.name == "camera.preset") return m_camera.preset(a.value.c_str());
  if (a.name == "camera.zoom") {
    char* end = nullptr;
    const float f = std::strtof(a.value.c_str(), &end);
    if (end == a.value.c_str() || !std::isfinite(f) || f <= 0) return false;
    m_camera.zoom(f);
    return true;
  }
  const auto d = parse_pair(a.value);
  if (!d) {
    log::warn(a.name + " needs \"dx dy\", got '" + a.value + "'");
    return false;
  }
  if (a.name == "camera.orbit") {
    m_camera.orbit(*d);
    return true;
  }
  if (a.name == "camera.pan") {
    m_camera.pan(*d);
    return true;
  }
  return false;
}

bool Editor::apply(const ActionEvent& a) {
  if (a.name.starts_with("camera.")) return apply_camera(a);
  if (a.name == "shape.category") {
    auto c = category_from_name(a.value);
    if (!c) {
      log::warn("shape.category: unknown category '" + a.value + "'");
      return false;
    }
    m_category = *c;
    return true;
  }
  if (auto t = tool_from_action(a.name)) {
    select_tool(*t);
    return true;
  }
  if (a.name == "scene.export_gltf") {
    // From a kiosk toolbox there is no file dialog: the default name goes to the working
    // folder (deploy/run.sh runs in the checkout, so it lands next to out/).
    const std::string path = a.value.empty() ? std::string(kDefaultExportPath) : a.value;
    if (auto r = export_gltf(path); !r) {
      log::error("glTF export to " + path + " failed: " + r.error());
      return false;
    }
    log::info("scene exported to " + path);
    return true;
  }
  if (a.name == "shape.import") return import_asset(a.value);
  if (a.name == "scene.save") return save_scene(a.value.empty() ? m_scene_path : a.value);
  if (a.name == "scene.load") return load_scene(a.value.empty() ? m_scene_path : a.value);
  if (a.name == "texture.color") return set_texture_color(a.value);
  if (a.name == "texture.synthesize") return synthesize_texture();
  if (a.name == "texture.k") {
    char* end = nullptr;
    const float k = std::strtof(a.value.c_str(), &end);
    if (end == a.value.c_str() || !std::isfinite(k) || k < 1.0f || m_doc.fibres.empty()) {
      log::warn("texture.k needs a number >= 1 and a fibre field, got '" + a.value + "'");
      return false;
    }
    begin_edit();
    FibreField& f = m_doc.fibres.back();
    f.k = std::fmin(k, 64.0f);  // synthesis clamps to 64 too
    ++f.revision;
    ++m_doc.revision;
    sync_derived();
    return true;
  }
  if (a.name == "fill.run") return run_fill();
  if (a.name == "shape.commit") {
    m_brush.commit_now();
    return true;
  }
  if (a.name == "edit.undo") {
    if (m_undo.empty()) return true;
    m_redo.push_back(std::move(m_doc));
    m_doc = std::move(m_undo.back());
    m_undo.pop_back();
    m_doc.revision = m_redo.back().revision + 1;
    sync_geometry();
    return true;
  }
  if (a.name == "edit.redo") {
    if (m_redo.empty()) return true;
    m_undo.push_back(std::move(m_doc));
    m_doc = std::move(m_redo.back());
    m_redo.pop_back();
    m_doc.revision = m_undo.back().revision + 1;
    sync_geometry();
    return true;
  }
  if (a.name == "edit.clear") {
    m_brush.discard();
    if (m_doc.ink.empty() && m_doc.shapes.empty() && m_doc.fibres.empty() && m_doc.fills.empty()) return true;
    begin_edit();
    m_doc.ink.clear();
    m_doc.shapes.clear();
    m_doc.fibres.clear();
    m_doc.fills.clear();
    m_open_fibre = 0;
    m_fill_container = 0;
    ++m_doc.revision;
    sync_geometry();
    return true;
  }
  if (a.name == "timeline.play" || a.name == "mode.play") {
    m_playing = true;
    return true;
  }
  if (a.name == "timeline.pause" || a.name == "mode.create") {
    m_playing = false;
    return true;
  }
  if (a.name == "timeline.toggle") {
    m_playing = !m_playing;
    return true;
  }
  if (a.name == "timeline.seek") {
    char* end = nullptr;
    const double t = std::strtod(a.value.c_str(), &end);
    if (a.value.empty() || end == a.value.c_str() || !std::isfinite(t) || t < 0) {
      log::warn("timeline.seek needs a time in seconds >= 0, got '" + a.value + "'");
      return false;
    }
    m_play_time = t;
    return true;
  }
  log::debug("action '" + a.name + "' does nothing yet");
  return false;
}

void Editor::step(double now, double dt) {
  m_brush.step(now);
  while (auto c = m_brush.take_committed()) commit_region(*c);
  // Meshes finished on the worker since the last step.
  if (m_geometry->busy() || m_geometry->collect()) {
    if (m_synchronous_geometry) m_geometry->wait_idle();
    m_geometry->collect();
  }
  // Clones placed since the last step (all of them when replaying synchronously).
  if (m_fills->busy() && m_synchronous_geometry) m_fills->wait_idle();
  m_fills->collect();
  step_dolly(now);
  if (m_playing) m_play_time += dt;
}

}  // namespace bs
