#include "platform/egl_surfaceless.hpp"

#include <cstdio>
#include <cstring>
#include <utility>

#include <EGL/egl.h>
#include <EGL/eglext.h>

namespace bs {
namespace {

std::string egl_error(const char* what) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s failed (EGL error 0x%04x)", what, unsigned(eglGetError()));
  return buf;
}

bool has_extension(const char* list, const char* name) {
  if (!list) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)); p += n)
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

}  // namespace

std::expected<EglSurfacelessContext, std::string> EglSurfacelessContext::create() {
  // Client extensions are queried on EGL_NO_DISPLAY.
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!has_extension(client, "EGL_MESA_platform_surfaceless"))
    return std::unexpected("EGL has no EGL_MESA_platform_surfaceless (is Mesa's libEGL installed?)");
  auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!get_platform_display) return std::unexpected("EGL has no eglGetPlatformDisplayEXT");

  EglSurfacelessContext ctx;
  EGLDisplay dpy = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (dpy == EGL_NO_DISPLAY) return std::unexpected(egl_error("eglGetPlatformDisplayEXT(surfaceless)"));
  EGLint major = 0, minor = 0;
  if (!eglInitialize(dpy, &major, &minor)) return std::unexpected(egl_error("eglInitialize(surfaceless display)"));
  ctx.m_display = dpy;

  const EGLint config_attribs[] = {EGL_SURFACE_TYPE, 0, EGL_RENDERABLE_TYPE, EGL_OPENGL_ES3_BIT,
                                   EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
                                   EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (!eglChooseConfig(dpy, config_attribs, &config, 1, &count)) return std::unexpected(egl_error("eglChooseConfig"));
  if (count < 1) return std::unexpected("no EGL config with OpenGL ES 3 and no surface (EGL_SURFACE_TYPE 0)");
  if (!eglBindAPI(EGL_OPENGL_ES_API)) return std::unexpected(egl_error("eglBindAPI(EGL_OPENGL_ES_API)"));
  const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 0, EGL_NONE};
  EGLContext c = eglCreateContext(dpy, config, EGL_NO_CONTEXT, context_attribs);
  if (c == EGL_NO_CONTEXT) return std::unexpected(egl_error("eglCreateContext(OpenGL ES 3.0)"));
  ctx.m_context = c;
  if (auto r = ctx.make_current(); !r) return std::unexpected(r.error());
  return ctx;
}

EglSurfacelessContext::EglSurfacelessContext(EglSurfacelessContext&& o) noexcept
    : m_display(std::exchange(o.m_display, nullptr)), m_context(std::exchange(o.m_context, nullptr)) {}

EglSurfacelessContext& EglSurfacelessContext::operator=(EglSurfacelessContext&& o) noexcept {
  if (this != &o) {
    destroy();
    m_display = std::exchange(o.m_display, nullptr);
    m_context = std::exchange(o.m_context, nullptr);
  }
  return *this;
}

EglSurfacelessContext::~EglSurfacelessContext() { destroy(); }

void EglSurfacelessContext::destroy() {
  if (!m_display) return;
  if (m_context) {
    if (eglGetCurrentContext() == m_context) eglMakeCurrent(m_display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(m_display, m_context);
  }
  // The display is shared process-wide by Mesa (same platform + native display give
  // the same EGLDisplay); terminating it would break another live context, so leave it.
  m_display = nullptr;
  m_context = nullptr;
}

std::expected<void, std::string> EglSurfacelessContext::make_current() const {
  if (!m_display || !m_context) return std::unexpected("EGL context was moved from or destroyed");
  if (!eglMakeCurrent(m_display, EGL_NO_SURFACE, EGL_NO_SURFACE, m_context))
    return std::unexpected(egl_error("eglMakeCurrent(EGL_NO_SURFACE)"));
  return {};
}

}  // namespace bs
