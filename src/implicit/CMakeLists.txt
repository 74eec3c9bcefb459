add_library(bs_implicit
  primitive.cpp
  primitive_batch.cpp
  field.cpp
)
target_link_libraries(bs_implicit PUBLIC bs_core)
