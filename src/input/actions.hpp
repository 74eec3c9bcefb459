#pragma once
// The registry of UI action names. An ActionEvent names what a control does
// ("tool.brush", "timeline.seek 1.5"), never where it sits on screen, so recorded traces
// survive layout changes and the toolbox, gestures, kiosk scripts and traces share one
// vocabulary. docs/actions.md documents every entry; a test keeps the two in step.
//
// Values travel as text in ActionEvent::value. Per action:
//   arity  none      the value must be empty
//          optional  empty means "not given"
//          required  must be non-empty
//   kind   text         any non-empty text without control characters (<= kMaxActionValue)
//          choice       one of `choices`
//          number       one finite decimal number >= number_min (> when min_exclusive)
//          number_pair  two finite decimal numbers separated by a space: "dx dy"
// Canonical spelling of numbers is the shortest round-trip form (core/number_text.hpp),
// which is what validate_action_value returns, so a value survives a trace round trip.
#include <cstddef>
#include <expected>
#include <span>
#include <string>
#include <string_view>

namespace bs {

enum class ActionArity : unsigned char { none, optional, required };
enum class ActionValueKind : unsigned char { none, text, choice, number, number_pair };

inline constexpr std::size_t kMaxActionValue = 4096;

struct ActionInfo {
  std::string_view name;
  ActionArity arity = ActionArity::none;
  ActionValueKind kind = ActionValueKind::none;
  std::span<const std::string_view> choices;  // kind == choice only
  double number_min = -1e308;                 // kind == number only
  bool min_exclusive = false;
  std::string_view description;

  bool takes_value() const { return arity != ActionArity::none; }
};

// nullptr when `name` is not a registered action.
const ActionInfo* find_action(std::string_view name);
// Every registered action, in a fixed order (grouped by prefix).
std::span<const ActionInfo> all_actions();

// Checks `value` against the action's arity and kind. Returns the canonical spelling
// (numbers in shortest form, pairs single-spaced) or a reason such as
// `"sideways" is not one of front|top|side`.
std::expected<std::string, std::string> validate_action_value(const ActionInfo& info,
                                                              std::string_view value);

const char* to_string(ActionValueKind kind);
// What the action's value must be, for messages: "a number >= 0", "one of front|top|side".
std::string describe_value(const ActionInfo& info);

}  // namespace bs
