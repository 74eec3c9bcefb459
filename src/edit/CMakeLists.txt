# The editor: input routing, the tool table and its tools (edit/tools/, one file pair a
# tool), the action vocabulary, commands and undo.
add_library(bs_edit
  editor.cpp
  tool_table.cpp
  action_vocabulary.cpp
  region_brush.cpp
  camera_drag.cpp
  shape_placement.cpp
  story_scene.cpp
  shape_flow_skeleton.cpp
  element_pick.cpp
  arrow_drawing.cpp
  tools/ink_tool.cpp
  tools/brush_tool.cpp
  tools/eraser_tool.cpp
  tools/texture_tool.cpp
  tools/fill_tool.cpp
  tools/navigate_tool.cpp
  tools/arrow_tool.cpp
)
target_link_libraries(bs_edit PUBLIC bs_model bs_derive bs_story bs_anim bs_io bs_input bs_core)
