#include "edit/editor.hpp"

#include <cmath>
#include <filesystem>
#include <string>

#include <glm/geometric.hpp>

#include "core/job_pool.hpp"
#include "core/log.hpp"
#include "derive/fill_service.hpp"
#include "derive/geometry_service.hpp"
#include "edit/action_vocabulary.hpp"
#include "edit/arrow_drawing.hpp"
#include "edit/shape_placement.hpp"
#include "edit/story_scene.hpp"
#include "io/scene_export.hpp"
#include "io/scene_file.hpp"

namespace bs {

// The editor's own commands: every action of the vocabulary that is neither "tool.<name>"
// nor a tool's own. `in_play` marks those that work in play mode (nothing that edits).
struct Editor::Command {
  std::string_view name;
  bool (Editor::*run)(const ActionValue&);
  bool in_play;
};

namespace {

constexpr bool kEdits = false, kPlays = true;

}  // namespace

std::span<const Editor::Command> Editor::commands() {
  // clang-format off
  static constexpr Command kCommands[] = {
    {"shape.category", &Editor::set_category, kEdits},
    {"shape.commit", &Editor::commit_shape, kEdits},
    {"shape.import", &Editor::import_asset, kEdits},
    {"scene.export_gltf", &Editor::export_scene, kPlays},
    {"scene.save", &Editor::save_scene, kPlays},
    {"scene.load", &Editor::load_scene, kEdits},
    {"edit.undo", &Editor::undo, kEdits},
    {"edit.redo", &Editor::redo, kEdits},
    {"edit.clear", &Editor::clear, kEdits},
    {"timeline.play", &Editor::timeline_play, kPlays},
    {"timeline.pause", &Editor::timeline_pause, kPlays},
    {"timeline.toggle", &Editor::timeline_toggle, kPlays},
    {"timeline.seek", &Editor::timeline_seek, kPlays},
    {"timeline.add_event", &Editor::add_event, kEdits},
    {"timeline.remove_event", &Editor::remove_event, kEdits},
    {"timeline.move_event", &Editor::move_event, kEdits},
    {"timeline.goto_event", &Editor::goto_event, kPlays},
    {"mode.create", &Editor::mode_create, kPlays},
    {"mode.play", &Editor::mode_play, kPlays},
    {"camera.reset", &Editor::camera_reset, kPlays},
    {"camera.preset", &Editor::camera_preset, kPlays},
    {"camera.orbit", &Editor::camera_orbit, kPlays},
    {"camera.zoom", &Editor::camera_zoom, kPlays},
    {"camera.pan", &Editor::camera_pan, kPlays},
  };
  // clang-format on
  return kCommands;
}

Editor::Editor(bool synchronous_geometry, const ToolTable& tools, unsigned worker_threads)
    : m_table(tools),
      m_actions(make_action_registry(tools)),
      m_synchronous_geometry(synchronous_geometry),
      m_pool(std::make_unique<JobPool>(worker_threads ? worker_threads : JobPool::default_threads())),
      m_geometry(std::make_unique<GeometryService>(*m_pool)),
      m_fills(std::make_unique<FillService>(*m_pool)) {
  if (m_table.rows().empty()) throw std::invalid_argument("editor: the tool table is empty");
  for (const ToolInfo& row : m_table.rows()) m_tools.push_back(row.make ? row.make() : nullptr);
  if (Tool* t = current()) t->select(*this);
}

// JobPool::default_threads(): hardware_concurrency, at least 2, for meshing jobs and
// fillings alike (a meshing job splits its blocks over the idle ones). The services are
// declared after the pool, so they cancel and wait for their jobs before its threads are
// joined.
Editor::~Editor() = default;

const std::vector<FillGeometry>& Editor::fill_geometry() const { return m_fills->fills(); }
float Editor::fill_progress() const { return m_fills->progress(); }
bool Editor::fill_busy() const { return m_fills->busy(); }

void Editor::wait_for_geometry() {
  m_geometry->wait_idle();
  m_geometry->collect();
}

const TriMesh* Editor::shape_mesh(std::uint32_t id) const {
  if (const TriMesh* m = m_imported.mesh(id)) return m;
  return m_geometry->mesh(id);
}

std::uint64_t Editor::shape_mesh_revision(std::uint32_t id) const {
  if (m_imported.mesh(id)) return m_imported.mesh_revision(id);
  return m_geometry->mesh_revision(id);
}

std::expected<void, std::string> Editor::export_gltf(const std::string& path) {
  wait_for_geometry();
  m_fills->wait_idle();
  // Clones just placed are story elements too: the story is exported with all of them.
  if (m_fills->collect()) sync_story();
  return export_scene_glb(path, m_doc,
                          {[this](std::uint32_t id) { return shape_mesh(id); }, m_fibres.fields(), m_fills->fills(),
                           m_story.elements()});
}

void Editor::set_view_aspect(float aspect) {
  if (!std::isfinite(aspect) || aspect <= 0) return;
  m_camera.aspect = aspect;
  m_region.set_aspect(aspect);
}

// ---- the document ---------------------------------------------------------------------

void Editor::push_undo(Document before) {
  m_undo.push_back(std::move(before));
  if (m_undo.size() > kUndoLimit) m_undo.erase(m_undo.begin());
  m_redo.clear();
}

bool Editor::change(const std::function<void(Document&)>& edit, UndoStep undo) {
  Document before = m_doc;
  edit(m_doc);
  if (!stamp_revisions(m_doc, before, m_revisions)) return false;
  if (undo == UndoStep::new_step || m_undo.empty()) push_undo(std::move(before));
  sync_derived();
  return true;
}

void Editor::replace_document(Document doc) {
  m_doc = std::move(doc);
  sync_derived();
}

void Editor::sync_derived() {
  m_imported.sync(m_doc.shapes, m_assets);
  // Fields are rebuilt now (the next region's placement ray-casts them); meshes follow.
  m_geometry->sync(m_doc.shapes);
  if (m_synchronous_geometry) m_geometry->wait_idle();
  m_geometry->collect();
  m_fibres.sync(m_doc.fibres);
  // Fills read the shapes' fields, which sync() above has just brought up to date.
  m_fills->sync(m_doc.fills, m_doc.shapes, *m_geometry, [this](std::uint32_t id) { return m_imported.mesh(id); });
  if (m_synchronous_geometry) m_fills->wait_idle();
  m_fills->collect();
  sync_story();
}

void Editor::sync_story() {
  const StoryInputs in{&m_doc, m_geometry.get(), &m_fills->fills(), &m_imported};
  m_story.set_scene(bs::story_elements(in), m_doc.events, story_key(in));
  m_story.state_at(m_timeline.step());
}

void Editor::hint(std::string text) {
  log::info("hint: " + text);
  m_hint = std::move(text);
  m_hint_until = m_now + kHintSeconds;
}

void Editor::add_default_motion(Document& d, const Shape& shape) {
  if (shape.category != ShapeCategory::bacterium) return;
  RandomMotion m;
  m.id = d.next_motion_id++;
  m.shape = shape.id;
  m.seed = 0x6261637465726961ULL ^ shape.id;  // "bacteria"
  d.motions.push_back(m);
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
      // The host's middle under the brush (not its bounds' centre: a host made of parts at
      // several depths has its centre where none of them is).
      const float depth = over.depth;
      Camera at_host = m_camera;
      at_host.target = m_camera.eye() + m_camera.forward() * depth;
      at_host.distance = depth;
      if (depth > 0) placed = place_region(c.region, c.aspect, at_host, {});
    }
  }
  change([&](Document& d) {
    Shape* target = nullptr;
    if (placed.extend_shape_id)
      for (auto& shape : d.shapes)
        if (shape.id == *placed.extend_shape_id) target = &shape;
    if (!target) {
      Shape shape;
      shape.id = d.next_shape_id++;
      shape.category = m_category;
      shape.color = category_info(m_category).color;
      add_default_motion(d, shape);
      d.shapes.push_back(std::move(shape));
      target = &d.shapes.back();
    }
    target->parts.push_back(std::move(placed.part));
  });
}

