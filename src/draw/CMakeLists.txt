# What a frame draws, as plain GL-free data: the renderer's input.
add_library(bs_draw INTERFACE)
target_link_libraries(bs_draw INTERFACE bs_core)
