#pragma once
// A framebuffer to render into without a window (headless replay, screenshots, tests):
// RGBA8 colour renderbuffer plus a depth24/stencil8 renderbuffer. GL objects are created
// and freed on the render thread, with the context current.
#include <cstdint>
#include <expected>
#include <string>
#include <vector>

#include <GLES3/gl3.h>

namespace bs {

class OffscreenTarget {
public:
  OffscreenTarget() = default;
  OffscreenTarget(const OffscreenTarget&) = delete;
  OffscreenTarget& operator=(const OffscreenTarget&) = delete;
  OffscreenTarget(OffscreenTarget&& o) noexcept;
  OffscreenTarget& operator=(OffscreenTarget&& o) noexcept;
  ~OffscreenTarget();

  // (Re)creates the target; sizes must be in [1, GL_MAX_RENDERBUFFER_SIZE].
  std::expected<void, std::string> create(int width, int height);
  // Binds it as the draw and read framebuffer and sets the viewport to cover it.
  void bind() const;
  // The colour buffer, RGBA8, rows top-down (row 0 is the top of the image).
  std::vector<std::uint8_t> read_rgba() const;

  int width() const { return m_width; }
  int height() const { return m_height; }
  GLuint framebuffer() const { return m_fbo; }

private:
  void destroy();
  GLuint m_fbo = 0, m_color = 0, m_depth = 0;
  int m_width = 0, m_height = 0;
};

}  // namespace bs