// ---- input ----------------------------------------------------------------------------

void Editor::apply(const PointerEvent& e) {
  if (!std::isfinite(e.pos.x) || !std::isfinite(e.pos.y)) return;  // validated upstream; never reaches the document
  if (e.source == PointerSource::touch) return;  // fingers navigate through gestures
  // A contact that starts without the primary button navigates, whatever the tool; in play
  // mode every contact does. Its later events follow it (buttons may change mid-drag).
  const bool navigating = e.phase == PointerPhase::down ? (!(e.buttons & kButtonPrimary) || !m_timeline.editing())
                                                        : m_camera_drag.dragging(e.id);
  if (navigating) {
    m_camera_drag.apply(m_camera, e, m_camera.aspect);
    return;
  }
  Tool* tool = current();
  if (e.eraser && !(tool && tool->handles_eraser_end())) {
    const int eraser = m_table.find("eraser");
    tool = eraser >= 0 ? m_tools[std::size_t(eraser)].get() : nullptr;
  }
  if (tool) tool->pointer(*this, e);  // unavailable tools ignore canvas input
}

void Editor::select_tool(int row) {
  Tool* next = m_tools[std::size_t(row)].get();
  // The region brush's live region survives a switch to a tool that continues or carves
  // it; any other tool commits it first.
  if (!(next && next->keeps_live_region())) m_region.commit_now();
  if (Tool* t = current()) t->deselect(*this);
  m_current = row;
  if (next) next->select(*this);
  else log::info("tool '" + std::string(tool_name()) + "' is not available yet");
}

