#include "app/frame.hpp"

#include <cstring>
#include <map>
#include <vector>

#include "render/fibre_pass.hpp"
#include "render/shape_pass.hpp"
#include "derive/fill_service.hpp"

namespace bs::app {

namespace {

// Ids of the fibre pass that no document field uses (document ids count up from 1).
constexpr std::uint32_t kTextureFrameDrawId = 0xFFFFFFF0u;
// Visible copies of a fibre volume in depth. Each costs about 1.5-2 ms of fill on llvmpipe
// at 1280x800 (the far ones show the whole field, thin); the third is already faint.
constexpr int kFibreLayers = 3;

// The texture tool's frame as four thin grey strokes at the frame's depth, drawn like an
// exemplar (once, flat), so the person sees where the exemplar goes.
std::vector<synth::Stroke3D> frame_outline(const TextureFrame& f) {
  const glm::vec2 c[4] = {f.min, {f.max.x, f.min.y}, f.max, {f.min.x, f.max.y}};
  const float width = 0.004f * (f.max.x - f.min.x);
  std::vector<synth::Stroke3D> out;
  for (int i = 0; i < 4; ++i) {
    synth::Stroke3D s;
    s.points = {{c[i], 0.0f}, {c[(i + 1) % 4], 0.0f}};
    s.color = {0.25f, 0.25f, 0.25f, 0.8f};
    s.width = width;
    out.push_back(std::move(s));
  }
  return out;
}

std::uint64_t bits_of(const TextureFrame& f) {
  // A revision for the outline's upload: changes whenever the frame does.
  std::uint64_t h = 1469598103934665603ull;
  const auto* p = reinterpret_cast<const unsigned char*>(&f);
  for (std::size_t i = 0; i < sizeof f; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

}  // namespace

void draw_session(Renderer& renderer, Session& session, glm::ivec2 size_px) {
  session.sync_ui();
  const Editor& editor = session.editor();
  const auto live = editor.live_strokes();

  // Clones of container fillings are instances of their source shape's mesh.
  std::map<std::uint32_t, std::vector<glm::mat4>> clones;
  for (const FillGeometry& fill : editor.fill_geometry())
    for (const CloneInstance& c : fill.clones) clones[c.source].push_back(c.model);

  std::vector<ShapeDraw> shapes;
  for (const auto& shape : editor.document().shapes) {
    const TriMesh* mesh = editor.shape_mesh(shape.id);
    if (!mesh || mesh->empty()) continue;  // still being meshed
    ShapeDraw d;
    d.id = shape.id;
    d.mesh_revision = editor.shape_mesh_revision(shape.id);
    d.mesh = mesh;
    d.color = shape.color;
    if (editor.tool() == Tool::fill && shape.id == editor.fill_container()) {
      // The chosen container opens where it was tapped, so the sub-shapes painted into it show.
      d.window = editor.fill_window();
      d.highlighted = true;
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
  std::vector<synth::Stroke3D> outline;
  if (editor.tool() == Tool::texture && editor.texture_frame()) {
    const TextureFrame& f = *editor.texture_frame();
    outline = frame_outline(f);
    FibreDraw d;
    d.id = kTextureFrameDrawId;
    d.revision = bits_of(f);
    d.strokes = &outline;
    FibreField plane_only;
    plane_only.plane = f.plane;
    d.field_to_world = plane_only.field_to_world();
    d.layers = 1;
    d.wrap = false;
    fibres.push_back(d);
  }

  FrameInput in;
  in.size = size_px;
  in.ink = editor.document().ink;
  in.live_ink = live;
  in.ui = &session.ui().draw_list();
  in.paper_seed = 1;
  in.camera = &editor.camera();
  in.shapes = shapes;
  in.fibres = fibres;
  const bool painting = editor.tool() == Tool::brush || editor.tool() == Tool::fill;
  if (painting && editor.brush().has_live_region()) {
    in.region_preview = editor.brush().live_region().stamps();
    in.region_aspect = editor.brush().aspect();
    const glm::vec4 c = category_info(editor.category()).color;
    in.region_color = {c.r, c.g, c.b, 0.35f};
  }
  renderer.draw(in);
}

}  // namespace bs::app
