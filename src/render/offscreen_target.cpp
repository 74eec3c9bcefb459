#include "render/offscreen_target.hpp"

#include <cstring>
#include <utility>

namespace bs {

OffscreenTarget::OffscreenTarget(OffscreenTarget&& o) noexcept
    : m_fbo(std::exchange(o.m_fbo, 0)), m_color(std::exchange(o.m_color, 0)), m_depth(std::exchange(o.m_depth, 0)),
      m_width(std::exchange(o.m_width, 0)), m_height(std::exchange(o.m_height, 0)) {}

OffscreenTarget& OffscreenTarget::operator=(OffscreenTarget&& o) noexcept {
  if (this != &o) {
    destroy();
    m_fbo = std::exchange(o.m_fbo, 0);
    m_color = std::exchange(o.m_color, 0);
    m_depth = std::exchange(o.m_depth, 0);
    m_width = std::exchange(o.m_width, 0);
    m_height = std::exchange(o.m_height, 0);
  }
  return *this;
}

OffscreenTarget::~OffscreenTarget() { destroy(); }

void OffscreenTarget::destroy() {
  if (m_fbo) glDeleteFramebuffers(1, &m_fbo);
  if (m_color) glDeleteRenderbuffers(1, &m_color);
  if (m_depth) glDeleteRenderbuffers(1, &m_depth);
  m_fbo = m_color = m_depth = 0;
  m_width = m_height = 0;
}

std::expected<void, std::string> OffscreenTarget::create(int width, int height) {
  destroy();
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  if (max_size <= 0) return std::unexpected("no current GL context");
  if (width < 1 || height < 1 || width > max_size || height > max_size)
    return std::unexpected("size " + std::to_string(width) + "x" + std::to_string(height) + " outside [1, " +
                           std::to_string(max_size) + "]");
  while (glGetError() != GL_NO_ERROR) {
  }
  GLint previous = 0;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
  glGenRenderbuffers(1, &m_color);
  glBindRenderbuffer(GL_RENDERBUFFER, m_color);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glGenRenderbuffers(1, &m_depth);
  glBindRenderbuffer(GL_RENDERBUFFER, m_depth);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
  glGenFramebuffers(1, &m_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, m_fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, m_color);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, m_depth);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  const GLenum err = glGetError();
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(previous));
  if (status != GL_FRAMEBUFFER_COMPLETE || err != GL_NO_ERROR) {
    destroy();
    char buf[96];
    std::snprintf(buf, sizeof buf, "framebuffer incomplete (status 0x%04x, GL error 0x%04x)", status, err);
    return std::unexpected(std::string(buf));
  }
  m_width = width;
  m_height = height;
  return {};
}

void OffscreenTarget::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, m_fbo);
  glViewport(0, 0, m_width, m_height);
}

std::vector<std::uint8_t> OffscreenTarget::read_rgba() const {
  std::vector<std::uint8_t> pixels(std::size_t(m_width) * std::size_t(m_height) * 4);
  if (!m_fbo || pixels.empty()) return pixels;
  GLint previous = 0;
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previous);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, m_fbo);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, m_width, m_height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(previous));
  // GL rows are bottom-up; images are top-down.
  const std::size_t row = std::size_t(m_width) * 4;
  std::vector<std::uint8_t> tmp(row);
  for (int y = 0; y < m_height / 2; ++y) {
    std::uint8_t* a = pixels.data() + std::size_t(y) * row;
    std::uint8_t* b = pixels.data() + std::size_t(m_height - 1 - y) * row;
    std::memcpy(tmp.data(), a, row);
    std::memcpy(a, b, row);
    std::memcpy(b, tmp.data(), row);
  }
  return pixels;
}

}  // namespace bs
