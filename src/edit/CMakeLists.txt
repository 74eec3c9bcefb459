# The editor: input routing, tools (edit/tools/, one file pair a tool), commands and undo.
add_library(bs_edit
  editor.cpp
  editor_distributions.cpp
  shape_placement.cpp
  tools/brush_tool.cpp
)
target_link_libraries(bs_edit PUBLIC bs_model bs_derive bs_io bs_input bs_core)
