#pragma once
// Device-neutral input. Every backend (SDL mouse and finger events, libinput tablet tools
// and touch, a replayed trace) produces these; nothing past the platform layer knows
// which device a contact came from beyond its source tag.
#include <cstdint>
#include <string>
#include <variant>

#include <glm/vec2.hpp>

namespace bs {

enum class PointerSource : std::uint8_t { pen, touch, mouse };
enum class PointerPhase : std::uint8_t { down, move, up, cancel };

// Buttons held during a contact (PointerEvent::buttons, a bit set). A mouse contact starts
// at its first button press and ends when the last is released; its moves carry the
// buttons held then. Pen: the tip is primary, the barrel buttons secondary and middle.
// Touch: always primary. A pen or mouse moving while it is not down (a hover) holds none:
// 0. Traces store them from version 2 on (docs/trace-format.md).
inline constexpr std::uint8_t kButtonPrimary = 1;    // left mouse button, pen tip, finger
inline constexpr std::uint8_t kButtonSecondary = 2;  // right mouse button, pen's lower barrel button
inline constexpr std::uint8_t kButtonMiddle = 4;     // middle mouse button, pen's upper barrel button
inline constexpr std::uint8_t kAllButtons = kButtonPrimary | kButtonSecondary | kButtonMiddle;

// Keyboard modifiers held during the event (PointerEvent::modifiers, a bit set).
inline constexpr std::uint8_t kModShift = 1;
inline constexpr std::uint8_t kModCtrl = 2;
inline constexpr std::uint8_t kModAlt = 4;
inline constexpr std::uint8_t kAllModifiers = kModShift | kModCtrl | kModAlt;

struct PointerEvent {
  std::int32_t id = 0;  // stable for one contact from down to up/cancel
  PointerSource source = PointerSource::mouse;
  PointerPhase phase = PointerPhase::move;
  glm::vec2 pos{0.0f};     // normalised to the view: [0,1] x [0,1], origin top left
  float pressure = 1.0f;   // [0,1]; mouse and touch without pressure report 1
  double time = 0.0;       // seconds, on the simulation clock once it reaches the core
  glm::vec2 tilt{0.0f};    // pen tilt in degrees (x, y); 0 when unknown
  bool eraser = false;     // the pen's eraser end is in use
  float size = 0.0f;       // contact major axis as a fraction of the view width; 0 unknown
  std::uint8_t buttons = kButtonPrimary;  // held buttons (see above); on `up`, those held just before
  std::uint8_t modifiers = 0;             // keyboard modifiers
};

// What a UI control does, by name ("tool.brush", "timeline.play", "edit.undo", ...), so
// that traces name intentions rather than screen positions and survive layout changes.
// The names are listed in input/actions.hpp and docs/actions.md.
struct ActionEvent {
  std::string name;
  std::string value;  // optional argument, e.g. a camera preset name or a seek time
  double time = 0.0;
};

using InputEvent = std::variant<PointerEvent, ActionEvent>;

inline double event_time(const InputEvent& e) {
  return std::visit([](const auto& x) { return x.time; }, e);
}

const char* to_string(PointerSource s);
const char* to_string(PointerPhase p);

}  // namespace bs
