add_executable(test_core rng_test.cpp job_pool_test.cpp parallel_for_test.cpp job_slots_test.cpp json_reader_test.cpp
  atomic_file_test.cpp)
target_link_libraries(test_core PRIVATE bs_core bs_test_util GTest::gtest_main)
# The writer test scans the sources for file writes outside core/atomic_file.cpp.
target_compile_definitions(test_core PRIVATE BIOSKETCH_SOURCE_ROOT="${BIOSKETCH_SOURCE_DIR}")
gtest_discover_tests(test_core DISCOVERY_TIMEOUT 60)
