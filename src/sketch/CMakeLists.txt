add_library(bs_sketch
  brush_region.cpp
  distance_transform.cpp
  medial_axis.cpp
  region_raster.cpp
  region_holes.cpp
  region_to_skeleton.cpp
  skeleton_graph.cpp
)
target_link_libraries(bs_sketch PUBLIC bs_core)
# Ink strokes: path processing and ribbon tessellation.
target_sources(bs_sketch PRIVATE stroke_path.cpp stroke_ribbon.cpp)
