#include "input/actions.hpp"

#include <algorithm>
#include <array>
#include <cctype>

#include "core/number_text.hpp"

namespace bs {

namespace {

constexpr std::string_view kCategories[] = {"vessel", "red_cell", "white_cell",
                                            "bacterium", "skin", "generic"};
constexpr std::string_view kPresets[] = {"front", "top", "side"};

using A = ActionArity;
using K = ActionValueKind;

// An action that takes no value.
constexpr ActionInfo plain(std::string_view name, std::string_view description) {
  return {name, A::none, K::none, {}, -1e308, false, description};
}

constexpr std::array kActions = {
    plain("tool.ink", "Ink pen: plain 2D strokes drawn on the view plane (annotations)."),
    plain("tool.brush", "Region brush: paints a 2D region turned into a 3D shape; pressure scales the brush."),
    plain("tool.eraser", "Erase brush: makes the part of a membrane under the stroke invisible."),
    plain("tool.texture", "Texture exemplar: opens a square exemplar frame facing the view; pen strokes drawn in it become "
                          "the exemplar of an endless 3D field of fibres (texture.synthesize grows it)."),
    plain("tool.fill", "Container filling: a pen tap on a shape selects it as the container (a see-through window "
                       "opens in its wall there); pen strokes then paint sub-shapes inside it with the region brush; "
                       "fill.run fills it."),
    plain("tool.arrow", "Arrow: a trajectory drawn from an object, sampled by drawing time."),
    plain("tool.flow", "Flow: arrows and a line inside a container define a flow field."),
    plain("tool.gradient", "Gradient triangle: a directional force on shapes of one category."),
    plain("tool.cut", "Cut: a view-plane stroke hides what lies inside a narrow triangle at its end."),
    plain("tool.cells", "Membrane cells: taps on a surface add Voronoi-like cell kernels."),
    plain("tool.navigate", "Navigate: pointer drags move the camera instead of drawing."),
    ActionInfo{"shape.category", A::required, K::choice, kCategories, -1e308, false,
               "Sets the category of the shape being made (and of the selected one)."},
    plain("shape.commit", "Finishes the shape being sketched and builds its 3D geometry."),
    ActionInfo{"shape.import", A::required, K::text, {}, -1e308, false,
               "Imports a glTF/GLB mesh as a shape of the current category, centred on the camera target; the value "
               "is a path, or a name under content/assets/ (e.g. \"bacterium.glb\")."},
    plain("shape.select", "Selects the shape under the last pointer position, or clears the selection when there is none."),
    ActionInfo{"texture.color", A::required, K::text, {}, -1e308, false,
               "Colour of the next exemplar strokes: a palette name (ink, collagen, elastin, reticular, muscle, nerve) or "
               "\"r g b\", linear, each in [0, 1]."},
    plain("texture.synthesize", "Grows the exemplar being sketched into an endless 3D field of fibres (2D synthesis, 3D "
                                "lift, layers in depth) and dolly-zooms from the sketching view into it."),
    ActionInfo{"texture.k", A::required, K::number, {}, 1.0, false,
               "Sets k, the size of the synthesis domain in exemplar frames along each side (default 4), of the "
               "latest fibre field."},
    plain("fill.run", "Fills the selected container with clones of the sub-shapes inside it (paper 4.2)."),
    plain("edit.undo", "Undoes the last scene command."),
    plain("edit.redo", "Redoes the last undone scene command."),
    plain("edit.clear", "Removes every element of the scene (undoable)."),
    plain("timeline.play", "Starts playing the story from the current time."),
    plain("timeline.pause", "Pauses the story."),
    plain("timeline.toggle", "Play if paused, pause if playing."),
    ActionInfo{"timeline.seek", A::required, K::number, {}, 0.0, false,
               "Moves the story time to the value, in seconds (>= 0)."},
    plain("timeline.add_event", "Adds a story event at the current time, recording every element's state."),
    plain("mode.create", "Switches to creation mode (editing; periodic animations keep running)."),
    plain("mode.play", "Switches to play mode (the story plays, editing is off)."),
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
               "Loads the named preset scenario from content/."},
    plain("kiosk.attract", "Enters the kiosk's attract loop (as after the idle timeout)."),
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

const ActionInfo* find_action(std::string_view name) {
  for (const ActionInfo& a : kActions)
    if (a.name == name) return &a;
  return nullptr;
}

std::span<const ActionInfo> all_actions() { return kActions; }

const char* to_string(ActionValueKind kind) {
  switch (kind) {
    case K::none: return "none";
    case K::text: return "text";
    case K::choice: return "choice";
    case K::number: return "number";
    case K::number_pair: return "number pair";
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
  }
  return "?";
}

std::expected<std::string, std::string> validate_action_value(const ActionInfo& info,
                                                              std::string_view value) {
  if (value.empty()) {
    if (info.arity == A::required) return std::unexpected(std::string("a value is required"));
    return std::string();
  }
  if (info.arity == A::none) return std::unexpected(std::string("takes no value"));
  if (value.size() > kMaxActionValue)
    return std::unexpected("value is longer than " + std::to_string(kMaxActionValue) + " bytes");

  switch (info.kind) {
    case K::none:
      return std::unexpected(std::string("takes no value"));
    case K::text:
      // Control characters in a path or name are never intended and break log lines.
      if (std::any_of(value.begin(), value.end(),
                      [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; }))
        return std::unexpected(std::string("value contains control characters"));
      if (!is_valid_utf8(value)) return std::unexpected(std::string("value is not valid UTF-8"));
      return std::string(value);
    case K::choice:
      for (std::string_view c : info.choices)
        if (c == value) return std::string(value);
      return std::unexpected(quoted_excerpt(value) + " is not one of " + join_choices(info.choices));
    case K::number: {
      const auto v = parse_finite_number(value);
      if (!v) return std::unexpected(quoted_excerpt(value) + " is not a finite number");
      const bool low = info.min_exclusive ? !(*v > info.number_min) : *v < info.number_min;
      if (low)
        return std::unexpected(format_double(*v) + " must be " +
                               (info.min_exclusive ? "> " : ">= ") +
                               format_double(info.number_min));
      return format_double(*v);
    }
    case K::number_pair: {
      const std::size_t space = value.find(' ');
      if (space == std::string_view::npos)
        return std::unexpected(quoted_excerpt(value) + " is not two numbers \"dx dy\"");
      const auto a = parse_finite_number(value.substr(0, space));
      const auto b = parse_finite_number(value.substr(space + 1));
      if (!a || !b) return std::unexpected(quoted_excerpt(value) + " is not two finite numbers \"dx dy\"");
      return format_double(*a) + " " + format_double(*b);
    }
  }
  return std::unexpected(std::string("unknown value kind"));
}

}  // namespace bs
