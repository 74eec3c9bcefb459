#include "app/headless.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "app/frame.hpp"
#include "app/load_trace_or_report.hpp"
#include "core/atomic_file.hpp"
#include "core/log.hpp"
#include "core/sim_clock.hpp"
#include "core/number_text.hpp"
#include "platform/egl_surfaceless.hpp"
#include "render/offscreen_target.hpp"
#include "render/png_io.hpp"
#include "story/story_digest.hpp"

namespace bs::app {

namespace {

bool save_frame(OffscreenTarget& target, glm::ivec2 size, const std::filesystem::path& path) {
  const auto rgba = target.read_rgba();
  if (auto r = write_png(path, size.x, size.y, rgba); !r) {
    log::error(r.error());  // names the file
    return false;
  }
  return true;
}

}  // namespace

int run_headless(const Options& o) {
  std::optional<Trace> trace;
  if (!o.replay.empty()) {
    auto t = load_trace_or_report(o.replay);
    if (!t) return 2;
    trace = std::move(*t);
  }
  glm::ivec2 size = o.window ? *o.window : trace ? trace->view : glm::ivec2{1280, 800};

  auto ctx = EglSurfacelessContext::create();
  if (!ctx) {
    log::error("headless rendering needs EGL surfaceless (Mesa): " + ctx.error());
    return 1;
  }
  Renderer renderer;
  if (auto r = renderer.init(); !r) {
    log::error("renderer: " + r.error());
    return 1;
  }
  OffscreenTarget target;
  if (auto r = target.create(size.x, size.y); !r) {
    log::error("offscreen target: " + r.error());
    return 1;
  }

  Session session(size, true, builtin_tools(), o.threads);
  if (!o.record.empty()) session.start_recording(o.record);
  if (!o.scene.empty() && !session.editor().apply(ActionEvent{"scene.load", o.scene, 0.0})) {
    log::error("cannot load the scene " + o.scene + " (see the message above)");
    return 2;
  }
  if (trace) session.start_replay(std::move(*trace));

  if (!o.frames.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(o.frames, ec);
    if (ec) {
      log::error("cannot create the frames folder " + o.frames + ": " + ec.message());
      return 1;
    }
  }
  // Frames are taken on the simulation clock, never the wall clock, so a replay gives
  // the same frames on any machine.
  const std::int64_t steps_per_frame = std::max<std::int64_t>(1, std::int64_t(kSimHz / o.frame_rate + 0.5));
  int frame_index = 0;
  int written = 0;
  // --story-digest: one line per simulated second of the run, "<run step> <story step>
  // <digest>", of the story the session shows then.
  std::string digests;
  auto note_digest = [&]() {
    if (o.story_digest.empty() || session.steps() % std::int64_t(kSimHz) != 0) return;
    const StoryState& st = session.editor().story_state();
    char line[96];
    std::snprintf(line, sizeof line, "%lld %lld %016llx\n", static_cast<long long>(session.steps()),
                  static_cast<long long>(st.step), static_cast<unsigned long long>(story_digest(st)));
    digests += line;
  };
  target.bind();
  const bool replay_frames = !o.frames.empty() && !o.play_seconds;
  auto write_frame = [&]() {
    draw_session(renderer, session, size);
    char name[64];
    std::snprintf(name, sizeof name, "frame_%05d.png", frame_index++);
    if (!save_frame(target, size, std::filesystem::path(o.frames) / name)) return false;
    ++written;
    return true;
  };
  while (session.replay_active() && !session.replay_finished()) {
    session.step();
    note_digest();
    if (replay_frames && session.steps() % steps_per_frame == 0) {
      if (!write_frame()) return 1;
    }
  }
  if (o.play_seconds) {
    // The story as a visitor sees it: play mode, from the chosen time, frames on the
    // simulation clock (a frame every steps_per_frame steps, the first at the start).
    Editor& editor = session.editor();
    editor.apply(ActionEvent{"timeline.seek", format_double(o.play_from), session.now()});
    editor.apply(ActionEvent{"mode.play", "", session.now()});
    const std::int64_t steps = std::int64_t(std::llround(*o.play_seconds * kSimHz));
    for (std::int64_t k = 0; k <= steps; ++k) {
      if (!o.frames.empty() && k % steps_per_frame == 0 && !write_frame()) return 1;
      if (k < steps) {
        session.step();
        note_digest();
      }
    }
  }
  draw_session(renderer, session, size);
  if (!o.screenshot.empty()) {
    if (!save_frame(target, size, o.screenshot)) return 1;
    log::info("screenshot written to " + o.screenshot);
  }
  if (written) log::info(std::to_string(written) + " frames written to " + o.frames);
  if (!o.story_digest.empty()) {
    if (auto r = write_file_atomic(o.story_digest, digests); !r) {
      log::error(r.error());
      return 1;
    }
  }
  if (!o.export_gltf.empty() && !session.export_gltf(o.export_gltf)) return 1;
  if (auto err = session.finish_recording()) {
    log::error(*err);
    return 1;
  }
  return 0;
}

}  // namespace bs::app
