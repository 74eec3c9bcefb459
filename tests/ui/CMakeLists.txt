add_executable(test_ui ui_test.cpp text_test.cpp)
target_link_libraries(test_ui PRIVATE bs_ui bs_test_util GTest::gtest_main)
target_compile_definitions(test_ui PRIVATE BIOSKETCH_SOURCE_ROOT="${BIOSKETCH_SOURCE_DIR}")
gtest_discover_tests(test_ui DISCOVERY_TIMEOUT 60)
