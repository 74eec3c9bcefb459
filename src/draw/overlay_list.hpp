#pragma once
// What the UI wants drawn, as plain arrays in pixels (top left origin), so that the
// widgets stay GL-free and the renderer (render/ui_pass) draws them in two batches:
// every rect first, then every polyline on top (icons, ticks and markers sit over the
// panels and buttons that hold them, never under another panel).
// Colours are display-encoded (sRGB) RGBA in [0,1], straight alpha.
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

namespace bs::ui {

struct DrawRect {
  glm::vec2 min{0.0f};
  glm::vec2 max{0.0f};
  float radius = 0.0f;        // corner radius, px
  glm::vec4 fill{1.0f};
  glm::vec4 border{0.0f};
  float border_width = 0.0f;  // px, drawn inside the rect
};

struct DrawPolyline {
  std::vector<glm::vec2> points;  // px; one point draws a round dot
  float width = 1.0f;             // px, full width
  glm::vec4 color{0.0f, 0.0f, 0.0f, 1.0f};
  bool closed = false;
};

struct DrawList {
  std::vector<DrawRect> rects;
  std::vector<DrawPolyline> lines;
  // Incremented whenever the content changes, so the renderer re-tessellates and
  // re-uploads only then.
  std::uint64_t revision = 0;
};

}  // namespace bs::ui
