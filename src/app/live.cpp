#include "app/live.hpp"

#include <GLES3/gl3.h>
#include <SDL.h>

#include <chrono>
#include <thread>

#include "app/frame.hpp"
#include "app/load_trace_or_report.hpp"
#include "core/log.hpp"
#include "platform/libinput_source.hpp"
#include "platform/sdl_input.hpp"
#include "platform/sdl_window.hpp"
#include "platform/watchdog.hpp"
#include "render/offscreen_target.hpp"
#include "render/png_io.hpp"

namespace bs::app {

namespace {

double wall_seconds() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

// At most this many simulation steps per frame: after a stall (a slow frame, the
// machine swapping) the simulation slows down instead of spiralling.
constexpr int kMaxStepsPerFrame = 8;

}  // namespace

int run_live(const Options& o) {
  std::optional<Trace> trace;
  if (!o.replay.empty()) {
    trace = load_trace_or_report(o.replay);
    if (!trace) return 2;
  }
  WindowSettings ws;
  ws.fullscreen = !o.window.has_value();
  if (o.window) ws.size = *o.window;
  auto window = SdlWindow::create(ws);
  if (!window) {
    log::error(window.error());
    return 1;
  }
  auto& win = **window;
  Renderer renderer;
  if (auto r = renderer.init(); !r) {
    log::error("renderer: " + r.error());
    return 1;
  }

  Session session(win.drawable_size(), false);
  if (!o.record.empty()) session.start_recording(o.record);
  if (trace) session.start_replay(std::move(*trace));

  // Input sources. SDL gives the keys, the mouse and, on a desktop, the touchscreen.
  // On a board without a desktop SDL has no pen: libinput reads tablets and touchscreens
  // and SDL's pointer events (its own copies of them) are not used. On a desktop SDL2
  // delivers a pen tablet as a plain mouse (no pressure, tilt or eraser), so the tablet
  // alone is read through libinput too where the user may read it (group input, or the
  // rule in deploy/udev/); while the pen owns the system pointer SDL's mouse events are
  // its duplicates and are dropped (SdlInput::set_mouse_suppressed).
  SdlInput sdl_input;
  std::unique_ptr<LibinputSource> libinput;
  const std::string driver = win.video_driver();
  const bool board = driver == "kmsdrm";
  if (board) {
    auto src = LibinputSource::open({.devices = LibinputDevices::pens_and_touch});
    if (src)
      libinput = std::move(*src);
    else
      log::warn("no libinput input (" + src.error() + "); using SDL's mouse and touch only");
  } else if (driver == "wayland" && !ws.fullscreen) {
    // Wayland tells no window where it is on the screen, and the tablet covers the screen.
    log::warn("pen tablet: a Wayland window does not know where it is on the screen, so the pen cannot be "
              "placed on it; pressure and eraser need fullscreen (run without --window); using SDL's mouse");
  } else if (driver == "x11" || driver == "wayland") {
    auto src = LibinputSource::open({.devices = LibinputDevices::pens_only});
    if (src)
      libinput = std::move(*src);
    else
      log::warn("pen tablet: " + src.error() + "; pressure and eraser unavailable, using SDL's mouse");
  }
  const bool sdl_pointers = !(board && libinput);

  Watchdog watchdog;
  bool ready_sent = false;
  bool quit = false;
  bool exported = false;
  double accumulator = 0;
  double last = wall_seconds();
  while (!quit) {
    const glm::ivec2 wsize = win.window_size();
    const glm::ivec2 dsize = win.drawable_size();
    if (dsize != session.view()) session.resize(dsize);

    // Input is applied as soon as it arrives, before drawing, so ink never lags a frame
    // behind the pen; it is stamped with the simulation time of the next step. libinput
    // first: it reads the kernel directly, ahead of the compositor's copy of the same pen
    // motion that reaches SDL, so the pen takes the pointer before its duplicates come.
    std::vector<PointerEvent> pen;
    if (libinput) {
      if (!board) libinput->set_placement(win.tablet_placement());
      pen = libinput->poll();
      if (auto cancel = sdl_input.set_mouse_suppressed(libinput->pen_owns_pointer(), session.now()))
        session.feed_live(*cancel);
    }
    SDL_Event e;
    while (SDL_PollEvent(&e)) {
      const auto t = sdl_input.translate(e, wsize, session.now(), ws.fullscreen);
      if (std::holds_alternative<QuitRequest>(t)) quit = true;
      if (!sdl_pointers && std::holds_alternative<PointerEvent>(t)) continue;  // libinput has them
      if (auto* p = std::get_if<PointerEvent>(&t)) session.feed_live(*p);
      if (auto* a = std::get_if<ActionEvent>(&t)) session.feed_live(*a);
    }
    for (PointerEvent& p : pen) {
      p.time = session.now();
      p.modifiers = sdl_input.modifiers();  // libinput reads no keyboard
      session.feed_live(p);
    }

    const double now = wall_seconds();
    accumulator += std::min(now - last, 0.25);
    last = now;
    int steps = 0;
    while (accumulator >= kSimStep && steps < kMaxStepsPerFrame) {
      session.step();
      accumulator -= kSimStep;
      ++steps;
    }
    if (steps == kMaxStepsPerFrame) accumulator = 0;

    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    draw_session(renderer, session, dsize);
    win.swap();
    if (!win.vsync()) std::this_thread::sleep_for(std::chrono::milliseconds(2));

    if (!ready_sent) {
      watchdog.ready();
      ready_sent = true;
    }
    watchdog.feed(now);

    if (session.replay_active() && session.replay_finished() && !o.export_gltf.empty() && !exported) {
      exported = true;
      if (!session.export_gltf(o.export_gltf)) return 1;
    }
    if (session.replay_active() && session.replay_finished() && !o.screenshot.empty()) {
      // The frame after the replay ends, drawn again offscreen at the window's size.
      OffscreenTarget target;
      if (auto r = target.create(dsize.x, dsize.y); !r) {
        log::error(r.error());
        return 1;
      }
      target.bind();
      draw_session(renderer, session, dsize);
      if (auto r = write_png(o.screenshot, dsize.x, dsize.y, target.read_rgba()); !r) {
        log::error(r.error());  // names the file
        return 1;
      }
      quit = true;
    }
  }
  if (auto err = session.finish_recording()) {
    log::error(*err);
    return 1;
  }
  return 0;
}

}  // namespace bs::app
