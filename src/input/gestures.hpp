#pragma once
// GestureRecognizer: camera gestures from touch contacts, a pure function of the event
// stream (times come from the events), emitting the same ActionEvents a UI button or a
// trace would, so live gestures, replays and scripted camera moves share one path.
// Every contact is tracked, not only the first.
//
//   one finger   drag beyond drag_slop      -> camera.orbit "dx dy" per move (the first
//                                              one carries the motion since the down)
//   two fingers  (the two oldest contacts)  -> camera.zoom "f", f = new distance / old
//                                              distance (> 1 when spreading apart), and
//                                              camera.pan "dx dy" = motion of their centroid
//   double tap   two taps, the second down within double_tap_interval of the first up
//                and within tap_distance of it -> camera.reset
// A tap: one finger alone, down to up within tap_max_duration, never travelling past
// drag_slop. When one of the two oldest contacts lifts and two or more remain, the next
// oldest takes its place with a fresh reference (no jump); when a single finger remains
// after a two-finger gesture it does nothing until every finger has lifted, so the end
// of a pinch never turns into a sudden orbit. Cancelled contacts (palm filter) end what
// they were part of without a tap. Pen and mouse events are ignored.
//
// Deltas are in view widths (see view_units.hpp; view_aspect = width / height), written
// in the shortest exact decimal form. Non-finite positions are ignored.
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>

#include "input/pointer_event.hpp"

namespace bs {

struct GestureSettings {
  float view_aspect = 1.6f;
  float drag_slop = 0.01f;           // view widths before a press becomes a drag
  double tap_max_duration = 0.25;    // seconds
  double double_tap_interval = 0.3;  // seconds from the first tap's up to the second's down
  float tap_distance = 0.03f;        // view widths between the two taps of a double tap
  float min_pinch_distance = 1e-3f;  // view widths; closer fingers give no zoom
};

class GestureRecognizer {
public:
  explicit GestureRecognizer(GestureSettings settings = {}) : m_settings(settings) {}

  void process(const PointerEvent& e, std::vector<ActionEvent>& out);
  std::vector<ActionEvent> process(const PointerEvent& e);
  void reset();

  std::size_t touches() const { return m_touches.size(); }

private:
  enum class Mode { idle, pressed, orbit, two_finger, after_two };
  struct Touch {
    std::int32_t id = 0;
    glm::vec2 pos{0.0f};
    glm::vec2 start{0.0f};
    double start_time = 0.0;
  };

  Touch* find(std::int32_t id);
  void begin_pair();
  void on_down(const PointerEvent& e, std::vector<ActionEvent>& out);
  void on_move(const PointerEvent& e, std::vector<ActionEvent>& out);
  void on_end(const PointerEvent& e, std::vector<ActionEvent>& out);
  void emit_pair(glm::vec2 delta, const char* name, double time, std::vector<ActionEvent>& out) const;

  GestureSettings m_settings;
  std::vector<Touch> m_touches;  // oldest first
  Mode m_mode = Mode::idle;
  glm::vec2 m_orbit_ref{0.0f};
  std::int32_t m_pair[2] = {0, 0};
  glm::vec2 m_pair_ref[2] = {glm::vec2(0.0f), glm::vec2(0.0f)};
  bool m_have_tap = false;
  double m_tap_up_time = 0.0;
  glm::vec2 m_tap_pos{0.0f};
};

}  // namespace bs
