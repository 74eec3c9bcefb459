# The GLES 3.0 renderer: the only module that calls GL (with platform for contexts).
# The GLSL files of shaders/ are built into the library (no data dir needed); editing
# a shader regenerates the embedded source and rebuilds.
set(BS_SHADER_FILES
  include/noise.glsl
  include/pixel_space.glsl
  fullscreen.vert
  paper.frag
  blit.frag
  ink.vert
  ink.frag
  ui_rect.vert
  ui_rect.frag
  shape.vert
  shape.frag
  shape_depth.vert
  depth_only.frag
  region_stamp.vert
  region_stamp.frag
  region_composite.vert
  region_composite.frag
  fibre.vert
  fibre.frag
  point.vert
  point.frag
  text.vert
  text.frag
)
bs_embed_files(BS_SHADERS_EMBEDDED bs::embedded_shader render/shader_source.hpp
  ${BIOSKETCH_SOURCE_DIR}/shaders ${BS_SHADER_FILES})

add_library(bs_render
  shader_source.cpp
  gl_program.cpp
  ink_batch.cpp
  renderer.cpp
  shape_pass.cpp
  fibre_pass.cpp
  point_pass.cpp
  region_preview.cpp
  text_pass.cpp
  offscreen_target.cpp
  png_io.cpp
  ${BS_SHADERS_EMBEDDED}
)
# The renderer reads plain data only: the frame's draw lists (bs_draw) and the types they
# hold: Camera (bs_model), TriMesh (bs_mesh), Stroke3D (bs_synth), strokes (bs_sketch).
# Never the editor or the services.
target_link_libraries(bs_render
  PUBLIC bs_draw bs_model bs_mesh bs_synth bs_sketch bs_core PkgConfig::GLES
  PRIVATE PkgConfig::STB meshoptimizer::meshoptimizer)
