add_executable(test_platform sdl_input_test.cpp)
target_link_libraries(test_platform PRIVATE bs_platform SDL2::SDL2 bs_test_util GTest::gtest_main)
gtest_discover_tests(test_platform DISCOVERY_TIMEOUT 60)

# The live path (an SDL window with a GLES 3.0 context, vsync, the real event loop) under
# a virtual X server: replay a trace in a window and compare with the headless frame.
# Skipped (exit 77), never passed, where xvfb-run is missing.
add_test(NAME live_window_under_xvfb
  COMMAND /bin/sh -c "command -v xvfb-run >/dev/null 2>&1 || { echo 'xvfb-run not found: skipped'; exit 77; }; exec xvfb-run -a -s '-screen 0 1280x800x24' \"$0\" --window 960x600 --replay \"$1\" --screenshot \"$2\""
          $<TARGET_FILE:biosketch> ${CMAKE_SOURCE_DIR}/tests/replay/traces/eraser.json
          ${CMAKE_CURRENT_BINARY_DIR}/live_eraser.png)
set_tests_properties(live_window_under_xvfb PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120
  ENVIRONMENT "MESA_GLES_VERSION_OVERRIDE=3.0;MESA_SHADER_CACHE_DISABLE=true")
