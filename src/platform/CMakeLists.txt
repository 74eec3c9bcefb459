add_library(bs_platform
  sdl_window.cpp
  sdl_input.cpp
  watchdog.cpp
  egl_surfaceless.cpp
  libinput_source.cpp
)
target_link_libraries(bs_platform
  PUBLIC bs_core bs_input
  PRIVATE SDL2::SDL2 OpenGL::EGL PkgConfig::GLES PkgConfig::LIBINPUT PkgConfig::LIBUDEV)
if(SYSTEMD_FOUND)
  target_link_libraries(bs_platform PRIVATE PkgConfig::SYSTEMD)
  target_compile_definitions(bs_platform PRIVATE BIOSKETCH_HAVE_SYSTEMD=1)
endif()
