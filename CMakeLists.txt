cmake_minimum_required(VERSION 3.25)
project(biosketch VERSION 0.1.0 LANGUAGES CXX)

# The core (everything but render, platform, app and ui) must build, test and
# benchmark on a machine with no SDL, EGL or GL. BIOSKETCH_CORE_ONLY proves it:
# nothing graphical is even looked for.
option(BIOSKETCH_CORE_ONLY "Build only the GL-free core, its tests and its benchmarks" OFF)
option(BIOSKETCH_TESTS "Build the test suite" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 23)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# No -march=native: the binary must run on whatever board the kiosk has.
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(Threads REQUIRED)

set(BIOSKETCH_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
configure_file(cmake/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/biosketch_version.hpp @ONLY)

# The core modules; each one's target_link_libraries line is its dependency rule.
# Order matters only in that a module comes after the ones it links.
foreach(module core input sketch implicit mesh synth model draw derive anim story io edit bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/${module}/CMakeLists.txt)
    add_subdirectory(src/${module})
  endif()
endforeach()

if(BIOSKETCH_CORE_ONLY)
  message(STATUS "biosketch: core-only build (no SDL, EGL, GL, libinput or font libraries looked for)")
else()
  find_package(SDL2 CONFIG REQUIRED)
  find_package(OpenGL REQUIRED COMPONENTS EGL)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(GLES REQUIRED IMPORTED_TARGET glesv2)
  pkg_check_modules(LIBINPUT REQUIRED IMPORTED_TARGET libinput)
  pkg_check_modules(LIBUDEV REQUIRED IMPORTED_TARGET libudev)
  pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
  find_package(meshoptimizer CONFIG REQUIRED)
  pkg_check_modules(SYSTEMD IMPORTED_TARGET libsystemd)
  # UI text (ui/text.hpp): FreeType rasterises, HarfBuzz (with its FreeType glue, hb-ft)
  # shapes, fontconfig finds the font file.
  pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)
  pkg_check_modules(HARFBUZZ REQUIRED IMPORTED_TARGET harfbuzz)
  pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig)
  message(STATUS "biosketch: full build (core + render + platform + ui + app)")
  add_subdirectory(ui)
  add_subdirectory(src/render)
  add_subdirectory(src/platform)
  add_subdirectory(src/app)
endif()

if(BIOSKETCH_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
