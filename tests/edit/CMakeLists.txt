# The editor: tools and the tool table, the action vocabulary, undo, camera actions; the
# region brush and region placement.
add_executable(test_edit
  editor_test.cpp
  editor_distributions_test.cpp
  action_vocabulary_test.cpp
  tool_table_test.cpp
  navigation_test.cpp
  trace_navigation_test.cpp
  story_test.cpp
  region_brush_test.cpp
  shape_placement_test.cpp
  shape_flow_skeleton_test.cpp
)
target_link_libraries(test_edit PRIVATE bs_edit bs_test_util GTest::gtest_main)
target_compile_definitions(test_edit PRIVATE BIOSKETCH_DOCS="${CMAKE_SOURCE_DIR}/docs"
  BIOSKETCH_REPLAY_TRACES="${CMAKE_SOURCE_DIR}/tests/replay/traces")
gtest_discover_tests(test_edit DISCOVERY_TIMEOUT 60)
