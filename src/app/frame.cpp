#include "app/frame.hpp"

#include <cstring>
#include <map>
#include <vector>

#include "edit/story_scene.hpp"
#include "render/fibre_pass.hpp"
#include "render/shape_pass.hpp"
#include "derive/fill_service.hpp"

namespace bs::app {

namespace {

// Ids of the fibre pass that no document field uses (document ids count up from 1): a
// tool's guides take ids from here up.
constexpr std::uint32_t kGuideDrawIdBase = 0xFFFFFF00u;
// Visible copies of a fibre volume in depth. Each costs about 1.5-2 ms of fill on llvmpipe
// at 1280x800 (the far ones show the whole field, thin); the third is already faint.
constexpr int kFibreLayers = 3;

}  // namespace

void draw_session(Renderer& renderer, Session& session, glm::ivec2 size_px) {
  session.sync_ui();
  const Editor& editor = session.editor();
  const ToolOverlay overlay = editor.overlay();

  // Where the story has taken each element (state i belongs to element i).
  const auto& elements = editor.story_elements();
  const auto& states = editor.story_state().elements;
  std::map<ElementRef, std::size_t> element_index;
  for (std::size_t i = 0; i < elements.size() && i < states.size(); ++i) element_index[elements[i].ref] = i;
  auto state_of = [&](const ElementRef& ref, glm::vec3& rest_centre) -> const ElementState* {
    auto it = element_index.find(ref);
    if (it == element_index.end()) return nullptr;
    rest_centre = elements[it->second].rest_centre;
    return &states[it->second].second;
  };

  // Clones of container fillings are instances of their source shape's mesh, each moved by
  // its own story state.
  std::map<std::uint32_t, std::vector<glm::mat4>> clones;
  for (const FillGeometry& fill : editor.fill_geometry())
    for (std::size_t k = 0; k < fill.clones.size(); ++k) {
      const CloneInstance& c = fill.clones[k];
      glm::vec3 centre;
      const ElementState* s = state_of({c.source, fill.id, std::uint32_t(k)}, centre);
      if (s && !s->visible) continue;
      clones[c.source].push_back(s ? element_motion(*s, centre) * c.model : c.model);
    }

  std::vector<ShapeDraw> shapes;
  for (const auto& shape : editor.document().shapes) {
    const TriMesh* mesh = editor.shape_mesh(shape.id);
    if (!mesh || mesh->empty()) continue;  // still being meshed
    ShapeDraw d;
    d.id = shape.id;
    d.mesh_revision = editor.shape_mesh_revision(shape.id);
    d.mesh = mesh;
    d.color = shape.color;
    glm::vec3 centre;
    if (const ElementState* s = state_of({shape.id, 0, 0}, centre)) {
      if (!s->visible) continue;
      d.model = element_motion(*s, centre);
      d.color.a *= s->opacity;
    }
    for (const ToolOverlay::Emphasis& e : overlay.emphasis)
      if (e.shape == shape.id) {
        d.highlighted = e.highlighted;
        d.window = e.window;
      }
    if (auto it = clones.find(shape.id); it != clones.end()) d.instances = it->second;
    shapes.push_back(d);
  }

  std::vector<FibreDraw> fibres;
  for (const FibreGeometry& g : editor.fibre_geometry()) {
    FibreDraw d;
    d.id = g.id;
    d.revision = g.revision;
    d.strokes = &g.strokes;
    d.field_to_world = g.field_to_world;
    d.depth = g.depth;
    d.layers = g.synthesized ? kFibreLayers : 1;
    d.wrap = g.synthesized;
    fibres.push_back(d);
  }
  for (const ToolOverlay::Guide& g : overlay.guides) {
    FibreDraw d;
    d.id = kGuideDrawIdBase + g.id;
    d.revision = g.revision;
    d.strokes = &g.strokes;
    d.field_to_world = g.to_world;
    d.layers = 1;
    d.wrap = false;
    fibres.push_back(d);
  }

  FrameInput in;
  in.size = size_px;
  in.ink = editor.document().ink;
  in.live_ink = overlay.live_ink;
  in.ui = &session.ui().draw_list();
  in.paper_seed = 1;
  in.camera = &editor.camera();
  in.shapes = shapes;
  in.fibres = fibres;
  if (overlay.region) {
    in.region_preview = overlay.region->stamps();
    in.region_aspect = overlay.region_aspect;
    in.region_color = overlay.region_color;
  }
  renderer.draw(in);
}

}  // namespace bs::app
