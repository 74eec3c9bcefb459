# The animation core (paper 5): the simulation step and the behaviours - trajectories
# drawn with the arrow tool, random motion. Deterministic, GL-free, no wall clock.
add_library(bs_anim
  trajectory.cpp
  random_walk.cpp
  simulation.cpp
)
target_link_libraries(bs_anim PUBLIC bs_model bs_implicit bs_core)
