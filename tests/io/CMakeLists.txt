# glTF export/import tests.
add_executable(test_gltf
  gltf_export_test.cpp
  gltf_import_test.cpp
  gltf_hostile_test.cpp
)
target_link_libraries(test_gltf PRIVATE bs_io bs_mesh bs_test_util GTest::gtest_main)
gtest_discover_tests(test_gltf DISCOVERY_TIMEOUT 60)

# The Khronos glTF validator on a sample export. It needs node and the npm package pinned in
# package.json here (`npm ci` in tests/io installs it into tests/io/node_modules);
# without either the test is skipped (exit 77), never passed.
add_executable(gltf_export_sample gltf_export_sample.cpp)
target_link_libraries(gltf_export_sample PRIVATE bs_io bs_test_util)
add_test(NAME gltf_validator_sample
  COMMAND /bin/sh -c "\"$0\" \"$1\" || exit 1; command -v node >/dev/null 2>&1 || { echo 'node not found: skipped'; exit 77; }; exec node \"$2\" \"$1\""
          $<TARGET_FILE:gltf_export_sample> ${CMAKE_CURRENT_BINARY_DIR}/gltf_sample.glb
          ${CMAKE_CURRENT_SOURCE_DIR}/run_gltf_validator.js)
set_tests_properties(gltf_validator_sample PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)

# The story as glTF animation (io/story_animation.hpp): the hand-made stories and the
# editor's, end to end.
add_executable(test_gltf_story gltf_story_test.cpp)
target_link_libraries(test_gltf_story PRIVATE bs_io bs_edit bs_test_util GTest::gtest_main)
gtest_discover_tests(test_gltf_story DISCOVERY_TIMEOUT 60)

# The validator on exported stories: the hand-made one (turned, scaled, hidden) and the
# editor's (an arrow, random motion, a filling's wandering clones).
add_executable(gltf_story_sample gltf_story_sample.cpp)
target_link_libraries(gltf_story_sample PRIVATE bs_io bs_edit bs_test_util)
add_test(NAME gltf_validator_story
  COMMAND /bin/sh -c "\"$0\" \"$1\" || exit 1; command -v node >/dev/null 2>&1 || { echo 'node not found: skipped'; exit 77; }; node \"$2\" \"$1/story_hand.glb\" || exit $?; exec node \"$2\" \"$1/story_editor.glb\""
          $<TARGET_FILE:gltf_story_sample> ${CMAKE_CURRENT_BINARY_DIR}/story_sample
          ${CMAKE_CURRENT_SOURCE_DIR}/run_gltf_validator.js)
set_tests_properties(gltf_validator_story PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)

# Trace files: load/save and the recorder's saving (io/trace_file.hpp).
add_executable(test_trace_file trace_file_test.cpp)
target_link_libraries(test_trace_file PRIVATE bs_io bs_edit bs_test_util GTest::gtest_main)
gtest_discover_tests(test_trace_file DISCOVERY_TIMEOUT 60)

# The scene file: save/load of the document as JSON (io/scene_file.hpp).
add_executable(test_scene_file scene_file_test.cpp)
target_link_libraries(test_scene_file PRIVATE bs_io bs_test_util GTest::gtest_main)
target_compile_definitions(test_scene_file PRIVATE BIOSKETCH_DOCS="${CMAKE_SOURCE_DIR}/docs")
gtest_discover_tests(test_scene_file DISCOVERY_TIMEOUT 60)
