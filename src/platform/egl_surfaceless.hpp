#pragma once
// A GLES 3 context with no window and no display server: Mesa's surfaceless platform
// (EGL_MESA_platform_surfaceless). Headless replay, screenshots and the render tests use
// it; rendering goes to an OffscreenTarget (render/offscreen_target.hpp).
// On this project's machines (no /dev/dri) Mesa picks llvmpipe.
#include <expected>
#include <string>

namespace bs {

class EglSurfacelessContext {
public:
  // Creates the context and makes it current on the calling thread.
  static std::expected<EglSurfacelessContext, std::string> create();

  EglSurfacelessContext(const EglSurfacelessContext&) = delete;
  EglSurfacelessContext& operator=(const EglSurfacelessContext&) = delete;
  EglSurfacelessContext(EglSurfacelessContext&& o) noexcept;
  EglSurfacelessContext& operator=(EglSurfacelessContext&& o) noexcept;
  ~EglSurfacelessContext();

  // Makes the context current on the calling thread (with no surface).
  std::expected<void, std::string> make_current() const;

private:
  EglSurfacelessContext() = default;
  void destroy();
  void* m_display = nullptr;  // EGLDisplay
  void* m_context = nullptr;  // EGLContext
};

}  // namespace bs
