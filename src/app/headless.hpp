#pragma once
#include "app/cli.hpp"

namespace bs::app {

// Replays a trace with no window and no display (EGL surfaceless), writing frames and a
// screenshot. Returns the process exit status.
int run_headless(const Options& options);

}  // namespace bs::app
