add_library(bs_core
  log.cpp
  job_pool.cpp
  parallel_for.cpp
  paths.cpp
  read_file.cpp
)
target_include_directories(bs_core PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(bs_core PUBLIC glm::glm Threads::Threads)
