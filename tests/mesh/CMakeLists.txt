add_executable(test_mesh polygonizer_test.cpp mesh_utils_test.cpp ray_cast_test.cpp)
target_link_libraries(test_mesh PRIVATE bs_mesh bs_test_util GTest::gtest_main)
gtest_discover_tests(test_mesh DISCOVERY_TIMEOUT 60)

