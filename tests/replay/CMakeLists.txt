# End-to-end: the app binary replays traces headless (EGL surfaceless, GLES 3.0) and the
# screenshots are checked against goldens, against each other, and against the pen path.
add_executable(test_replay replay_test.cpp modelling_test.cpp distribution_test.cpp ${CMAKE_SOURCE_DIR}/tests/util/image_compare.cpp)
target_link_libraries(test_replay PRIVATE bs_render bs_edit bs_input bs_core bs_test_util GTest::gtest_main
                      TinyGLTF::TinyGLTF)
target_compile_definitions(test_replay PRIVATE
  BIOSKETCH_APP="$<TARGET_FILE:biosketch>"
  BIOSKETCH_REPLAY_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  BIOSKETCH_REPLAY_OUT="${CMAKE_CURRENT_BINARY_DIR}/out")
add_dependencies(test_replay biosketch)
gtest_discover_tests(test_replay DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "MESA_GLES_VERSION_OVERRIDE=3.0;MESA_SHADER_CACHE_DISABLE=true")

# The case study's export passes the Khronos glTF validator (skipped, never passed, where
# node or the npm package is missing: see tests/io/package.json).
add_test(NAME gltf_validator_case_study
  COMMAND /bin/sh -c "\"$0\" --headless --replay \"$1\" --export-gltf \"$2\" || exit 1; command -v node >/dev/null 2>&1 || { echo 'node not found: skipped'; exit 77; }; exec node \"$3\" \"$2\""
          $<TARGET_FILE:biosketch> ${CMAKE_SOURCE_DIR}/content/traces/case_study.json
          ${CMAKE_CURRENT_BINARY_DIR}/out/case_study.glb ${CMAKE_SOURCE_DIR}/tests/io/run_gltf_validator.js)
set_tests_properties(gltf_validator_case_study PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120
  ENVIRONMENT "MESA_GLES_VERSION_OVERRIDE=3.0;MESA_SHADER_CACHE_DISABLE=true")
