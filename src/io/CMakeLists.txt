# The only code that reads or writes files: the scene file, glTF export and import, the
# asset library. tinygltf and nlohmann_json stay private (no header of ours exposes them).
add_library(bs_io
  scene_file.cpp
  gltf_export.cpp
  gltf_import.cpp
  scene_export.cpp
  asset_library.cpp
)
# derive: the export writes derived geometry (meshes, fibres, clones).
target_link_libraries(bs_io PUBLIC bs_model bs_derive bs_input bs_mesh bs_core
  PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)
