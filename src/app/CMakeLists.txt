# The app is the GL side's top: main, live loop, headless replay, render benchmarks.
add_library(bs_app
  cli.cpp
  session.cpp
  frame.cpp
  load_trace_or_report.cpp
  headless.cpp
  live.cpp
  bench_render.cpp
)
target_link_libraries(bs_app
  PUBLIC bs_core bs_input bs_edit bs_ui bs_render bs_platform bs_bench
  PRIVATE SDL2::SDL2 PkgConfig::GLES)

add_executable(biosketch main.cpp)
target_link_libraries(biosketch PRIVATE bs_app)
