# What a frame draws, as plain GL-free data: the renderer's input (draw/frame.hpp and the
# kinds it lists, one header each). Header-only.
add_library(bs_draw INTERFACE)
target_link_libraries(bs_draw INTERFACE bs_model bs_mesh bs_synth bs_sketch bs_core)
