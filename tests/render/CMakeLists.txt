# Render tests: EGL surfaceless (Mesa) into an offscreen target, GLES capped at 3.0.
# egl_surfaceless.cpp is compiled in directly so the test does not pull in SDL/libinput.
add_executable(test_render
  render_test.cpp
  shape_render_test.cpp
  point_render_test.cpp
  moving_render_test.cpp
  text_render_test.cpp
  ${CMAKE_SOURCE_DIR}/tests/util/image_compare.cpp
  ${CMAKE_SOURCE_DIR}/src/platform/egl_surfaceless.cpp
)
target_link_libraries(test_render PRIVATE bs_render bs_ui bs_test_util OpenGL::EGL GTest::gtest_main)
target_compile_definitions(test_render PRIVATE BIOSKETCH_RENDER_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
gtest_discover_tests(test_render DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "MESA_GLES_VERSION_OVERRIDE=3.0;MESA_SHADER_CACHE_DISABLE=true")

# The fibre pass (render/fibre_pass.hpp). Both executables keep their golden images in
# golden/ (tests/render/golden.hpp; regenerate with BIOSKETCH_UPDATE_GOLDEN=1, look at them).
add_executable(test_fibre_render
  fibre_render_test.cpp
  ${CMAKE_SOURCE_DIR}/tests/util/image_compare.cpp
  ${CMAKE_SOURCE_DIR}/src/platform/egl_surfaceless.cpp
)
target_link_libraries(test_fibre_render PRIVATE bs_render bs_synth bs_test_util OpenGL::EGL GTest::gtest_main)
target_compile_definitions(test_fibre_render PRIVATE BIOSKETCH_RENDER_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
gtest_discover_tests(test_fibre_render DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "MESA_GLES_VERSION_OVERRIDE=3.0;MESA_SHADER_CACHE_DISABLE=true")
