# The animation core (paper 5): the simulation step and the behaviours - trajectories
# drawn with the arrow tool, random motion, flow in containers with collisions.
# Deterministic, GL-free, no wall clock.
add_library(bs_anim
  trajectory.cpp
  random_walk.cpp
  simulation.cpp
  flow_skeleton.cpp
  branch_graph.cpp
  rotation_minimising_frames.cpp
  vessel_coordinates.cpp
  flow_field.cpp
  toroidal_wrap.cpp
  sphere_neighbours.cpp
  contact_solver.cpp
  flow_system.cpp
  flow_placement.cpp
)
target_link_libraries(bs_anim PUBLIC bs_model bs_implicit bs_core)
