#pragma once
// An SDL2 window with an OpenGL ES 3.0 context. SDL picks the video driver: x11 or
// wayland on a desktop, kmsdrm on a board without one, offscreen (EGL, no display) when
// SDL_VIDEODRIVER=offscreen. The headless path that CI uses does not come here at all:
// it uses EglSurfacelessContext.
#include <expected>
#include <memory>
#include <string>

#include <glm/vec2.hpp>

#include "input/libinput_translate.hpp"

struct SDL_Window;

namespace bs {

struct WindowSettings {
  bool fullscreen = true;        // kiosk: desktop-resolution fullscreen
  glm::ivec2 size{1280, 800};    // used when not fullscreen
  bool vsync = true;
  std::string title = "Bio-Sketch";
};

class SdlWindow {
public:
  static std::expected<std::unique_ptr<SdlWindow>, std::string> create(const WindowSettings& settings);
  ~SdlWindow();
  SdlWindow(const SdlWindow&) = delete;
  SdlWindow& operator=(const SdlWindow&) = delete;

  glm::ivec2 drawable_size() const;
  glm::ivec2 window_size() const;
  void swap();
  std::string video_driver() const;
  // Where the window lies on the desktop, for a pen tablet read through libinput: the
  // tablet area is desktop_tablet_area() of all displays, the view the window's
  // rectangle, in SDL's screen coordinates; view_has_pointer says whether SDL has the
  // pointer over this window (not over one covering it).
  TabletPlacement tablet_placement() const;
  bool vsync() const { return m_vsync; }
  SDL_Window* handle() const { return m_window; }

private:
  SdlWindow() = default;
  SDL_Window* m_window = nullptr;
  void* m_context = nullptr;
  bool m_vsync = false;
};

}  // namespace bs
