add_library(bs_bench
  bench.cpp
  core_steps.cpp
)
target_link_libraries(bs_bench PUBLIC bs_core PRIVATE bs_input bs_io bs_edit)

# The GL-free benchmark binary: the core-only build has no `biosketch`, yet the core
# must benchmark there too. `biosketch bench` runs these same steps plus the render ones.
add_executable(biosketch-core-bench core_bench_main.cpp)
target_link_libraries(biosketch-core-bench PRIVATE bs_bench)
