// biosketch-core-bench: the GL-free benchmark steps, for machines (and the core-only
// build) without SDL or GL. Same options as `biosketch bench`.
#include "bench/bench.hpp"

#include <iostream>

int main(int argc, char** argv) {
  bs::bench::Registry registry;
  bs::bench::register_core_steps(registry);
  std::vector<std::string> args(argv + 1, argv + argc);
  if (!args.empty() && args[0] == "bench") args.erase(args.begin());
  return bs::bench::main(registry, args, std::cout, std::cerr);
}
