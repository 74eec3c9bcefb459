# The only code that reads or writes files: the scene file, trace files (the format's text
# is input's), glTF export (with the story as animation) and import, the asset library. Every write goes through
# core/atomic_file.hpp, every JSON format through core/json_reader.hpp. tinygltf stays
# private (no header of ours exposes it).
add_library(bs_io
  scene_file.cpp
  scene_stream.cpp
  scene_values.cpp
  scene_sketch_items.cpp
  scene_story_items.cpp
  trace_file.cpp
  gltf_export.cpp
  gltf_import.cpp
  scene_export.cpp
  story_animation.cpp
  asset_library.cpp
)
# derive: the export writes derived geometry (meshes, fibres, clones); story: it samples
# the story through the story player.
target_link_libraries(bs_io PUBLIC bs_model bs_derive bs_story bs_anim bs_input bs_mesh bs_core
  PRIVATE TinyGLTF::TinyGLTF)
