# The document as plain data: shapes and categories, fibre fields, container fillings, ink,
# the camera. No threads, no files, no JSON: everything above reads and edits these values.
add_library(bs_model
  document.cpp
  story.cpp
  shape.cpp
  camera.cpp
  fibre_field.cpp
)
# sketch for painted regions and strokes, synth for exemplar strokes, mesh for Ray.
target_link_libraries(bs_model PUBLIC bs_core bs_sketch bs_synth bs_mesh)
