add_executable(test_synth
  exemplar_extent_test.cpp
  support_analysis_test.cpp
  vector_texture_synthesis_test.cpp
  depth_lift_test.cpp
  container_distribution_test.cpp
  fibre_field_structure_test.cpp
)
target_link_libraries(test_synth PRIVATE bs_synth bs_test_util GTest::gtest_main)
gtest_discover_tests(test_synth DISCOVERY_TIMEOUT 60)

