#include "input/actions.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <stdexcept>

#include "core/number_text.hpp"

namespace bs {

namespace {

constexpr std::string_view kCategories[] = {"vessel", "red_cell", "white_cell",
                                            "bacterium", "skin", "generic"};
constexpr std::string_view kPresets[] = {"front", "top", "side"};

using A = ActionArity;
using K = ActionValueKind;

// An action that takes no value.
constexpr ActionInfo plain(std::string_view name, std::string_view description, bool available = true) {
  return {name, A::none, K::none, {}, -1e308, false, description, available};
}

constexpr std::array kBaseActions = {
    ActionInfo{"shape.category", A::required, K::choice, kCategories, -1e308, false,
               "Sets the category of the shape being made."},
    plain("shape.commit", "Finishes the shape being sketched and builds its 3D geometry."),
    ActionInfo{"shape.import", A::required, K::text, {}, -1e308, false,
               "Imports a glTF/GLB mesh as a shape of the current category, centred on the camera target; the value "
               "is a path, or a name under content/assets/ (e.g. \"bacterium.glb\")."},
    plain("shape.select", "Selects the shape under the last pointer position, or clears the selection when there is none.",
          false),
    plain("edit.undo", "Undoes the last scene command."),
    plain("edit.redo", "Redoes the last undone scene command."),
    plain("edit.clear", "Removes every element of the scene (undoable)."),
    plain("timeline.play", "Starts playing the story from the current time."),
    plain("timeline.pause", "Pauses the story."),
    plain("timeline.toggle", "Play if paused, pause if playing."),
    ActionInfo{"timeline.seek", A::required, K::number, {}, 0.0, false,
               "Moves the story time to the value, in seconds (>= 0)."},
    plain("timeline.add_event", "Adds a story event at the current time, recording every element's state."),
    ActionInfo{"timeline.remove_event", A::required, K::number, {}, 1.0, false,
               "Removes the event with this id (the motions attached to it go with it)."},
    ActionInfo{"timeline.move_event", A::required, K::number_pair, {}, -1e308, false,
               "Moves an event: \"<event id> <seconds>\"; it records the story's state at its new time."},
    ActionInfo{"timeline.goto_event", A::required, K::number, {}, 1.0, false,
               "Moves the playhead to the event with this id, where every element takes its recorded state."},
    plain("mode.create", "Switches to creation mode (editing; periodic animations keep running)."),
    plain("mode.play", "Switches to play mode and plays: editing is off, pointer drags navigate."),
    plain("camera.reset", "Returns the camera to the scene's home view."),
    ActionInfo{"camera.preset", A::required, K::choice, kPresets, -1e308, false,
               "Moves the camera to a preset view."},
    ActionInfo{"camera.orbit", A::required, K::number_pair, {}, -1e308, false,
               "Orbits the camera by \"dx dy\", in view-width units of pointer motion."},
    ActionInfo{"camera.zoom", A::required, K::number, {}, 0.0, true,
               "Zooms by the factor (> 0); > 1 moves closer, as fingers spreading apart; past the nearest distance "
               "it flies forward."},
    ActionInfo{"camera.pan", A::required, K::number_pair, {}, -1e308, false,
               "Pans the camera by \"dx dy\", in view-width units of pointer motion."},
    ActionInfo{"scene.export_gltf", A::optional, K::text, {}, -1e308, false,
               "Exports the scene as glTF 2.0; the value is the output path (default: out/biosketch-scene.glb)."},
    ActionInfo{"scene.save", A::optional, K::text, {}, -1e308, false,
               "Saves the scene document; the value is a path (default: the current document)."},
    ActionInfo{"scene.load", A::optional, K::text, {}, -1e308, false,
               "Loads a scene document; the value is a path (default: the current document)."},
    ActionInfo{"kiosk.scenario", A::required, K::text, {}, -1e308, false,
               "Loads the named preset scenario from content/.", false},
    plain("kiosk.attract", "Enters the kiosk's attract loop (as after the idle timeout).", false),
};

std::string join_choices(std::span<const std::string_view> choices) {
  std::string out;
  for (std::size_t i = 0; i < choices.size(); ++i) {
    if (i) out += '|';
    out += choices[i];
  }
  return out;
}


}  // namespace

ActionRegistry::ActionRegistry(std::span<const ActionInfo> actions) {
  for (const ActionInfo& a : actions) add(a);
}

void ActionRegistry::add(const ActionInfo& action) {
  if (action.name.empty() || find(action.name))
    throw std::invalid_argument("action registry: duplicate or empty action name '" + std::string(action.name) + "'");
  m_actions.push_back(action);
}

void ActionRegistry::add_named(std::string name, const ActionInfo& action) {
  m_names.push_back(std::move(name));
  ActionInfo a = action;
  a.name = m_names.back();
  add(a);
}

const ActionInfo* ActionRegistry::find(std::string_view name) const {
  for (const ActionInfo& a : m_actions)
    if (a.name == name) return &a;
  return nullptr;
}

std::span<const ActionInfo> base_actions() { return kBaseActions; }

const char* to_string(ActionValueKind kind) {
  switch (kind) {
    case K::none: return "none";
    case K::text: return "text";
    case K::choice: return "choice";
    case K::number: return "number";
    case K::number_pair: return "number pair";
    case K::color: return "colour";
  }
  return "?";
}

std::string describe_value(const ActionInfo& info) {
  switch (info.kind) {
    case K::none: return "no value";
    case K::text: return "a text value";
    case K::choice: return "one of " + join_choices(info.choices);
    case K::number:
      if (info.number_min <= -1e308) return "a number";
      return std::string("a number ") + (info.min_exclusive ? "> " : ">= ") + format_double(info.number_min);
    case K::number_pair: return "two numbers \"dx dy\"";
    case K::color: return "one of " + join_choices(info.choices) + " or \"r g b\" in [0, 1]";
  }
  return "?";
}

std::expected<std::string, std::string> validate_action_value(const ActionInfo& info,
                                                              std::string_view value) {
  auto v = parse_action_value(info, value);
  if (!v) return std::unexpected(std::move(v.error()));
  return std::move(v->text);
}

std::expected<ActionValue, std::string> parse_action_value(const ActionInfo& info, std::string_view value) {
  ActionValue out;
  if (value.empty()) {
    if (info.arity == A::required) return std::unexpected(std::string("a value is required"));
    return out;
  }
  if (info.arity == A::none) return std::unexpected(std::string("takes no value"));
  if (value.size() > kMaxActionValue)
    return std::unexpected("value is longer than " + std::to_string(kMaxActionValue) + " bytes");

  // Two or three space-separated finite numbers (pairs and colours).
  auto numbers = [&](std::size_t n, double* out_values) {
    std::string_view rest = value;
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t space = i + 1 < n ? rest.find(' ') : rest.size();
      if (space == std::string_view::npos) return false;
      const auto v = parse_finite_number(rest.substr(0, space));
      if (!v) return false;
      out_values[i] = *v;
      rest = space < rest.size() ? rest.substr(space + 1) : std::string_view{};
    }
    return true;
  };

