#pragma once
// The story's clock and mode (paper 5.3): where the playhead is, whether it plays, and
// whether the table is in creation or play mode. Plain state, advanced by the editor's
// fixed simulation step (never by the wall clock), so a replayed trace plays the same.
//
// Time is counted in simulation steps (core/sim_clock.hpp), never accumulated in seconds,
// so the playhead is exactly on a step: seek() rounds to the nearest one.
//
// Modes. Creation mode: the tools edit; the story plays or is paused at will (periodic
// animations run whenever it plays). Play mode: the story plays from the chosen time and
// editing is off (pointer drags navigate); mode.create returns to editing, the story
// still playing (pause it to edit a still moment).
#include <cstdint>

#include "core/sim_clock.hpp"

namespace bs {

enum class StoryMode : unsigned char { create, play };

class Timeline {
public:
  static constexpr double kMaxSeconds = 24.0 * 3600.0;  // seek() refuses anything later

  std::int64_t step() const { return m_step; }
  double time() const { return double(m_step) * kSimStep; }
  bool playing() const { return m_playing; }
  StoryMode mode() const { return m_mode; }
  bool editing() const { return m_mode == StoryMode::create; }

  void play() { m_playing = true; }
  void pause() { m_playing = false; }
  void toggle() { m_playing = !m_playing; }
  // False (and nothing changes) for a time that is negative, not finite or past kMaxSeconds.
  bool seek(double seconds);
  void seek_step(std::int64_t step) { m_step = step < 0 ? 0 : step; }
  // Play mode plays from the current time; creation mode leaves playing as it is.
  void set_mode(StoryMode mode);

  // Advances the playhead by one simulation step while playing.
  void advance();

private:
  std::int64_t m_step = 0;
  bool m_playing = false;
  StoryMode m_mode = StoryMode::create;
};

}  // namespace bs
