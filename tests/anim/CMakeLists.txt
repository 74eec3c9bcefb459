# The animation core: trajectories, random motion, one element's simulation; the flow in
# containers (skeleton graph and frames, flow field, wrap, collisions, the system step).
add_executable(test_anim motion_test.cpp flow_skeleton_test.cpp flow_field_test.cpp flow_system_test.cpp)
target_link_libraries(test_anim PRIVATE bs_anim bs_test_util GTest::gtest_main)
gtest_discover_tests(test_anim DISCOVERY_TIMEOUT 60)
