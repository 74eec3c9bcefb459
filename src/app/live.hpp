#pragma once
#include "app/cli.hpp"

namespace bs::app {

// The kiosk: a fullscreen (or --window) SDL window, live input, optional replay and
// recording. Returns the process exit status.
int run_live(const Options& options);

}  // namespace bs::app
