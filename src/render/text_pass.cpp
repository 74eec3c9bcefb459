#include "render/text_pass.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "sketch/stroke_ribbon.hpp"

namespace bs {
namespace {

struct GlyphInstance {
  float rect[4];
  float uv[4];
  std::uint32_t color;
};
static_assert(sizeof(GlyphInstance) == 36);

bool finite(const ui::DrawGlyph& g) {
  return std::isfinite(g.min.x) && std::isfinite(g.min.y) && std::isfinite(g.max.x) && std::isfinite(g.max.y) &&
         std::isfinite(g.uv_min.x) && std::isfinite(g.uv_min.y) && std::isfinite(g.uv_max.x) &&
         std::isfinite(g.uv_max.y);
}

}  // namespace

TextPass::~TextPass() {
  if (!m_ready) return;
  if (m_vbo) glDeleteBuffers(1, &m_vbo);
  if (m_vao) glDeleteVertexArrays(1, &m_vao);
  if (m_texture) glDeleteTextures(1, &m_texture);
}

std::expected<void, std::string> TextPass::init() {
  if (m_ready) return {};
  auto program = GlProgram::build("text.vert", "text.frag");
  if (!program) return std::unexpected(program.error());
  m_program = std::move(*program);
  m_view = m_program.uniform("u_view");
  m_atlas = m_program.uniform("u_atlas");

  glGenVertexArrays(1, &m_vao);
  glGenBuffers(1, &m_vbo);
  glBindVertexArray(m_vao);
  glBindBuffer(GL_ARRAY_BUFFER, m_vbo);
  const GLsizei stride = sizeof(GlyphInstance);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(GlyphInstance, rect)));
  glVertexAttribDivisor(0, 1);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(GlyphInstance, uv)));
  glVertexAttribDivisor(1, 1);
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride, reinterpret_cast<void*>(offsetof(GlyphInstance, color)));
  glVertexAttribDivisor(2, 1);
  glBindVertexArray(0);
  if (const GLenum err = glGetError(); err != GL_NO_ERROR)
    return std::unexpected("GL error " + std::to_string(err) + " while creating the text pass");
  m_ready = true;
  return {};
}

void TextPass::sync(const ui::DrawList& list) {
  const ui::DrawAtlas& atlas = list.atlas;
  const bool atlas_ok = atlas.pixels && atlas.size.x > 0 && atlas.size.y > 0;
  if (atlas_ok && atlas.revision != m_atlas_revision) {
    if (!m_texture) glGenTextures(1, &m_texture);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, m_texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);  // rows are tightly packed bytes
    if (atlas.size != m_texture_size) {
      glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, atlas.size.x, atlas.size.y, 0, GL_RED, GL_UNSIGNED_BYTE, atlas.pixels);
      // Quads map texels to pixels one to one; linear filtering only matters where a
      // caller placed a quad off the pixel grid, and the atlas's gutters keep it clean.
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
      m_texture_size = atlas.size;
    } else {
      glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, atlas.size.x, atlas.size.y, GL_RED, GL_UNSIGNED_BYTE, atlas.pixels);
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    m_atlas_revision = atlas.revision;
    m_stats.atlas_uploaded = true;
    ++m_stats.atlas_uploads;
  }

  if (&list == m_list && list.revision == m_list_revision) return;
  m_list = &list;
  m_list_revision = list.revision;
  std::vector<GlyphInstance> instances;
  if (atlas_ok)
    for (const ui::DrawText& t : list.texts) {
      const std::uint32_t color = pack_rgba8(t.color);
      for (const ui::DrawGlyph& g : t.glyphs)
        if (finite(g))
          instances.push_back({{g.min.x, g.min.y, g.max.x, g.max.y}, {g.uv_min.x, g.uv_min.y, g.uv_max.x, g.uv_max.y},
                               color});
    }
  glBindBuffer(GL_ARRAY_BUFFER, m_vbo);
  if (instances.size() > m_capacity) {
    m_capacity = std::max<std::size_t>(instances.size() * 2, 256);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(m_capacity * sizeof(GlyphInstance)), nullptr, GL_DYNAMIC_DRAW);
  }
  if (!instances.empty())
    glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(instances.size() * sizeof(GlyphInstance)), instances.data());
  m_count = instances.size();
  m_stats.instances_uploaded = true;
}

void TextPass::draw(const ui::DrawList& list, glm::vec2 view) {
  m_stats.glyphs_drawn = 0;
  m_stats.instances_uploaded = false;
  m_stats.atlas_uploaded = false;
  if (!m_ready || list.texts.empty()) return;
  sync(list);
  if (m_count == 0 || !m_texture) return;
  glUseProgram(m_program.id());
  glUniform2f(m_view, view.x, view.y);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, m_texture);
  glUniform1i(m_atlas, 0);
  glBindVertexArray(m_vao);
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, GLsizei(m_count));
  glBindVertexArray(0);
  m_stats.glyphs_drawn = m_count;
}

}  // namespace bs
