add_executable(test_core rng_test.cpp job_pool_test.cpp parallel_for_test.cpp job_slots_test.cpp)
target_link_libraries(test_core PRIVATE bs_core bs_test_util GTest::gtest_main)
gtest_discover_tests(test_core DISCOVERY_TIMEOUT 60)
