#include "app/bench_render.hpp"

#include <GLES3/gl3.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "app/frame.hpp"
#include "derive/fill_service.hpp"
#include "core/paths.hpp"
#include "edit/action_vocabulary.hpp"
#include "io/trace_file.hpp"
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

// A mesh-item id no document shape uses (document ids count up from 1).
constexpr std::uint32_t kMovingCellId = 0xFFFFFFF0u;

// One frame of the case study in which one clone of the filling moves, as an animation
// would move it: taken out of its source shape's instances and drawn as its own item,
// shifted a little more each frame. moving = true: a moving item, drawn over the cached
// still scene; false: a still item whose model matrix changes, so the whole 3D scene is
// re-baked every frame (what every frame cost before items could say they move).
std::function<void()> moving_cell_frame(std::shared_ptr<HeadlessCanvas> c, bool moving) {
  return [c, moving, frame_no = 0]() mutable {
    SessionFrame f;
    build_frame(*c->session, c->size, f);
    for (std::size_t i = 0; i < f.meshes.size(); ++i) {
      if (f.meshes[i].instances.empty()) continue;
      draw::MeshItem cell = f.meshes[i];
      f.meshes[i].instances = cell.instances.first(cell.instances.size() - 1);
      const float dx = 0.5f * std::sin(0.2f * float(frame_no++));
      cell.id = kMovingCellId;
      cell.model = glm::translate(glm::mat4(1.0f), glm::vec3(dx, 0.0f, 0.0f)) * cell.instances.back();
      cell.instances = {};
      cell.moving = moving;
      f.meshes.push_back(cell);
      break;
    }
    f.frame.meshes = f.meshes;
    c->renderer.draw(f.frame);
    glFinish();
  };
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
  registry.add({"case study frame 1280x800 (a moving cell)",
                "one headless frame of the case study, the camera still, one clone of the filling moving "
                "every frame as a moving item: the cached still scene copied, the cell and the ink drawn over it; "
                "draw + glFinish on llvmpipe",
                [] {
                  auto c = make_canvas({1280, 800}, content_path("traces/case_study.json"));
                  return moving_cell_frame(c, true);
                },
                30});
  registry.add({"case study frame 1280x800 (a moving cell, re-baked)",
                "the same frame with the moving clone drawn as a still item, so that its model matrix changing "
                "re-bakes the whole 3D scene every frame (the cost without moving items); draw + glFinish on "
                "llvmpipe",
                [] {
                  auto c = make_canvas({1280, 800}, content_path("traces/case_study.json"));
                  return moving_cell_frame(c, false);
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
