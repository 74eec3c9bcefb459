#include "app/bench_render.hpp"

#include <GLES3/gl3.h>

#include <memory>
#include <stdexcept>

#include "app/frame.hpp"
#include "core/paths.hpp"
#include "edit/action_vocabulary.hpp"
#include "platform/egl_surfaceless.hpp"
#include "render/offscreen_target.hpp"
#include "ui/text.hpp"

namespace bs::app {

namespace {

constexpr const char* kBenchHint = "Start the arrow on a cell, then draw it to the place it points to";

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
  registry.add({"canvas frame 1280x800 (ink, hint)",
                "the canvas frame above with a two-line hint above the timeline (its panel and 51 glyphs in the "
                "text pass); draw + glFinish on llvmpipe",
                [] {
                  auto c = make_canvas({1280, 800}, content_path("traces/demo.json"));
                  ui::UiState st = c->session->ui().state();
                  st.hint = kBenchHint;
                  c->session->ui().set_state(st);
                  return std::function<void()>([c] {
                    draw_session(c->renderer, *c->session, c->size);
                    glFinish();
                  });
                },
                30});
  // GL-free, but part of the UI's frame: what a new hint costs the frame it appears in.
  registry.add({"hint text layout",
                "shaping (HarfBuzz) and line breaking of a 67-character hint at the UI's size at 1280 px "
                "(13 px em), 55 characters a line; a new text every run (a cache miss), glyphs already in the atlas",
                [] {
                  auto engine = std::make_shared<ui::TextEngine>();
                  if (!engine->has_font()) throw std::runtime_error("no font (install fonts-dejavu-core)");
                  ui::TextStyle style;
                  style.font_px = 13;
                  style.max_width_px = 900.0f;
                  style.max_line_chars = 55;
                  style.align = ui::TextAlign::centre;
                  engine->layout(std::string(kBenchHint) + " 0123456789", style);  // every glyph rasterised
                  auto run = std::make_shared<int>(0);
                  return std::function<void()>([engine, style, run] {
                    std::string text = kBenchHint;
                    text += ' ';
                    text += std::to_string((*run)++);
                    if (engine->layout(text, style)->quads.empty()) throw std::runtime_error("no glyphs");
                  });
                },
                30});
}

}  // namespace bs::app
