#include "app/bench_render.hpp"

#include <GLES3/gl3.h>

#include <memory>
#include <stdexcept>
#include <string>

#include "app/frame.hpp"
#include "derive/fill_service.hpp"
#include "core/paths.hpp"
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
  auto trace = load_trace(trace_path);
  if (!trace) throw std::runtime_error(trace.error().message());
  c->session->start_replay(std::move(*trace));
  while (!c->session->replay_finished()) c->session->step();
  return c;
}

// The triangles of the scene's shape meshes, and with each fill clone's copy of its
// source's mesh (what the frame draws when still; moving frames draw big meshes from
// their motion level of detail).
std::string scene_triangles(const Session& session) {
  const Editor& editor = session.editor();
  std::size_t shapes = 0, with_clones = 0;
  for (const Shape& s : editor.document().shapes)
    if (const TriMesh* m = editor.shape_mesh(s.id)) shapes += m->triangle_count();
  with_clones = shapes;
  for (const auto& fill : editor.fill_geometry())
    for (const CloneInstance& c : fill.clones)
      if (const TriMesh* m = editor.shape_mesh(c.source)) with_clones += m->triangle_count();
  return std::to_string(shapes) + " shape triangles, " + std::to_string(with_clones) + " with the clones";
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
  auto triangles = std::make_shared<std::string>();
  registry.add({"case study frame 1280x800 (orbiting)",
                "one headless frame of the case study (branching vessel, 6 cells, transparency) while the "
                "camera orbits, so the cached 3D sheet is redrawn every frame; draw + glFinish on llvmpipe",
                [triangles] {
                  auto c = make_canvas({1280, 800}, content_path("traces/case_study.json"));
                  *triangles = scene_triangles(*c->session);
                  return std::function<void()>([c] {
                    c->session->editor().apply(ActionEvent{"camera.orbit", "0.002 0", 0});
                    draw_session(c->renderer, *c->session, c->size);
                    glFinish();
                  });
                },
                30, [triangles] { return *triangles; }});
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
