// The GL-free benchmark steps. Each step prepares its bundled input outside the timed body.
#include "bench/bench.hpp"

#include <stdexcept>

#include "core/paths.hpp"
#include "core/sim_clock.hpp"
#include "input/palm_filter.hpp"
#include "input/trace.hpp"
#include "input/trace_player.hpp"
#include "scene/editor.hpp"
#include "scene/geometry_service.hpp"

namespace bs::bench {

namespace {

// The core half of a replay: the trace on the simulation clock through palm rejection
// into the editor, as the app does minus the UI and drawing.
void replay_in_core(const Trace& trace) {
  TracePlayer player(trace);
  PalmFilter palm;
  Editor editor;
  SimClock clock;
  while (!player.finished()) {
    for (const auto& e : player.due(clock.now())) {
      if (auto* p = std::get_if<PointerEvent>(&e)) {
        for (const auto& q : palm.process(*p)) editor.apply(q);
      } else {
        editor.apply(std::get<ActionEvent>(e));
      }
    }
    editor.step(clock.now(), kSimStep);
    clock.advance();
  }
}

Trace load_bundled(const char* rel) {
  auto t = load_trace(content_path(rel));
  if (!t) throw std::runtime_error(t.error().message());
  return std::move(*t);
}

// The shapes of the bundled case study, as the person painted them (regions placed in
// 3D, before any skeleton or mesh exists).
std::vector<Shape> case_study_shapes() {
  Editor editor;
  TracePlayer player(load_bundled("traces/case_study.json"));
  SimClock clock;
  while (!player.finished() || clock.now() < player.end_time() + 1.0) {
    for (const auto& e : player.due(clock.now())) {
      if (auto* p = std::get_if<PointerEvent>(&e))
        editor.apply(*p);
      else
        editor.apply(std::get<ActionEvent>(e));
    }
    editor.step(clock.now(), kSimStep);
    clock.advance();
  }
  return editor.document().shapes;
}

Shape first_of(const std::vector<Shape>& shapes, ShapeCategory c) {
  for (const auto& s : shapes)
    if (s.category == c) return s;
  throw std::runtime_error(std::string("the case study has no ") + category_info(c).name);
}

// Region -> skeleton -> SCALIS field -> mesh for one shape, through a fresh geometry
// service (so nothing is reused from an earlier run), as the app does after a commit.
void create_shape(const Shape& shape) {
  GeometryServiceSettings settings;
  settings.polygonizer_threads = 2;
  GeometryService service(settings);
  service.sync({shape});
  service.wait_idle();
  service.collect();
  if (!service.mesh(shape.id) || service.mesh(shape.id)->empty()) throw std::runtime_error("no mesh");
}

}  // namespace

void register_core_steps(Registry& registry) {
  registry.add({"trace load (demo)", "parse and validate content/traces/demo.json",
                [] {
                  return std::function<void()>([] { (void)load_bundled("traces/demo.json"); });
                }});
  registry.add({"vessel creation",
                "the case study's branching vessel (3 passes + a branch + a stub painted from a side view): "
                "skeletons, SCALIS field, mesh",
                [] {
                  auto vessel = std::make_shared<Shape>(first_of(case_study_shapes(), ShapeCategory::vessel));
                  return std::function<void()>([vessel] { create_shape(*vessel); });
                }});
  registry.add({"cell creation (per cell)", "one red blood cell of the case study: skeleton, field, mesh",
                [] {
                  auto cell = std::make_shared<Shape>(first_of(case_study_shapes(), ShapeCategory::red_cell));
                  return std::function<void()>([cell] { create_shape(*cell); });
                },
                21});
  registry.add({"trace replay (demo, core)",
                "replay the demo trace's events through palm rejection and the editor, no drawing",
                [] {
                  auto trace = std::make_shared<Trace>(load_bundled("traces/demo.json"));
                  return std::function<void()>([trace] { replay_in_core(*trace); });
                }});
}

}  // namespace bs::bench
