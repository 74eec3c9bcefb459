#pragma once
#include "bench/bench.hpp"

namespace bs::app {

// Benchmark steps that need GL (headless, EGL surfaceless): frame times of the canvas.
void register_render_steps(bench::Registry& registry);

}  // namespace bs::app
