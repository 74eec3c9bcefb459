# End-to-end: the app binary replays traces headless (EGL surfaceless, GLES 3.0) and the
# screenshots are checked against goldens, against each other, and against the pen path.
add_executable(test_replay replay_test.cpp ${CMAKE_SOURCE_DIR}/tests/util/image_compare.cpp)
target_link_libraries(test_replay PRIVATE bs_render bs_input bs_core bs_test_util GTest::gtest_main)
target_compile_definitions(test_replay PRIVATE
  BIOSKETCH_APP="$<TARGET_FILE:biosketch>"
  BIOSKETCH_REPLAY_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  BIOSKETCH_REPLAY_OUT="${CMAKE_CURRENT_BINARY_DIR}/out")
add_dependencies(test_replay biosketch)
gtest_discover_tests(test_replay DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "MESA_GLES_VERSION_OVERRIDE=3.0;MESA_SHADER_CACHE_DISABLE=true")
