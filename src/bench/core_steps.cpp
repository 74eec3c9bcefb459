// The GL-free benchmark steps. Each step prepares its bundled input outside the timed body.
#include "bench/bench.hpp"

namespace bs::bench {

void register_core_steps(Registry& registry) {
  (void)registry;  // steps are added as the modules that own them land
}

}  // namespace bs::bench
