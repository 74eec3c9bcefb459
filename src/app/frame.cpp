#include "app/frame.hpp"

#include <vector>

#include "render/shape_pass.hpp"

namespace bs::app {

void draw_session(Renderer& renderer, Session& session, glm::ivec2 size_px) {
  session.sync_ui();
  const Editor& editor = session.editor();
  const auto live = editor.live_strokes();

  std::vector<ShapeDraw> shapes;
  for (const auto& shape : editor.document().shapes) {
    const TriMesh* mesh = editor.shape_mesh(shape.id);
    if (!mesh || mesh->empty()) continue;  // still being meshed
    shapes.push_back({shape.id, editor.shape_mesh_revision(shape.id), mesh, shape.color, false});
  }

  FrameInput in;
  in.size = size_px;
  in.ink = editor.document().ink;
  in.live_ink = live;
  in.ui = &session.ui().draw_list();
  in.paper_seed = 1;
  in.camera = &editor.camera();
  in.shapes = shapes;
  if (editor.tool() == Tool::brush && editor.brush().has_live_region()) {
    in.region_preview = editor.brush().live_region().stamps();
    in.region_aspect = editor.brush().aspect();
    const glm::vec4 c = category_info(editor.category()).color;
    in.region_color = {c.r, c.g, c.b, 0.35f};
  }
  renderer.draw(in);
}

}  // namespace bs::app
