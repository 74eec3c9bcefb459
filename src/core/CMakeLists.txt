add_library(bs_core
  log.cpp
  job_pool.cpp
  parallel_for.cpp
  paths.cpp
  number_text.cpp
  read_file.cpp
  atomic_file.cpp
  json_reader.cpp
)
target_include_directories(bs_core PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_BINARY_DIR}/generated)
# nlohmann_json is header-only; json_reader.hpp exposes its tree type.
target_link_libraries(bs_core PUBLIC glm::glm Threads::Threads nlohmann_json::nlohmann_json)
