#pragma once
// The story's clock and mode (paper 5.3): where the playhead is, whether it plays, and
// whether the table is in creation or play mode. Plain state, advanced by the editor's
// fixed simulation step (never by the wall clock), so a replayed trace plays the same.
//
// Modes. Creation mode: the tools edit; the story may play or be paused (periodic
// animations run either way once they exist). Play mode: the story plays from the chosen
// time and editing is off (pointer drags navigate); mode.create returns to editing.
// Time is in seconds, >= 0 and finite; seek() refuses anything else.
namespace bs {

enum class StoryMode : unsigned char { create, play };

class Timeline {
public:
  double time() const { return m_time; }
  bool playing() const { return m_playing; }
  StoryMode mode() const { return m_mode; }
  bool editing() const { return m_mode == StoryMode::create; }

  void play() { m_playing = true; }
  void pause() { m_playing = false; }
  void toggle() { m_playing = !m_playing; }
  // False (and nothing changes) for a time that is negative or not finite.
  bool seek(double t);
  // Play mode plays from the current time; creation mode keeps the playhead and pauses.
  void set_mode(StoryMode mode);

  // Advances the playhead by one simulation step while playing.
  void step(double dt);

private:
  double m_time = 0.0;
  bool m_playing = false;
  StoryMode m_mode = StoryMode::create;
};

}  // namespace bs
