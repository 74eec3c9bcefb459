#include "platform/sdl_window.hpp"

#include <SDL.h>

#include <algorithm>
#include <vector>

#include "core/log.hpp"

namespace bs {

std::expected<std::unique_ptr<SdlWindow>, std::string> SdlWindow::create(const WindowSettings& settings) {
  // Touch must not turn into mouse events (fingers navigate, the mouse draws), and a
  // kiosk must not be blanked by the screensaver.
  SDL_SetHint(SDL_HINT_TOUCH_MOUSE_EVENTS, "0");
  SDL_SetHint(SDL_HINT_MOUSE_TOUCH_EVENTS, "0");
  SDL_SetHint(SDL_HINT_VIDEO_ALLOW_SCREENSAVER, "0");
  SDL_SetHint(SDL_HINT_OPENGL_ES_DRIVER, "1");
  if (SDL_InitSubSystem(SDL_INIT_VIDEO | SDL_INIT_EVENTS) != 0)
    return std::unexpected(std::string("cannot start SDL video: ") + SDL_GetError());

  SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_ES);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 0);
  SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
  SDL_GL_SetAttribute(SDL_GL_DEPTH_SIZE, 24);
  SDL_GL_SetAttribute(SDL_GL_STENCIL_SIZE, 8);

  Uint32 flags = SDL_WINDOW_OPENGL | SDL_WINDOW_ALLOW_HIGHDPI;
  if (settings.fullscreen) flags |= SDL_WINDOW_FULLSCREEN_DESKTOP;
  std::unique_ptr<SdlWindow> w(new SdlWindow);
  w->m_window = SDL_CreateWindow(settings.title.c_str(), SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED,
                                 settings.size.x, settings.size.y, flags);
  if (!w->m_window) {
    const std::string err = SDL_GetError();
    SDL_QuitSubSystem(SDL_INIT_VIDEO | SDL_INIT_EVENTS);
    return std::unexpected("cannot open a window (driver " + std::string(SDL_GetCurrentVideoDriver() ? SDL_GetCurrentVideoDriver() : "none") + "): " + err);
  }
  w->m_context = SDL_GL_CreateContext(w->m_window);
  if (!w->m_context) return std::unexpected(std::string("cannot create an OpenGL ES 3.0 context: ") + SDL_GetError());
  SDL_GL_MakeCurrent(w->m_window, static_cast<SDL_GLContext>(w->m_context));
  if (settings.vsync) {
    // Adaptive vsync first (a late frame tears instead of halving the rate), then plain.
    w->m_vsync = SDL_GL_SetSwapInterval(-1) == 0 || SDL_GL_SetSwapInterval(1) == 0;
  } else {
    SDL_GL_SetSwapInterval(0);
  }
  if (settings.fullscreen) SDL_ShowCursor(SDL_DISABLE);
  log::info(std::string("window on video driver '") + w->video_driver() + "'" + (w->m_vsync ? ", vsync" : ", no vsync"));
  return w;
}

SdlWindow::~SdlWindow() {
  if (m_context) SDL_GL_DeleteContext(static_cast<SDL_GLContext>(m_context));
  if (m_window) SDL_DestroyWindow(m_window);
  SDL_QuitSubSystem(SDL_INIT_VIDEO | SDL_INIT_EVENTS);
}

glm::ivec2 SdlWindow::drawable_size() const {
  int w = 0, h = 0;
  SDL_GL_GetDrawableSize(m_window, &w, &h);
  return {w, h};
}

glm::ivec2 SdlWindow::window_size() const {
  int w = 0, h = 0;
  SDL_GetWindowSize(m_window, &w, &h);
  return {w, h};
}

TabletPlacement SdlWindow::tablet_placement() const {
  TabletPlacement p;
  int x = 0, y = 0, w = 0, h = 0;
  SDL_GetWindowPosition(m_window, &x, &y);  // a fullscreen window: its display's origin
  SDL_GetWindowSize(m_window, &w, &h);
  p.view = {double(x), double(y), double(std::max(w, 1)), double(std::max(h, 1))};
  std::vector<ScreenRect> displays;
  for (int i = 0, n = SDL_GetNumVideoDisplays(); i < n; ++i) {
    SDL_Rect b{};
    if (SDL_GetDisplayBounds(i, &b) == 0) displays.push_back({double(b.x), double(b.y), double(b.w), double(b.h)});
  }
  p.tablet_area = desktop_tablet_area(displays, p.view);
  p.view_has_pointer = SDL_GetMouseFocus() == m_window;
  return p;
}

void SdlWindow::swap() { SDL_GL_SwapWindow(m_window); }

std::string SdlWindow::video_driver() const {
  const char* d = SDL_GetCurrentVideoDriver();
  return d ? d : "none";
}

}  // namespace bs
