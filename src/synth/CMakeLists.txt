add_library(bs_synth
  exemplar_extent.cpp
  support_analysis.cpp
  vector_texture_synthesis.cpp
  depth_lift.cpp
  container_skeleton.cpp
  container_distribution.cpp
)
target_link_libraries(bs_synth PUBLIC bs_core)
