# The document's plain data: shape categories, element collections and revisions.
add_executable(test_model shape_category_test.cpp document_test.cpp)
target_link_libraries(test_model PRIVATE bs_model bs_test_util GTest::gtest_main)
gtest_discover_tests(test_model DISCOVERY_TIMEOUT 60)
