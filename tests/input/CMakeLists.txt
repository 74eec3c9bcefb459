add_executable(test_input
  actions_test.cpp
  trace_test.cpp
  trace_player_test.cpp
  trace_recorder_test.cpp
  palm_filter_test.cpp
  gestures_test.cpp
  libinput_translate_test.cpp
)
target_link_libraries(test_input PRIVATE bs_input bs_test_util GTest::gtest_main)
target_compile_definitions(test_input PRIVATE BIOSKETCH_DOCS="${CMAKE_SOURCE_DIR}/docs")
gtest_discover_tests(test_input DISCOVERY_TIMEOUT 60)
