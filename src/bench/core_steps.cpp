// The GL-free benchmark steps. Each step prepares its bundled input outside the timed body.
#include "bench/bench.hpp"

#include <stdexcept>

#include "core/paths.hpp"
#include "core/sim_clock.hpp"
#include "input/palm_filter.hpp"
#include "input/trace.hpp"
#include "input/trace_player.hpp"
#include "scene/editor.hpp"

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
    editor.step(kSimStep);
    clock.advance();
  }
}

Trace load_bundled(const char* rel) {
  auto t = load_trace(content_path(rel));
  if (!t) throw std::runtime_error(t.error().message());
  return std::move(*t);
}

}  // namespace

void register_core_steps(Registry& registry) {
  registry.add({"trace load (demo)", "parse and validate content/traces/demo.json",
                [] {
                  return std::function<void()>([] { (void)load_bundled("traces/demo.json"); });
                }});
  registry.add({"trace replay (demo, core)",
                "replay the demo trace's events through palm rejection and the editor, no drawing",
                [] {
                  auto trace = std::make_shared<Trace>(load_bundled("traces/demo.json"));
                  return std::function<void()>([trace] { replay_in_core(*trace); });
                }});
}

}  // namespace bs::bench