ToolOverlay Editor::overlay() const {
  ToolOverlay out;
  if (!m_timeline.editing()) return out;  // play mode shows the story, not its making
  // Trajectories show as arrows while editing, whatever the tool.
  for (const Trajectory& t : m_doc.trajectories)
    out.guides.push_back(arrow_guide(t, arrow_width(t, m_camera), false));
  if (Tool* t = current()) t->overlay(*this, out);
  return out;
}

bool Editor::apply(const ActionEvent& a) {
  const ActionInfo* info = m_actions.find(a.name);
  if (!info) {
    log::warn("unknown action '" + a.name + "'");
    return false;
  }
  auto value = parse_action_value(*info, a.value);
  if (!value) {
    log::warn(a.name + ": " + value.error());
    return false;
  }
  if (a.name.starts_with("tool.")) {
    if (!m_timeline.editing()) {
      log::info(a.name + ": tools are off in play mode");
      return false;
    }
    select_tool(m_table.find(std::string_view(a.name).substr(5)));
    return true;
  }
  if (!info->available) {
    log::info("action '" + a.name + "' is not available yet");
    return false;
  }
  if (const int owner = m_table.owner_of(a.name); owner >= 0) {
    if (!m_timeline.editing()) {
      log::info(a.name + ": editing is off in play mode");
      return false;
    }
    Tool* t = m_tools[std::size_t(owner)].get();
    return t && t->action(*this, a.name, *value);
  }
  for (const Command& c : commands())
    if (c.name == a.name) {
      if (!c.in_play && !m_timeline.editing()) {
        log::info(a.name + ": editing is off in play mode");
        return false;
      }
      return (this->*c.run)(*value);
    }
  log::warn("action '" + a.name + "' has no handler");  // a vocabulary entry nobody implements
  return false;
}

void Editor::step(double now, double dt) {
  m_region.step(now);
  while (auto c = m_region.take_committed()) commit_region(*c);
  // Meshes finished on the worker since the last step.
  if (m_geometry->busy() || m_geometry->collect()) {
    if (m_synchronous_geometry) m_geometry->wait_idle();
    m_geometry->collect();
  }
  // Clones placed since the last step (all of them when replaying synchronously): they
  // are story elements too.
  if (m_fills->busy() && m_synchronous_geometry) m_fills->wait_idle();
  if (m_fills->collect()) sync_story();
  // The lattice follows the camera (cheap when nothing changes: a box test per shape).
  if (m_view_height_px > 0.0f) m_geometry->set_view(m_camera, m_view_height_px);
  m_now = now;
  for (auto& t : m_tools)
    if (t) t->step(*this, now, dt);
  m_timeline.advance();
  m_story.state_at(m_timeline.step());
  if (m_hint_until >= 0.0 && now >= m_hint_until) {
    m_hint.clear();
    m_hint_until = -1.0;
  }
}

