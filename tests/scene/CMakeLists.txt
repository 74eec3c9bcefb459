# glTF export/import tests.
add_executable(test_gltf
  gltf_export_test.cpp
  gltf_import_test.cpp
  gltf_hostile_test.cpp
)
target_link_libraries(test_gltf PRIVATE bs_scene bs_mesh bs_test_util nlohmann_json::nlohmann_json
                      GTest::gtest_main)
gtest_discover_tests(test_gltf DISCOVERY_TIMEOUT 60)

# The Khronos glTF validator on a sample export. It needs node and the npm package pinned in
# package.json here (`npm ci` in tests/scene installs it into tests/scene/node_modules);
# without either the test is skipped (exit 77), never passed.
add_executable(gltf_export_sample gltf_export_sample.cpp)
target_link_libraries(gltf_export_sample PRIVATE bs_scene bs_test_util)
add_test(NAME gltf_validator_sample
  COMMAND /bin/sh -c "\"$0\" \"$1\" || exit 1; command -v node >/dev/null 2>&1 || { echo 'node not found: skipped'; exit 77; }; exec node \"$2\" \"$1\""
          $<TARGET_FILE:gltf_export_sample> ${CMAKE_CURRENT_BINARY_DIR}/gltf_sample.glb
          ${CMAKE_CURRENT_SOURCE_DIR}/run_gltf_validator.js)
set_tests_properties(gltf_validator_sample PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)

# The editor: tool state machine, undo, camera actions.
add_executable(test_scene editor_test.cpp editor_distributions_test.cpp)
target_link_libraries(test_scene PRIVATE bs_scene bs_test_util GTest::gtest_main)
gtest_discover_tests(test_scene DISCOVERY_TIMEOUT 60)

# Shapes: categories, brush tool, placement, region -> field -> mesh end to end, geometry
# service.
add_executable(test_shapes
  shape_category_test.cpp
  brush_tool_test.cpp
  shape_placement_test.cpp
  shape_modelling_test.cpp
  shape_timing_test.cpp
  geometry_service_test.cpp
)
target_link_libraries(test_shapes PRIVATE bs_scene bs_test_util GTest::gtest_main)
gtest_discover_tests(test_shapes DISCOVERY_TIMEOUT 60)

# Container fillings: a painted vessel filled with clones of painted cells.
add_executable(test_fill fill_service_test.cpp)
target_link_libraries(test_fill PRIVATE bs_scene bs_test_util GTest::gtest_main)
gtest_discover_tests(test_fill DISCOVERY_TIMEOUT 60)

# The scene file: save/load of the document as JSON (scene/document_io.hpp).
add_executable(test_document_io document_io_test.cpp)
target_link_libraries(test_document_io PRIVATE bs_scene bs_test_util nlohmann_json::nlohmann_json
                      GTest::gtest_main)
gtest_discover_tests(test_document_io DISCOVERY_TIMEOUT 60)
