#include "app/frame.hpp"

#include "derive/fill_service.hpp"

namespace bs::app {

namespace {

// Ribbon-set ids that no document field uses (document ids count up from 1): a tool's
// guides take ids from here up.
constexpr std::uint32_t kGuideDrawIdBase = 0xFFFFFF00u;
// Visible copies of a fibre volume in depth. Each costs about 1.5-2 ms of fill on llvmpipe
// at 1280x800 (the far ones show the whole field, thin); the third is already faint.
constexpr int kFibreLayers = 3;

}  // namespace

void build_frame(Session& session, glm::ivec2 size_px, SessionFrame& out) {
  session.sync_ui();
  const Editor& editor = session.editor();
  out.overlay = editor.overlay();
  const ToolOverlay& overlay = out.overlay;

  // Clones of container fillings are instances of their source shape's mesh.
  out.clones.clear();
  for (const FillGeometry& fill : editor.fill_geometry())
    for (const CloneInstance& c : fill.clones) out.clones[c.source].push_back(c.model);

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
    if (auto it = out.clones.find(shape.id); it != out.clones.end()) d.instances = it->second;
    out.meshes.push_back(d);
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
