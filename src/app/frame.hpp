#pragma once
// One frame of a Session for the renderer: shared by the live loop, the headless replay and
// the render benchmark, so all three draw exactly the same thing.
//
// build_frame is the one place that knows what the document's things are drawn as: shapes
// (their clones as instances of the source shape's mesh) become mesh items, fibre fields
// and the selected tool's 3D guides ribbon sets, the tool's shape emphasis their material;
// ink, the tool's live ink and region, and the UI list the screen overlays
// (draw/frame.hpp). The renderer sees only those generic lists.
#include <cstdint>
#include <map>
#include <vector>

#include <glm/mat4x4.hpp>

#include "app/session.hpp"
#include "draw/frame.hpp"
#include "edit/tool.hpp"
#include "render/renderer.hpp"

namespace bs::app {

// The draw lists of one frame and the storage they point into (with the session's own
// data): valid until the session next changes. Not copyable (the frame points into it).
struct SessionFrame {
  SessionFrame() = default;
  SessionFrame(const SessionFrame&) = delete;
  SessionFrame& operator=(const SessionFrame&) = delete;

  draw::Frame frame;
  std::vector<draw::MeshItem> meshes;
  std::vector<draw::RibbonSet> ribbons;
  std::map<std::uint32_t, std::vector<glm::mat4>> clones;  // by source shape id
  ToolOverlay overlay;
};

// Fills `out` (replacing what it held) with the session's frame at size_px.
void build_frame(Session& session, glm::ivec2 size_px, SessionFrame& out);
void draw_session(Renderer& renderer, Session& session, glm::ivec2 size_px);

}  // namespace bs::app
