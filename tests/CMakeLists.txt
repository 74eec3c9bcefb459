find_package(GTest REQUIRED)
include(GoogleTest)

# Shared helpers for geometric truths (watertight, manifold, components, ...) and for
# locating test data.
add_library(bs_test_util INTERFACE)
target_include_directories(bs_test_util INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(bs_test_util INTERFACE
  BIOSKETCH_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  BIOSKETCH_CONTENT="${CMAKE_SOURCE_DIR}/content")

# Core tests: built by every configuration, the core-only one included.
foreach(module core input sketch implicit mesh synth model derive anim story io edit bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()

# Tests that need GL, SDL or the app binary.
if(NOT BIOSKETCH_CORE_ONLY)
  foreach(module ui render platform app replay)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
      add_subdirectory(${module})
    endif()
  endforeach()
endif()
