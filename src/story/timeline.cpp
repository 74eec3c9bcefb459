#include "story/timeline.hpp"

#include <cmath>

namespace bs {

bool Timeline::seek(double t) {
  if (!std::isfinite(t) || t < 0.0 || t > kMaxSeconds) return false;
  m_step = std::int64_t(std::llround(t * kSimHz));
  return true;
}

void Timeline::set_mode(StoryMode mode) {
  m_mode = mode;
  if (mode == StoryMode::play) m_playing = true;
}

void Timeline::advance() {
  if (m_playing) ++m_step;
}

}  // namespace bs
