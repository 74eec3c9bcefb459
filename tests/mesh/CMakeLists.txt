add_executable(test_mesh polygonizer_test.cpp mesh_utils_test.cpp ray_cast_test.cpp)
target_link_libraries(test_mesh PRIVATE bs_mesh bs_test_util GTest::gtest_main)
gtest_discover_tests(test_mesh DISCOVERY_TIMEOUT 60)

# Not a test: prints polygonizer timings (vessel, cell) for the report; never asserted.
add_executable(polygonize_timing polygonize_timing.cpp)
target_link_libraries(polygonize_timing PRIVATE bs_mesh)
