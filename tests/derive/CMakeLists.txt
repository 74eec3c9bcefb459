# Shapes: region -> field -> mesh end to end, the geometry service.
add_executable(test_shapes
  shape_modelling_test.cpp
  shape_fidelity_test.cpp
  shape_timing_test.cpp
  geometry_service_test.cpp
  shape_lattice_test.cpp
)
target_link_libraries(test_shapes PRIVATE bs_derive bs_edit bs_test_util GTest::gtest_main)
gtest_discover_tests(test_shapes DISCOVERY_TIMEOUT 60)

# Container fillings: a painted vessel filled with clones of painted cells.
add_executable(test_fill fill_service_test.cpp fill_branches_test.cpp)
target_link_libraries(test_fill PRIVATE bs_derive bs_edit bs_test_util GTest::gtest_main)
gtest_discover_tests(test_fill DISCOVERY_TIMEOUT 60)
