#include "render/region_preview.hpp"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/vec3.hpp>

#include "sketch/stroke_ribbon.hpp"

namespace bs {
namespace {

bool same_stamp(const BrushStamp& a, const BrushStamp& b) {
  return a.center == b.center && a.radius == b.radius && a.erase == b.erase;
}

bool valid_stamp(const BrushStamp& s) {
  return std::isfinite(s.center.x) && std::isfinite(s.center.y) && std::isfinite(s.radius) && s.radius > 0.0f;
}

}  // namespace

RegionPreview::~RegionPreview() {
  if (!m_ready) return;
  if (m_vbo) glDeleteBuffers(1, &m_vbo);
  if (m_vao) glDeleteVertexArrays(1, &m_vao);
  if (m_empty_vao) glDeleteVertexArrays(1, &m_empty_vao);
  if (m_mask_fbo) glDeleteFramebuffers(1, &m_mask_fbo);
  if (m_mask_tex) glDeleteTextures(1, &m_mask_tex);
}

std::expected<void, std::string> RegionPreview::init() {
  if (m_ready) return {};
  auto stamp = GlProgram::build("region_stamp.vert", "region_stamp.frag");
  if (!stamp) return std::unexpected(stamp.error());
  auto composite = GlProgram::build("region_composite.vert", "region_composite.frag");
  if (!composite) return std::unexpected(composite.error());
  m_stamp = std::move(*stamp);
  m_composite = std::move(*composite);
  m_s_view = m_stamp.uniform("u_view");
  m_s_ramp = m_stamp.uniform("u_ramp");
  m_s_erase = m_stamp.uniform("u_erase");
  m_c_view = m_composite.uniform("u_view");
  m_c_rect = m_composite.uniform("u_rect");
  m_c_mask = m_composite.uniform("u_mask");
  m_c_ramp = m_composite.uniform("u_ramp");
  m_c_wash = m_composite.uniform("u_wash");
  m_c_edge = m_composite.uniform("u_edge");
  m_c_edge_px = m_composite.uniform("u_edge_px");
  m_c_view_height = m_composite.uniform("u_view_height");

  glGenVertexArrays(1, &m_vao);
  glGenBuffers(1, &m_vbo);
  glBindVertexArray(m_vao);
  glBindBuffer(GL_ARRAY_BUFFER, m_vbo);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
  glVertexAttribDivisor(0, 1);
  glBindVertexArray(0);
  glGenVertexArrays(1, &m_empty_vao);
  m_ready = true;
  return {};
}

void RegionPreview::ensure_mask(glm::ivec2 size) {
  if (m_mask_tex && size == m_mask_size) return;
  if (m_mask_fbo) glDeleteFramebuffers(1, &m_mask_fbo);
  if (m_mask_tex) glDeleteTextures(1, &m_mask_tex);
  glGenTextures(1, &m_mask_tex);
  glBindTexture(GL_TEXTURE_2D, m_mask_tex);
  glTexStorage2D(GL_TEXTURE_2D, 1, GL_R8, size.x, size.y);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glGenFramebuffers(1, &m_mask_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, m_mask_fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, m_mask_tex, 0);
  m_mask_size = size;
  m_mask_clean = false;
}

void RegionPreview::draw(std::span<const BrushStamp> stamps, float aspect, glm::vec4 color, glm::ivec2 size,
                         GLint target_fbo) {
  m_stats = RegionPreviewStats{};
  if (!m_ready || size.x < 1 || size.y < 1) return;
  if (stamps.empty()) {
    if (!m_drawn.empty()) m_mask_clean = false;  // the mask still holds the last region
    m_drawn.clear();
    return;
  }
  if (!(aspect > 0.0f) || !std::isfinite(aspect)) aspect = float(size.x) / float(size.y);
  const float ramp = std::max(look.ramp_px, 2.0f * look.edge_px + 2.0f);

  ensure_mask(size);
  std::size_t from = m_drawn.size();
  const bool append = m_mask_clean && aspect == m_drawn_aspect && ramp == m_drawn_ramp &&
                      stamps.size() >= m_drawn.size() &&
                      std::equal(m_drawn.begin(), m_drawn.end(), stamps.begin(), same_stamp);
  glBindFramebuffer(GL_FRAMEBUFFER, m_mask_fbo);
  glViewport(0, 0, size.x, size.y);
  if (!append) {
    glDisable(GL_BLEND);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    from = 0;
    m_drawn.clear();
    m_bounds = glm::vec4(1e30f, 1e30f, -1e30f, -1e30f);
    m_stats.rebuilt = true;
  }
  m_drawn_aspect = aspect;
  m_drawn_ramp = ramp;
  m_mask_clean = true;

  // Valid new stamps in px, then one instanced draw per run of paint or erase stamps.
  const glm::vec2 to_px{float(size.x) / aspect, float(size.y)};
  std::vector<float> px;
  std::vector<std::pair<std::size_t, bool>> runs;  // (first instance, erase)
  px.reserve((stamps.size() - from) * 3);
  const float pad = 0.5f * ramp + 1.0f;
  for (std::size_t i = from; i < stamps.size(); ++i) {
    const BrushStamp& s = stamps[i];
    m_drawn.push_back(s);
    if (!valid_stamp(s)) continue;
    const glm::vec2 c = s.center * to_px;
    const float r = s.radius * float(size.y);
    if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(r)) continue;
    if (runs.empty() || runs.back().second != s.erase) runs.push_back({px.size() / 3, s.erase});
    px.insert(px.end(), {c.x, c.y, r});
    if (!s.erase)
      m_bounds = glm::vec4(std::min(m_bounds.x, c.x - r - pad), std::min(m_bounds.y, c.y - r - pad),
                           std::max(m_bounds.z, c.x + r + pad), std::max(m_bounds.w, c.y + r + pad));
  }
  const std::size_t count = px.size() / 3;
  if (count) {
    glBindBuffer(GL_ARRAY_BUFFER, m_vbo);
    if (px.size() > m_vbo_capacity) {
      m_vbo_capacity = std::max<std::size_t>(px.size() * 2, 3 * 1024);
      glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(m_vbo_capacity * sizeof(float)), nullptr, GL_DYNAMIC_DRAW);
    }
    glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(px.size() * sizeof(float)), px.data());
    glUseProgram(m_stamp.id());
    glUniform2f(m_s_view, float(size.x), float(size.y));
    glUniform1f(m_s_ramp, ramp);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glBindVertexArray(m_vao);
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const std::size_t first = runs[k].first;
      const std::size_t end = k + 1 < runs.size() ? runs[k + 1].first : count;
      glBlendEquation(runs[k].second ? GL_MIN : GL_MAX);
      glUniform1f(m_s_erase, runs[k].second ? 1.0f : 0.0f);
      // Instance offsets by re-pointing the attribute: ES 3.0 has no base instance.
      glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float),
                            reinterpret_cast<void*>(first * 3 * sizeof(float)));
      glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, GLsizei(end - first));
    }
    glBindVertexArray(0);
    glBlendEquation(GL_FUNC_ADD);
    m_stats.stamps_drawn = count;
  }

  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(target_fbo));
  glViewport(0, 0, size.x, size.y);
  const glm::vec4 rect{std::max(m_bounds.x, 0.0f), std::max(m_bounds.y, 0.0f), std::min(m_bounds.z, float(size.x)),
                       std::min(m_bounds.w, float(size.y))};
  if (!(rect.x < rect.z && rect.y < rect.w)) return;  // all paint off screen, or none
  const glm::vec4 lin = glm::clamp(color, glm::vec4(0.0f), glm::vec4(1.0f));
  const glm::vec4 wash = linear_to_srgb(lin);
  const glm::vec3 edge = glm::vec3(wash) * look.edge_darken;
  glUseProgram(m_composite.id());
  glUniform2f(m_c_view, float(size.x), float(size.y));
  glUniform4f(m_c_rect, rect.x, rect.y, rect.z, rect.w);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, m_mask_tex);
  glUniform1i(m_c_mask, 0);
  glUniform1f(m_c_ramp, ramp);
  glUniform4f(m_c_wash, wash.r, wash.g, wash.b, std::isfinite(lin.a) ? lin.a : 0.0f);
  glUniform4f(m_c_edge, edge.r, edge.g, edge.b, look.edge_opacity);
  glUniform1f(m_c_edge_px, look.edge_px);
  glUniform1f(m_c_view_height, float(size.y));
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glBindVertexArray(m_empty_vao);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  glBindVertexArray(0);
}

}  // namespace bs
