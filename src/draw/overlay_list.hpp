#pragma once
// What the UI wants drawn, as plain arrays in pixels (top left origin), so that the
// widgets stay GL-free and the renderer draws them in three batches: every rect first,
// then every polyline on top (icons, ticks and markers sit over the panels and buttons
// that hold them, never under another panel), then every text on top of both
// (render/text_pass.hpp).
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

// One glyph of a text: a screen rect and the atlas rect it shows, texel for pixel.
struct DrawGlyph {
  glm::vec2 min{0.0f}, max{0.0f};        // px
  glm::vec2 uv_min{0.0f}, uv_max{0.0f};  // atlas texels (not normalised: the atlas may grow)
};

// A run of glyphs in one colour: the atlas coverage times `color`.
struct DrawText {
  std::vector<DrawGlyph> glyphs;
  glm::vec4 color{0.0f, 0.0f, 0.0f, 1.0f};
};

// The glyph atlas the texts sample: R8 coverage, rows top-down, tightly packed
// (size.x bytes a row). The pixels belong to whoever made the list (ui/text.hpp) and
// stay valid until that owner next lays out text; `revision` is unique to one content
// of one atlas, so the renderer uploads the pixels only when it changes.
struct DrawAtlas {
  const std::uint8_t* pixels = nullptr;  // null: no atlas (no texts)
  glm::ivec2 size{0};
  std::uint64_t revision = 0;
};

struct DrawList {
  std::vector<DrawRect> rects;
  std::vector<DrawPolyline> lines;
  std::vector<DrawText> texts;
  DrawAtlas atlas;
  // Incremented whenever the content changes, so the renderer re-tessellates and
  // re-uploads only then.
  std::uint64_t revision = 0;
};

}  // namespace bs::ui