// ---- commands -------------------------------------------------------------------------

bool Editor::set_category(const ActionValue& v) {
  auto c = category_from_name(v.text);
  if (!c) return false;  // the vocabulary's choices are the category names
  m_category = *c;
  return true;
}

bool Editor::commit_shape(const ActionValue&) {
  m_region.commit_now();
  return true;
}

bool Editor::import_asset(const ActionValue& v) {
  const auto path = AssetLibrary::resolve(v.text);
  auto mesh = m_assets.get(path);
  if (!mesh) {
    // Refused files change nothing: no shape, no undo step.
    log::error("shape.import: " + mesh.error());
    return false;
  }
  change([&](Document& d) {
    Shape shape;
    shape.id = d.next_shape_id++;
    shape.category = m_category;
    shape.color = category_info(m_category).color;
    shape.asset = path.string();
    shape.asset_offset = m_camera.target;
    add_default_motion(d, shape);
    d.shapes.push_back(std::move(shape));
  });
  return true;
}

bool Editor::export_scene(const ActionValue& v) {
  // From a kiosk toolbox there is no file dialog: the default name goes to the working
  // folder (deploy/run.sh runs in the checkout, so it lands next to out/).
  const std::string path = v.text.empty() ? std::string(kDefaultExportPath) : v.text;
  if (auto r = export_gltf(path); !r) {
    log::error("glTF export to " + path + " failed: " + r.error());
    return false;
  }
  log::info("scene exported to " + path);
  return true;
}

