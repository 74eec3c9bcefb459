add_executable(test_bench bench_test.cpp)
target_link_libraries(test_bench PRIVATE bs_bench bs_test_util GTest::gtest_main)
gtest_discover_tests(test_bench DISCOVERY_TIMEOUT 60)