  switch (info.kind) {
    case K::none:
      return std::unexpected(std::string("takes no value"));
    case K::text:
      // Control characters in a path or name are never intended and break log lines.
      if (std::any_of(value.begin(), value.end(),
                      [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; }))
        return std::unexpected(std::string("value contains control characters"));
      if (!is_valid_utf8(value)) return std::unexpected(std::string("value is not valid UTF-8"));
      out.text = value;
      return out;
    case K::choice:
      for (std::string_view c : info.choices)
        if (c == value) {
          out.text = value;
          return out;
        }
      return std::unexpected(quoted_excerpt(value) + " is not one of " + join_choices(info.choices));
    case K::number: {
      const auto v = parse_finite_number(value);
      if (!v) return std::unexpected(quoted_excerpt(value) + " is not a finite number");
      const bool low = info.min_exclusive ? !(*v > info.number_min) : *v < info.number_min;
      if (low)
        return std::unexpected(format_double(*v) + " must be " +
                               (info.min_exclusive ? "> " : ">= ") +
                               format_double(info.number_min));
      out.number = *v;
      out.text = format_double(*v);
      return out;
    }
    case K::number_pair: {
      if (value.find(' ') == std::string_view::npos)
        return std::unexpected(quoted_excerpt(value) + " is not two numbers \"dx dy\"");
      double v[2];
      if (!numbers(2, v)) return std::unexpected(quoted_excerpt(value) + " is not two finite numbers \"dx dy\"");
      out.pair = {v[0], v[1]};
      out.text = format_double(v[0]) + " " + format_double(v[1]);
      return out;
    }
    case K::color: {
      for (std::string_view c : info.choices)
        if (c == value) {
          out.text = value;
          return out;
        }
      double v[3];
      if (!numbers(3, v) || std::any_of(v, v + 3, [](double x) { return x < 0.0 || x > 1.0; }))
        return std::unexpected(quoted_excerpt(value) + " is not one of " + join_choices(info.choices) +
                               " nor \"r g b\" with each in [0, 1]");
      out.color = {float(v[0]), float(v[1]), float(v[2])};
      out.color_is_rgb = true;
      out.text = format_double(v[0]) + " " + format_double(v[1]) + " " + format_double(v[2]);
      return out;
    }
  }
  return std::unexpected(std::string("unknown value kind"));
}

}  // namespace bs
