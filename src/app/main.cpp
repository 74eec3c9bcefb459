// biosketch: the kiosk app, its headless replay and its benchmarks.
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "app/bench_render.hpp"
#include "app/cli.hpp"
#include "app/headless.hpp"
#include "app/live.hpp"
#include "bench/bench.hpp"
#include "biosketch_version.hpp"
#include "core/log.hpp"

int main(int argc, char** argv) {
  using namespace bs;
  const std::vector<std::string> args(argv + 1, argv + argc);
  auto options = app::parse_cli(args);
  if (!options) {
    std::fprintf(stderr, "biosketch: %s\n", options.error().c_str());
    return 2;
  }
  const auto& o = *options;
  if (o.help) {
    std::cout << app::usage_text();
    return 0;
  }
  if (o.version) {
    std::cout << "biosketch " << BIOSKETCH_VERSION << "\n";
    return 0;
  }
  if (o.verbose) log::set_level(log::Level::debug);
  if (o.bench) {
    bench::Registry registry;
    bench::register_core_steps(registry);
    app::register_render_steps(registry);
    return bench::main(registry, o.bench_args, std::cout, std::cerr);
  }
  try {
    return o.headless ? app::run_headless(o) : app::run_live(o);
  } catch (const std::exception& e) {
    // Last line of defence: say what happened; systemd restarts the kiosk.
    log::error(std::string("unexpected failure: ") + e.what());
    return 1;
  }
}
