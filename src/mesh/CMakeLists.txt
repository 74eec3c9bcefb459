add_library(bs_mesh
  polygonizer.cpp
  block_mesher.cpp
  cube_topology.cpp
  mesh_measure.cpp
  mesh_topology.cpp
  ray_cast.cpp
)
target_link_libraries(bs_mesh PUBLIC bs_implicit bs_core)
