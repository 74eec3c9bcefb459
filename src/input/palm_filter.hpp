#pragma once
// PalmFilter: palm rejection for a pen-and-touch table, a pure function of the event
// stream (all timing comes from the events' own times, so a replayed trace is filtered
// exactly as the live session was).
//
// The pen is "near" while one is down or within pen_near_time of the last pen event of
// any phase (hover moves included: a hovering pen means a hand is resting close by).
// A touch that goes down while the pen is near is a palm when
//   - it is large: size >= palm_size (fraction of the view width), or
//   - its size is unknown (0) and it starts within palm_radius of the last pen position.
// A palm is swallowed from its down to its up/cancel (moves included). Two more cases
// end an accepted touch with a synthesized cancel (same id, last position, the time of
// the event that caused it) and swallow its remaining events:
//   - the pen goes down while the touch is active (the pen takes over the table; a
//     palm that landed before the pen was near must not keep orbiting the camera), and
//   - its reported size grows to palm_size while the pen is near (palms land
//     progressively, first contact small).
// Pen and mouse events pass through untouched; so do touch events for contacts the
// filter never saw go down. Any number of simultaneous touches is fine.
//
// Distances are in view widths (see view_units.hpp); view_aspect = width / height.
#include <cstdint>
#include <map>
#include <set>
#include <vector>

#include <glm/vec2.hpp>

#include "input/pointer_event.hpp"

namespace bs {

struct PalmFilterSettings {
  float palm_size = 0.03f;     // kPalmSize, fraction of the view width
  float palm_radius = 0.15f;   // view widths around the last pen position
  double pen_near_time = 0.5;  // seconds after the last pen event
  float view_aspect = 1.6f;    // view width / height
};

class PalmFilter {
public:
  explicit PalmFilter(PalmFilterSettings settings = {}) : m_settings(settings) {}

  // Appends what the rest of the app should see for `e` (nothing, `e`, or synthesized
  // cancels followed by `e`).
  void process(const PointerEvent& e, std::vector<PointerEvent>& out);
  std::vector<PointerEvent> process(const PointerEvent& e);

  void reset();
  bool pen_near(double time) const;
  std::size_t active_touches() const { return m_active.size(); }
  std::size_t rejected_touches() const { return m_rejected.size(); }
  const PalmFilterSettings& settings() const { return m_settings; }

private:
  void on_pen(const PointerEvent& e, std::vector<PointerEvent>& out);
  void on_touch(const PointerEvent& e, std::vector<PointerEvent>& out);
  bool is_palm(const PointerEvent& e) const;
  void cancel(std::int32_t id, glm::vec2 pos, double time, std::vector<PointerEvent>& out);

  PalmFilterSettings m_settings;
  std::set<std::int32_t> m_pens_down;
  bool m_seen_pen = false;
  double m_last_pen_time = 0.0;
  glm::vec2 m_last_pen_pos{0.0f};
  std::map<std::int32_t, glm::vec2> m_active;  // accepted touches -> last position
  std::set<std::int32_t> m_rejected;
};

}  // namespace bs
