#include "app/frame.hpp"

namespace bs::app {

void draw_session(Renderer& renderer, Session& session, glm::ivec2 size_px) {
  session.sync_ui();
  const auto live = session.editor().live_strokes();
  FrameInput in;
  in.size = size_px;
  in.ink = session.editor().document().ink;
  in.live_ink = live;
  in.ui = &session.ui().draw_list();
  in.paper_seed = 1;
  renderer.draw(in);
}

}  // namespace bs::app
