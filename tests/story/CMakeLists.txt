# The story: timeline and modes, the story player.
add_executable(test_story timeline_test.cpp story_player_test.cpp story_digest_test.cpp)
target_link_libraries(test_story PRIVATE bs_story bs_test_util GTest::gtest_main)
gtest_discover_tests(test_story DISCOVERY_TIMEOUT 60)
