add_executable(test_app cli_test.cpp)
target_link_libraries(test_app PRIVATE bs_app bs_test_util GTest::gtest_main)
gtest_discover_tests(test_app DISCOVERY_TIMEOUT 60)
