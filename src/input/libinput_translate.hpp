#pragma once
// The pure half of the libinput adapter: what a libinput tablet-tool or touch event
// carries, as plain structs (no libinput header, so this builds and is tested on a
// machine with no input devices), and LibinputTranslator, which turns them into
// device-neutral PointerEvents. platform/libinput_source.cpp only copies fields out of
// real events into these structs.
//
// Translation rules
//   ids       pens: one id per physical tool (serial, eraser end; per device for tools
//             without a serial), counting from kFirstPenId; touches: kTouchIdBase +
//             slot + 1 (libinput's seat slot; -1, a single-touch device, gives the base),
//             so pen and touch ids never collide.
//   time      seconds since the first event translated; never decreasing (events of two
//             devices can arrive slightly out of order).
//   position  libinput's transformed coordinates with width/height 1, i.e. [0,1] of the
//             output, origin top left; clamped into [0,1] (a pen at a tablet's edge can
//             report slightly outside).
//   pressure  clamped to [0,1]; tools without a pressure axis report 1 when down, 0 when
//             hovering. Tilt in degrees, clamped to [-90,90].
//   NaN       a sample whose position is not finite is rejected with a warning; a tip or
//             proximity change with a bad position keeps the last known position (and is
//             rejected only when there is none); bad pressure or tilt keep the last value.
//   pen       proximity in and axis motion with the tip up -> "move" for an id that is
//             not down: a hover, which PalmFilter counts as "pen near"; tip down -> down;
//             axis with the tip down -> move; tip up -> up; proximity out while down ->
//             up. Stylus buttons are not mapped to anything yet (no event).
//   touch     down/motion/up/cancel per slot; up and cancel carry no coordinates in
//             libinput, so they use the slot's last position; frame events give nothing.
//             Motion or up for a slot that is not down is dropped with a warning.
//             Touch size is 0 (libinput 1.22 exposes no contact ellipse).
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include <glm/vec2.hpp>

#include "input/pointer_event.hpp"

namespace bs {

inline constexpr std::int32_t kFirstPenId = 1;
inline constexpr std::int32_t kTouchIdBase = 1 << 20;  // every pen id is below this
inline constexpr std::int32_t kMaxTouchSlot = 1 << 16;

enum class RawTabletKind : std::uint8_t { proximity_in, proximity_out, tip_down, tip_up, axis, button };

struct RawTabletTool {
  RawTabletKind kind = RawTabletKind::axis;
  double x = 0.0, y = 0.0;  // get_x/y_transformed(ev, 1): [0,1] of the output
  bool has_pressure = false;
  double pressure = 0.0;    // [0,1]
  bool has_tilt = false;
  double tilt_x = 0.0, tilt_y = 0.0;  // degrees
  bool eraser = false;                // tool type eraser
  std::uint64_t time_usec = 0;
  std::uint64_t tool_serial = 0;  // 0 when the tool reports none
  std::uint32_t device = 0;       // distinguishes serial-less tools of different tablets
  std::uint32_t button = 0;       // kind == button: evdev code
  bool button_pressed = false;
};

enum class RawTouchKind : std::uint8_t { down, motion, up, cancel, frame };

struct RawTouch {
  RawTouchKind kind = RawTouchKind::motion;
  std::int32_t slot = 0;    // seat slot
  double x = 0.0, y = 0.0;  // [0,1] of the output; down and motion only
  double size = 0.0;        // contact major axis, fraction of the view width; 0 unknown
  std::uint64_t time_usec = 0;
};

class LibinputTranslator {
public:
  void translate(const RawTabletTool& raw, std::vector<PointerEvent>& out);
  void translate(const RawTouch& raw, std::vector<PointerEvent>& out);
  std::vector<PointerEvent> translate(const RawTabletTool& raw);
  std::vector<PointerEvent> translate(const RawTouch& raw);

  // Rejected samples since construction, and the warnings not yet taken (at most
  // kMaxPendingWarnings are kept; the count goes on).
  std::size_t rejected_samples() const { return m_rejected; }
  std::vector<std::string> take_warnings();
  static constexpr std::size_t kMaxPendingWarnings = 64;

private:
  struct Tool {
    std::int32_t id = 0;
    bool down = false;
    bool has_pos = false;
    glm::vec2 pos{0.0f};
    float pressure = 0.0f;
    glm::vec2 tilt{0.0f};
  };
  struct Slot {
    glm::vec2 pos{0.0f};
    float size = 0.0f;
  };
  using ToolKey = std::tuple<std::uint32_t, std::uint64_t, bool>;

  double time_of(std::uint64_t usec);
  void warn(std::string message);
  Tool& tool_for(const RawTabletTool& raw);

  std::map<ToolKey, Tool> m_tools;
  std::int32_t m_next_pen_id = kFirstPenId;
  std::map<std::int32_t, Slot> m_slots;  // touches down, by slot
  bool m_have_t0 = false;
  std::uint64_t m_t0 = 0;
  double m_last_time = 0.0;
  std::size_t m_rejected = 0;
  std::vector<std::string> m_warnings;
};

}  // namespace bs