bool Editor::save_scene(const ActionValue& v) {
  const std::string path = v.text.empty() ? m_scene_path : v.text;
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

bool Editor::load_scene(const ActionValue& v) {
  const std::string path = v.text.empty() ? m_scene_path : v.text;
  auto doc = load_document(path);
  if (!doc) {
    // A refused file changes nothing: the scene on the table stays as it was.
    log::error("scene.load: " + doc.error());
    return false;
  }
  m_region.discard();
  // The file's revisions belong to another editing history: every element gets a fresh one.
  restamp_all(*doc, m_revisions);
  push_undo(m_doc);  // loading is undoable: the scene it replaced is one undo away
  for (auto& t : m_tools)
    if (t) t->forget_elements(*this);
  m_scene_path = path;
  replace_document(std::move(*doc));
  log::info("scene loaded from " + path);
  return true;
}

bool Editor::undo(const ActionValue&) {
  if (m_undo.empty()) return true;
  m_redo.push_back(std::move(m_doc));
  Document doc = std::move(m_undo.back());
  m_undo.pop_back();
  replace_document(std::move(doc));
  return true;
}

bool Editor::redo(const ActionValue&) {
  if (m_redo.empty()) return true;
  m_undo.push_back(std::move(m_doc));
  Document doc = std::move(m_redo.back());
  m_redo.pop_back();
  replace_document(std::move(doc));
  return true;
}

bool Editor::clear(const ActionValue&) {
  m_region.discard();
  change([](Document& d) { d.clear(); });
  for (auto& t : m_tools)
    if (t) t->forget_elements(*this);
  return true;
}

bool Editor::timeline_play(const ActionValue&) {
  m_timeline.play();
  return true;
}

bool Editor::timeline_pause(const ActionValue&) {
  m_timeline.pause();
  return true;
}

bool Editor::timeline_toggle(const ActionValue&) {
  m_timeline.toggle();
  return true;
}

bool Editor::timeline_seek(const ActionValue& v) {
  if (!m_timeline.seek(v.number)) return false;
  m_story.state_at(m_timeline.step());
  return true;
}

namespace {

const StoryEvent* event_by_id(const Document& d, double id) {
  for (const StoryEvent& e : d.events)
    if (double(e.id) == id) return &e;
  return nullptr;
}

}  // namespace

bool Editor::add_event(const ActionValue&) {
  const std::int64_t step = m_timeline.step();
  for (const StoryEvent& e : m_doc.events)
    if (e.step == step) {
      hint("There is already an event here.");
      return false;
    }
  // The event records every element's state now (paper 5.3).
  const StoryState recorded = m_story.state_at(step);
  return change([&](Document& d) {
    StoryEvent e;
    e.id = d.next_event_id++;
    e.step = step;
    e.recorded = recorded;
    d.events.push_back(std::move(e));
  });
}

bool Editor::remove_event(const ActionValue& v) {
  if (!event_by_id(m_doc, v.number)) {
    log::warn("timeline.remove_event: no event " + v.text);
    return false;
  }
  // The arrows attached to it go with it (docs/actions.md): none is left naming an event
  // that does not exist (the scene file refuses such a reference).
  return change([&](Document& d) {
    std::erase_if(d.trajectories, [&](const Trajectory& t) { return t.event && double(t.event) == v.number; });
    std::erase_if(d.events, [&](const StoryEvent& e) { return double(e.id) == v.number; });
  });
}

bool Editor::move_event(const ActionValue& v) {
  const StoryEvent* e = event_by_id(m_doc, v.pair.x);
  Timeline at;
  if (!e || !at.seek(v.pair.y)) {
    log::warn("timeline.move_event: needs \"<event id> <seconds>\" of an existing event, got '" + v.text + "'");
    return false;
  }
  const std::int64_t step = at.step();
  for (const StoryEvent& other : m_doc.events)
    if (other.step == step && other.id != e->id) {
      hint("There is already an event there.");
      return false;
    }
  // The event records the story as it is at its new time: simulated without it.
  const std::uint32_t id = e->id;
  std::vector<StoryEvent> others;
  for (const StoryEvent& other : m_doc.events)
    if (other.id != id) others.push_back(other);
  StoryPlayer without(kSimStep);
  const StoryInputs in{&m_doc, m_geometry.get(), &m_fills->fills(), &m_imported};
  without.set_scene(bs::story_elements(in), others, 0);
  const StoryState recorded = without.state_at(step);
  return change([&](Document& d) {
    for (StoryEvent& ev : d.events)
      if (ev.id == id) {
        ev.step = step;
        ev.recorded = recorded;
      }
  });
}

bool Editor::goto_event(const ActionValue& v) {
  const StoryEvent* e = event_by_id(m_doc, v.number);
  if (!e) {
    log::warn("timeline.goto_event: no event " + v.text);
    return false;
  }
  m_timeline.seek_step(e->step);
  m_story.state_at(e->step);
  return true;
}

bool Editor::mode_create(const ActionValue&) {
  m_timeline.set_mode(StoryMode::create);
  return true;
}

bool Editor::mode_play(const ActionValue&) {
  // Play mode stops editing: a region being painted is committed, contacts in progress
  // end (their tool is deselected and selected again when editing resumes).
  m_region.commit_now();
  if (Tool* t = current()) {
    t->deselect(*this);
    t->select(*this);
  }
  m_timeline.set_mode(StoryMode::play);
  return true;
}

bool Editor::camera_reset(const ActionValue&) {
  m_camera.reset();
  return true;
}

bool Editor::camera_preset(const ActionValue& v) { return m_camera.preset(v.text.c_str()); }

bool Editor::camera_orbit(const ActionValue& v) {
  m_camera.orbit(glm::vec2(v.pair));
  return true;
}

bool Editor::camera_zoom(const ActionValue& v) {
  m_camera.zoom(float(v.number));
  return true;
}

bool Editor::camera_pan(const ActionValue& v) {
  m_camera.pan(glm::vec2(v.pair));
  return true;
}

}  // namespace bs
