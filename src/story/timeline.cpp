#include "story/timeline.hpp"

#include <cmath>

namespace bs {

bool Timeline::seek(double t) {
  if (!std::isfinite(t) || t < 0.0) return false;
  m_time = t;
  return true;
}

void Timeline::set_mode(StoryMode mode) {
  m_mode = mode;
  // Entering play mode is "play the story"; leaving it stops, so editing starts from a
  // still picture at the time the visitor reached.
  m_playing = mode == StoryMode::play;
}

void Timeline::step(double dt) {
  if (m_playing && std::isfinite(dt) && dt > 0.0) m_time += dt;
}

}  // namespace bs
