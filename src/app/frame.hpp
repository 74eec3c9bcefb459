#pragma once
// Drawing one frame of a Session with the renderer: shared by the live loop, the
// headless replay and the render benchmark, so all three draw exactly the same thing.
#include "app/session.hpp"
#include "render/renderer.hpp"

namespace bs::app {

void draw_session(Renderer& renderer, Session& session, glm::ivec2 size_px);

}  // namespace bs::app
