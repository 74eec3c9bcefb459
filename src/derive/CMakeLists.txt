# Services that rebuild derived data from the document, off the UI thread where it is
# long: shape fields and meshes, fibre fields' synthesis and lift, container fillings.
add_library(bs_derive
  shape_geometry.cpp
  part_skeleton.cpp
  hole_field.cpp
  geometry_service.cpp
  fibre_service.cpp
  container_cross_section.cpp
  fill_service.cpp
)
target_link_libraries(bs_derive PUBLIC bs_model bs_implicit bs_mesh bs_synth bs_sketch bs_core)
