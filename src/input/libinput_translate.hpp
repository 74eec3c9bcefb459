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
//             area the tablet covers, origin top left, clamped into [0,1] (a pen at a
//             tablet's edge can report slightly outside), then placed on the view through
//             TabletPlacement (below). On a kiosk board the defaults apply: the tablet covers
//             the screen and the view is the whole screen. On a desktop the tablet covers the
//             desktop and the view is a window somewhere on it: a position outside the window,
//             or one where the compositor has the pointer over another window, is not canvas
//             input (the pen is only in proximity); a contact that started inside and leaves
//             the window goes on, clamped to the view's edge.
//   pressure  clamped to [0,1]; tools without a pressure axis report 1 when the tip is
//             down, 0 otherwise. Tilt in degrees, clamped to [-90,90].
//   NaN       a sample whose position is not finite is rejected with a warning; a tip,
//             button or proximity change with a bad position keeps the last known position
//             (and is rejected only when there is none); bad pressure or tilt keep the last
//             value.
//   buttons   the tip is kButtonPrimary; the barrel buttons BTN_STYLUS and BTN_STYLUS2 are
//             kButtonSecondary and kButtonMiddle, so a barrel-button drag navigates like a
//             right or middle mouse drag; a puck's BTN_LEFT/RIGHT/MIDDLE map like a mouse's.
//             Other buttons (BTN_STYLUS3, BTN_SIDE, ...) are ignored.
//   pen       a contact follows the mouse's rule: it starts ("down") when the tip or a mapped
//             button is pressed inside the view, its moves carry the buttons held, a button
//             pressed or released while others are held is a move with the new `buttons`,
//             and it ends ("up", `buttons` those held just before) when the last is
//             released or the tool leaves proximity (a lost tip-up, a pen lifted very fast).
//             Proximity in and axis motion with nothing held, inside the view -> "move" for
//             an id that is not down (`buttons` 0): a hover, which PalmFilter counts as "pen
//             near". Buttons pressed outside the view start nothing, even once it moves in.
//   touch     down/motion/up/cancel per slot; up and cancel carry no coordinates in
//             libinput, so they use the slot's last position; frame events give nothing.
//             Motion or up for a slot that is not down is dropped with a warning.
//             Touch size is 0 (libinput 1.22 exposes no contact ellipse). Touch positions
//             are the screen's (touch is read through libinput on kiosk boards only).
//   devices   a device that goes away ends its tools' contacts with "cancel".
//
// The pointer on a desktop: the compositor also moves its pointer with the pen, and SDL2
// delivers that pointer as a plain mouse: it cannot tell a tablet from a mouse. The app
// therefore drops SDL's mouse events while pen_owns_pointer() (see there).
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <span>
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

// evdev codes of the buttons that are mapped (linux/input-event-codes.h; spelled out so
// this header needs no kernel header).
inline constexpr std::uint32_t kEvdevBtnLeft = 0x110;
inline constexpr std::uint32_t kEvdevBtnRight = 0x111;
inline constexpr std::uint32_t kEvdevBtnMiddle = 0x112;
inline constexpr std::uint32_t kEvdevBtnStylus = 0x14b;   // lower barrel button
inline constexpr std::uint32_t kEvdevBtnStylus2 = 0x14c;  // upper barrel button

// The PointerEvent button bit of a tablet tool's evdev button code; 0 for unmapped ones.
std::uint8_t tablet_button_bit(std::uint32_t evdev_code);

// A rectangle in desktop coordinates (SDL's screen coordinates: the units of display
// bounds, window positions and window sizes).
struct ScreenRect {
  double x = 0.0, y = 0.0, w = 1.0, h = 1.0;
};

// Where the view lies on the area the tablet covers. The defaults make the two the same
// (a kiosk's fullscreen window on the screen the tablet is mapped to).
struct TabletPlacement {
  ScreenRect tablet_area;        // what libinput's [0,1] x [0,1] spans
  ScreenRect view;               // the window
  bool view_has_pointer = true;  // the compositor has the pointer over the window
};

