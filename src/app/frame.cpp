#include "app/frame.hpp"

#include <map>

#include "edit/story_scene.hpp"
#include "derive/fill_service.hpp"

namespace bs::app {

namespace {

// Ribbon-set ids that no document field uses (document ids count up from 1): a tool's
// guides take ids from here up.
constexpr std::uint32_t kGuideDrawIdBase = 0xFFFFFF00u;
// A shape's clones drawn as an item of their own (when they move and it does not, or the
// other way round, or it is hidden): mesh-item id = the shape's id with this bit (document
// ids count up from 1 and never reach it). Their mesh is then uploaded a second time.
constexpr std::uint32_t kCloneItemIdBit = 0x80000000u;
// Visible copies of a fibre volume in depth. Each costs about 1.5-2 ms of fill on llvmpipe
// at 1280x800 (the far ones show the whole field, thin); the third is already faint.
constexpr int kFibreLayers = 3;

}  // namespace

void build_frame(Session& session, glm::ivec2 size_px, SessionFrame& out) {
  session.sync_ui();
  const Editor& editor = session.editor();
  out.overlay = editor.overlay();
  const ToolOverlay& overlay = out.overlay;

  // Where the story has taken each element (state i belongs to element i). An element
  // with a behaviour (random motion, a trajectory) is drawn as moving, so its motion never
  // re-bakes the renderer's cached still scene (draw/mesh_item.hpp).
  const auto& elements = editor.story_elements();
  const auto& states = editor.story_state().elements;
  std::map<ElementRef, std::size_t> element_index;
  for (std::size_t i = 0; i < elements.size() && i < states.size(); ++i) element_index[elements[i].ref] = i;
  struct Placed {
    const ElementState* state = nullptr;
    glm::vec3 rest_centre{0.0f};
    bool moves = false;
  };
  auto placed = [&](const ElementRef& ref) {
    Placed p;
    auto it = element_index.find(ref);
    if (it == element_index.end()) return p;
    const anim::SimElement& e = elements[it->second];
    p.state = &states[it->second].second;
    p.rest_centre = e.rest_centre;
    p.moves = e.motion != nullptr || !e.trajectories.empty();
    return p;
  };

  // Clones of container fillings are instances of their source shape's mesh, each moved by
  // its own story state.
  out.clones.clear();
  std::map<std::uint32_t, bool> clones_move;  // by source shape id
  for (const FillGeometry& fill : editor.fill_geometry())
    for (std::size_t k = 0; k < fill.clones.size(); ++k) {
      const CloneInstance& c = fill.clones[k];
      const Placed p = placed({c.source, fill.id, std::uint32_t(k)});
      if (p.state && !p.state->visible) continue;
      out.clones[c.source].push_back(p.state ? element_motion(*p.state, p.rest_centre) * c.model : c.model);
      if (p.moves) clones_move[c.source] = true;
    }

  out.meshes.clear();
  for (const auto& shape : editor.document().shapes) {
    const TriMesh* mesh = editor.shape_mesh(shape.id);
    if (!mesh || mesh->empty()) continue;  // still being meshed
    draw::MeshItem d;
    d.id = shape.id;
    d.mesh_revision = editor.shape_mesh_revision(shape.id);
    d.mesh = mesh;
    d.material.color = shape.color;
    for (const ToolOverlay::Emphasis& e : overlay.emphasis)
      if (e.shape == shape.id) {
        d.material.highlighted = e.highlighted;
        d.material.window = e.window;
      }
    draw::MeshItem clones = d;  // the clones: the source's material, their own placements
    const Placed p = placed({shape.id, 0, 0});
    bool shown = true;
    if (p.state) {
      shown = p.state->visible;
      d.model = element_motion(*p.state, p.rest_centre);
      d.material.color.a *= p.state->opacity;
    }
    d.moving = p.moves;
    const auto it = out.clones.find(shape.id);
    if (it == out.clones.end() || it->second.empty()) {
      if (shown) out.meshes.push_back(d);
      continue;
    }
    clones.instances = it->second;
    clones.moving = clones_move.count(shape.id) > 0;
    // One item when the shape and its clones draw alike (the mesh uploaded once), two when
    // one of them moves and the other does not, or the shape is hidden.
    if (shown && d.moving == clones.moving) {
      d.instances = clones.instances;
      out.meshes.push_back(d);
      continue;
    }
    if (shown) out.meshes.push_back(d);
    clones.id = shape.id | kCloneItemIdBit;
    clones.model = glm::mat4(1.0f);
    out.meshes.push_back(clones);
  }

  out.ribbons.clear();
  for (const FibreGeometry& g : editor.fibre_geometry()) {
    draw::RibbonSet d;
    d.id = g.id;
    d.revision = g.revision;
    d.strokes = g.strokes;
    d.to_world = g.field_to_world;
    d.depth = g.depth;
    d.layers = g.synthesized ? kFibreLayers : 1;
    d.wrap = g.synthesized;
    out.ribbons.push_back(d);
  }
  for (const ToolOverlay::Guide& g : overlay.guides) {
    draw::RibbonSet d;
    d.id = kGuideDrawIdBase + g.id;
    d.revision = g.revision;
    d.strokes = g.strokes;
    d.to_world = g.to_world;
    d.layers = 1;
    d.wrap = false;
    out.ribbons.push_back(d);
  }

  draw::Frame& f = out.frame;
  f = draw::Frame{};
  f.size = size_px;
  f.paper_seed = 1;
  f.camera = &editor.camera();
  f.meshes = out.meshes;
  f.ribbons = out.ribbons;
  f.ink = editor.document().ink;
  f.live_ink = overlay.live_ink;
  if (overlay.region) f.region = {overlay.region->stamps(), overlay.region_aspect, overlay.region_color};
  f.ui = &session.ui().draw_list();
}

void draw_session(Renderer& renderer, Session& session, glm::ivec2 size_px) {
  SessionFrame frame;
  build_frame(session, size_px, frame);
  renderer.draw(frame.frame);
}

}  // namespace bs::app
