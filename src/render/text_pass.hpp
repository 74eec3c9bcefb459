#pragma once
// The UI's texts (ui::DrawList::texts, draw/overlay_list.hpp): glyph quads sampling the
// list's R8 glyph atlas, drawn with one instanced call on top of the UI's rects and
// lines, straight alpha like them.
//
// Uploads only what changed: the instance buffer when the list (its address or
// revision) changes, the atlas texture when the atlas's revision does (a grown atlas is
// reallocated, otherwise its pixels are replaced in place). A list without texts draws
// nothing and touches no GL state, so frames without text are exactly what they were.
// GL objects: render thread only, context current.
#include <cstddef>
#include <cstdint>
#include <expected>
#include <string>

#include <GLES3/gl3.h>
#include <glm/vec2.hpp>

#include "draw/overlay_list.hpp"
#include "render/gl_program.hpp"

namespace bs {

struct TextPassStats {
  std::size_t glyphs_drawn = 0;
  bool instances_uploaded = false;  // this frame
  bool atlas_uploaded = false;      // this frame
  std::size_t atlas_uploads = 0;    // since init
};

class TextPass {
public:
  TextPass() = default;
  TextPass(const TextPass&) = delete;
  TextPass& operator=(const TextPass&) = delete;
  ~TextPass();

  std::expected<void, std::string> init();
  // Draws the list's texts into the bound framebuffer (viewport = view px). Expects
  // straight-alpha blending enabled, as the UI's other batches do.
  void draw(const ui::DrawList& list, glm::vec2 view);
  const TextPassStats& stats() const { return m_stats; }

private:
  void sync(const ui::DrawList& list);

  bool m_ready = false;
  GlProgram m_program;
  GLint m_view = -1, m_atlas = -1;
  GLuint m_vao = 0, m_vbo = 0, m_texture = 0;
  std::size_t m_capacity = 0, m_count = 0;
  glm::ivec2 m_texture_size{0};
  const ui::DrawList* m_list = nullptr;
  std::uint64_t m_list_revision = ~std::uint64_t(0);
  std::uint64_t m_atlas_revision = 0;
  TextPassStats m_stats;
};

}  // namespace bs
