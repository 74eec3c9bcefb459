#include "app/bench_render.hpp"

#include <GLES3/gl3.h>

#include <memory>
#include <stdexcept>

#include "app/frame.hpp"
#include "core/paths.hpp"
#include "edit/action_vocabulary.hpp"
#include "io/trace_file.hpp"
#include "platform/egl_surfaceless.hpp"
#include "render/offscreen_target.hpp"

namespace bs::app {

namespace {

// Everything a headless frame needs, alive for as long as the timed body.
struct HeadlessCanvas {
  std::optional<EglSurfacelessContext> context;
  Renderer renderer;
  OffscreenTarget target;
  std::unique_ptr<Session> session;
  glm::ivec2 size;
};

std::shared_ptr<HeadlessCanvas> make_canvas(glm::ivec2 size, const std::filesystem::path& trace_path) {
  auto c = std::make_shared<HeadlessCanvas>();
  auto ctx = EglSurfacelessContext::create();
  if (!ctx) throw std::runtime_error("EGL surfaceless: " + ctx.error());
  c->context.emplace(std::move(*ctx));
  if (auto r = c->renderer.init(); !r) throw std::runtime_error("renderer: " + r.error());
  if (auto r = c->target.create(size.x, size.y); !r) throw std::runtime_error(r.error());
  c->target.bind();
  c->size = size;
  c->session = std::make_unique<Session>(size, true);
  auto trace = load_trace(trace_path, builtin_actions());
  if (!trace) throw std::runtime_error(trace.error().message());
  c->session->start_replay(std::move(*trace));
  while (!c->session->replay_finished()) c->session->step();
  return c;
}

}  // namespace

void register_render_steps(bench::Registry& registry) {
  registry.add({"canvas frame 1280x800 (ink)",
                "one headless frame of the canvas after the demo trace: paper, ink, toolbox, timeline; "
                "draw + glFinish on llvmpipe",
                [] {
                  auto c = make_canvas({1280, 800}, content_path("traces/demo.json"));
                  return std::function<void()>([c] {
                    draw_session(c->renderer, *c->session, c->size);
                    glFinish();
                  });
                },
                30});
  registry.add({"case study frame 1280x800 (orbiting)",
                "one headless frame of the case study (branching vessel, 6 cells, transparency) while the "
                "camera orbits, so the cached 3D sheet is redrawn every frame; draw + glFinish on llvmpipe",
                [] {
                  auto c = make_canvas({1280, 800}, content_path("traces/case_study.json"));
                  return std::function<void()>([c] {
                    c->session->editor().apply(ActionEvent{"camera.orbit", "0.002 0", 0});
                    draw_session(c->renderer, *c->session, c->size);
                    glFinish();
                  });
                },
                30});
  registry.add({"fibre field frame 1280x800 (flying)",
                "one headless frame of the fibre-field demo (a synthesized collagen and elastin field, 3 layers "
                "in depth) while the camera flies forward through it; draw + glFinish on llvmpipe",
                [] {
                  auto c = make_canvas({1280, 800}, content_path("traces/fibre_field.json"));
                  return std::function<void()>([c] {
                    c->session->editor().apply(ActionEvent{"camera.zoom", "1.05", 0});
                    draw_session(c->renderer, *c->session, c->size);
                    glFinish();
                  });
                },
                30});
}

}  // namespace bs::app
