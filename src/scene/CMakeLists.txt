add_library(bs_scene
  editor.cpp
  editor_distributions.cpp
  gltf_export.cpp
  gltf_import.cpp
  camera.cpp
  shape.cpp
  fibre_field.cpp
  fibre_service.cpp
  brush_tool.cpp
  shape_placement.cpp
  shape_geometry.cpp
  geometry_service.cpp
  fill_service.cpp
  scene_export.cpp
  asset_library.cpp
  document_io.cpp
)
# Shapes: brush regions -> skeletons -> SCALIS fields -> meshes.
target_link_libraries(bs_scene PUBLIC bs_sketch bs_implicit bs_mesh)
target_link_libraries(bs_scene PUBLIC bs_core bs_input bs_sketch bs_synth)
# glTF export/import: TriMesh comes from bs_mesh; tinygltf and nlohmann_json stay private
# (no header of ours exposes them).
target_link_libraries(bs_scene PUBLIC bs_mesh)
target_link_libraries(bs_scene PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)