// The tablet area of a desktop: the bounding box of its displays (X servers and the usual
// Wayland compositors map a tablet that has not been configured onto the whole desktop;
// with one display that is the display). Empty or non-finite displays are skipped;
// `fallback` when none is left.
ScreenRect desktop_tablet_area(std::span<const ScreenRect> displays, const ScreenRect& fallback);

// Where `output_pos` (in [0,1] of the tablet area) lands in the view, in [0,1] of the view
// when inside it (not clamped: outside values tell that the pen is elsewhere).
glm::dvec2 tablet_to_view(glm::dvec2 output_pos, const TabletPlacement& placement);

struct RawTouch {
  RawTouchKind kind = RawTouchKind::motion;
  std::int32_t slot = 0;    // seat slot
  double x = 0.0, y = 0.0;  // [0,1] of the output; down and motion only
  double size = 0.0;        // contact major axis, fraction of the view width; 0 unknown
  std::uint64_t time_usec = 0;
};

class LibinputTranslator {
public:
  // How long after a tool's last event (tip, button, motion) it still owns the pointer
  // while it stays in proximity, and how long after it leaves proximity: see
  // pen_owns_pointer().
  static constexpr std::uint64_t kPenQuietUsec = 1'000'000;
  static constexpr std::uint64_t kProximityTrailUsec = 150'000;

  // Replaces the placement used for the following events; a placement with a non-finite
  // value or an empty rectangle is refused (the last good one stays), with a warning for
  // the first of a run of refusals.
  bool set_placement(const TabletPlacement& placement);
  const TabletPlacement& placement() const { return m_placement; }

  void translate(const RawTabletTool& raw, std::vector<PointerEvent>& out);
  void translate(const RawTouch& raw, std::vector<PointerEvent>& out);
  std::vector<PointerEvent> translate(const RawTabletTool& raw);
  std::vector<PointerEvent> translate(const RawTouch& raw);
  // The device `device` (RawTabletTool::device) went away: its tools' contacts are
  // cancelled and they are no longer in proximity.
  void device_removed(std::uint32_t device, std::vector<PointerEvent>& out);

  // Whether the system pointer is the pen's at `now_usec` (libinput's clock: microseconds
  // of CLOCK_MONOTONIC), so that the SDL mouse events of that pointer are the pen's
  // duplicates and must be dropped. Proximity is the switch: a tool has a contact open,
  // or is in proximity and sent an event within kPenQuietUsec, or left proximity within
  // kProximityTrailUsec (the compositor's last pointer events for the pen are still on
  // their way to SDL). The quiet limit is for a pen left lying on the tablet within its
  // proximity range: once it stops producing events, it produces no pointer events either,
  // and the real mouse works again.
  bool pen_owns_pointer(std::uint64_t now_usec) const;
  // Whether any tool is in proximity (a pen outside the window counts).
  bool pen_in_proximity() const;

  // Rejected samples since construction, and the warnings not yet taken (at most
  // kMaxPendingWarnings are kept; the count goes on).
  std::size_t rejected_samples() const { return m_rejected; }
  std::vector<std::string> take_warnings();
  static constexpr std::size_t kMaxPendingWarnings = 64;

private:
  struct Tool {
    std::int32_t id = 0;
    std::uint32_t device = 0;   // where it was last seen
    bool in_proximity = false;
    std::uint8_t held = 0;      // tip and mapped buttons held, PointerEvent bits
    bool contact = false;       // a contact is open in the view
    std::uint64_t last_usec = 0;
    std::optional<std::uint64_t> out_usec;  // when it last left proximity
    bool has_pos = false;
    glm::dvec2 pos{0.0};  // [0,1] of the tablet area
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

  TabletPlacement m_placement;
  bool m_placement_refused = false;  // the last placement offered was refused (and said so)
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
