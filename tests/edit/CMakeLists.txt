# The editor: tools, undo, camera actions; the brush tool and region placement.
add_executable(test_edit
  editor_test.cpp
  editor_distributions_test.cpp
  brush_tool_test.cpp
  shape_placement_test.cpp
)
target_link_libraries(test_edit PRIVATE bs_edit bs_test_util GTest::gtest_main)
gtest_discover_tests(test_edit DISCOVERY_TIMEOUT 60)
