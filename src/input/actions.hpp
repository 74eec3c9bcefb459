#pragma once
// The action vocabulary. An ActionEvent names what a control does ("tool.brush",
// "timeline.seek 1.5"), never where it sits on screen, so recorded traces survive layout
// changes and the toolbox, gestures, kiosk scripts and traces share one vocabulary.
// docs/actions.md documents every entry; a test keeps the two in step.
//
// The vocabulary is an ActionRegistry: the actions that are nobody's tool (base_actions()
// below: camera, editing, scene files, timeline, modes, kiosk) plus the rows of the tool
// table (edit/tool_table.hpp: "tool.<name>" and each tool's own actions), composed once by
// edit/action_vocabulary.hpp. Whoever validates actions - the trace reader, the UI spec
// reader, the editor - is handed that registry.
//
// Values travel as text in ActionEvent::value. Per action:
//   arity  none      the value must be empty
//          optional  empty means "not given"
//          required  must be non-empty
//   kind   text         any non-empty text without control characters (<= kMaxActionValue)
//          choice       one of `choices`
//          number       one finite decimal number >= number_min (> when min_exclusive)
//          number_pair  two finite decimal numbers separated by a space: "dx dy"
//          color        one of `choices` (a palette name) or three numbers in [0, 1]: "r g b"
// Canonical spelling of numbers is the shortest round-trip form (core/number_text.hpp),
// which is what validate_action_value returns, so a value survives a trace round trip.
// parse_action_value gives the same value typed (ActionValue): the registry parses a value
// once, and what acts on it never parses the text again.
#include <cstddef>
#include <deque>
#include <expected>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace bs {

enum class ActionArity : unsigned char { none, optional, required };
enum class ActionValueKind : unsigned char { none, text, choice, number, number_pair, color };

inline constexpr std::size_t kMaxActionValue = 4096;

struct ActionInfo {
  std::string_view name;
  ActionArity arity = ActionArity::none;
  ActionValueKind kind = ActionValueKind::none;
  std::span<const std::string_view> choices;  // kind == choice or color (palette names)
  double number_min = -1e308;                 // kind == number only
  bool min_exclusive = false;
  std::string_view description;
  // False for actions of capabilities that have not landed: they validate (a trace or a
  // layout may name them) but do nothing, and their buttons show greyed.
  bool available = true;

  bool takes_value() const { return arity != ActionArity::none; }
};

// A validated value, typed by the action's kind: `text` holds the canonical spelling for
// every kind (what traces store); `number`, `pair` or `color` the parsed numbers for those
// kinds (a palette name leaves `color_is_rgb` false and the name in `text`).
struct ActionValue {
  std::string text;
  double number = 0.0;
  glm::dvec2 pair{0.0};
  glm::vec3 color{0.0f};
  bool color_is_rgb = false;
};

class ActionRegistry {
public:
  ActionRegistry() = default;
  // Refuses (throws std::invalid_argument) a duplicate or empty name: the vocabulary is
  // assembled from tables in the code, so this is a programming error, caught by tests.
  explicit ActionRegistry(std::span<const ActionInfo> actions);
  void add(const ActionInfo& action);
  // Adds an action whose name is made at run time ("tool." + a tool table row): the
  // registry keeps the name's storage.
  void add_named(std::string name, const ActionInfo& action);

  // nullptr when `name` is not registered.
  const ActionInfo* find(std::string_view name) const;
  // Every action, in the order added.
  std::span<const ActionInfo> all() const { return m_actions; }

private:
  std::vector<ActionInfo> m_actions;
  std::deque<std::string> m_names;  // storage for add_named (stable addresses)
};

// The actions that belong to no tool, in a fixed order (grouped by prefix).
std::span<const ActionInfo> base_actions();

// Checks `value` against the action's arity and kind. Returns the canonical spelling
// (numbers in shortest form, pairs single-spaced) or a reason such as
// `"sideways" is not one of front|top|side`.
std::expected<std::string, std::string> validate_action_value(const ActionInfo& info,
                                                              std::string_view value);
// The same check, with the value typed (ActionValue::text is the canonical spelling).
std::expected<ActionValue, std::string> parse_action_value(const ActionInfo& info, std::string_view value);

const char* to_string(ActionValueKind kind);
// What the action's value must be, for messages: "a number >= 0", "one of front|top|side".
std::string describe_value(const ActionInfo& info);

}  // namespace bs
