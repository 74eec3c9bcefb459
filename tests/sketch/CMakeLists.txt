add_executable(test_sketch
  brush_region_test.cpp
  distance_transform_test.cpp
  medial_axis_test.cpp
  region_raster_test.cpp
  region_to_skeleton_test.cpp
  skeleton_graph_test.cpp
)
target_link_libraries(test_sketch PRIVATE bs_sketch bs_test_util GTest::gtest_main)
gtest_discover_tests(test_sketch DISCOVERY_TIMEOUT 60)

# Ink strokes: path processing and ribbon tessellation.
add_executable(test_stroke stroke_path_test.cpp stroke_ribbon_test.cpp)
target_link_libraries(test_stroke PRIVATE bs_sketch bs_test_util GTest::gtest_main)
gtest_discover_tests(test_stroke DISCOVERY_TIMEOUT 60)
