# The story: timeline, modes (paper 5.3). Events with recorded states and the scenario
# steps arrive here with the story capability.
add_library(bs_story
  timeline.cpp
)
target_link_libraries(bs_story PUBLIC bs_core)
