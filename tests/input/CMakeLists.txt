add_executable(test_input
  trace_test.cpp
  trace_player_test.cpp
  trace_recorder_test.cpp
  palm_filter_test.cpp
  gestures_test.cpp
  libinput_translate_test.cpp
)
# bs_edit: traces are checked against the application's action vocabulary.
target_link_libraries(test_input PRIVATE bs_input bs_edit bs_test_util GTest::gtest_main)
target_compile_definitions(test_input PRIVATE BIOSKETCH_DOCS="${CMAKE_SOURCE_DIR}/docs")
gtest_discover_tests(test_input DISCOVERY_TIMEOUT 60)
