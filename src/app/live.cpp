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

  // On a board without a desktop SDL has no pen: read tablets and touchscreens through
  // libinput. On a desktop the compositor owns the devices and SDL delivers them.
  std::unique_ptr<LibinputSource> libinput;
  if (win.video_driver() == "kmsdrm") {
    auto src = LibinputSource::open();
    if (src)
      libinput = std::move(*src);
    else
      log::warn("no libinput input (" + src.error() + "); using SDL's mouse and touch only");
  }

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
    // behind the pen; it is stamped with the simulation time of the next step.
    SDL_Event e;
    while (SDL_PollEvent(&e)) {
      const auto t = translate_sdl_event(e, wsize, session.now(), ws.fullscreen);
      if (std::holds_alternative<QuitRequest>(t)) quit = true;
      if (libinput && std::holds_alternative<PointerEvent>(t)) continue;  // libinput has them
      if (auto* p = std::get_if<PointerEvent>(&t)) session.feed_live(*p);
      if (auto* a = std::get_if<ActionEvent>(&t)) session.feed_live(*a);
    }
    if (libinput)
      for (auto p : libinput->poll()) {
        p.time = session.now();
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
