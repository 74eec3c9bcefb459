# The story (paper 5.3): the timeline and its modes, and the player that gives every
# element's state at any story step (snapshots, exact seeking). Events' states live in the
# document (model/story.hpp); scenarios' steps arrive here with the kiosk.
add_library(bs_story
  timeline.cpp
  story_player.cpp
  story_digest.cpp
)
target_link_libraries(bs_story PUBLIC bs_anim bs_model bs_core)
