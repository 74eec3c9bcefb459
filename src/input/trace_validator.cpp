#include "input/trace_validator.hpp"

#include <cmath>

#include "input/actions.hpp"
#include "core/number_text.hpp"

namespace bs {

namespace {

std::string id_text(std::int32_t id) { return std::to_string(id); }

std::optional<std::string> check_unit(double v) {
  if (!std::isfinite(v)) return format_double(v) + " is not a finite number";
  if (v < 0.0 || v > 1.0) return format_double(v) + " is outside [0,1]";
  return std::nullopt;
}

std::optional<std::string> check_time(double t) {
  if (!std::isfinite(t)) return format_double(t) + " is not a finite number";
  if (t < 0.0) return format_double(t) + " is negative";
  return std::nullopt;
}

std::optional<std::string> check_tilt(double degrees) {
  if (!std::isfinite(degrees)) return format_double(degrees) + " is not a finite number";
  if (degrees < -90.0 || degrees > 90.0) return format_double(degrees) + " is outside [-90,90]";
  return std::nullopt;
}

// The buttons a pointer may hold (pointer_event.hpp), as every input backend sets them:
// only the known bits; a finger only the primary; a hover none (a press starts a contact,
// its "down"); a contact at least one from its down to its up or cancel.
std::optional<std::string> check_buttons(const PointerEvent& e, bool hover) {
  const std::string b = std::to_string(e.buttons);
  if (e.buttons & ~kAllButtons)
    return b + " has a bit that is not a button (1 primary, 2 secondary, 4 middle)";
  if (e.source == PointerSource::touch && e.buttons != kButtonPrimary)
    return b + ", but a touch holds only the primary button (1)";
  if (hover && e.buttons != 0) return b + ", but a hover holds no button (pressing one starts a contact: \"down\")";
  if (!hover && e.buttons == 0)
    return "0, but a contact holds at least one button from its \"down\" to its \"up\" or \"cancel\" "
           "(which carry those it held)";
  return std::nullopt;
}

}  // namespace

std::optional<TraceIssue> TraceValidator::check_pointer(const PointerEvent& e) const {
  if (auto r = check_unit(e.pos.x)) return TraceIssue{"x", *r};
  if (auto r = check_unit(e.pos.y)) return TraceIssue{"y", *r};
  if (auto r = check_unit(e.pressure)) return TraceIssue{"p", *r};
  if (auto r = check_unit(e.size)) return TraceIssue{"size", *r};
  if (e.source != PointerSource::pen) {
    if (e.eraser) return TraceIssue{"eraser", "only a pen has an eraser"};
    if (e.tilt != glm::vec2(0.0f)) return TraceIssue{"tilt", "only a pen has a tilt"};
  } else {
    if (auto r = check_tilt(e.tilt.x)) return TraceIssue{"tilt[0]", *r};
    if (auto r = check_tilt(e.tilt.y)) return TraceIssue{"tilt[1]", *r};
  }

  if (e.modifiers & ~kAllModifiers)
    return TraceIssue{"modifiers", std::to_string(e.modifiers) +
                                       " has a bit that is not a modifier (1 Shift, 2 Ctrl, 4 Alt)"};

  const auto it = m_down.find(e.id);
  const bool is_down = it != m_down.end();
  const char* phase = to_string(e.phase);
  if (is_down && it->second != e.source)
    return TraceIssue{"type", "id " + id_text(e.id) + " is down as a " + to_string(it->second) +
                                  ", not a " + to_string(e.source)};
  switch (e.phase) {
    case PointerPhase::down:
      if (is_down)
        return TraceIssue{"phase", std::string("\"down\" for id ") + id_text(e.id) +
                                       ", which is already down"};
      break;
    case PointerPhase::move:
      // A pen or mouse moving with nothing pressed is hovering; a finger cannot hover.
      if (!is_down && e.source == PointerSource::touch)
        return TraceIssue{"phase", "\"move\" for touch id " + id_text(e.id) + ", which is not down"};
      break;
    case PointerPhase::up:
    case PointerPhase::cancel:
      if (!is_down)
        return TraceIssue{"phase", std::string("\"") + phase + "\" for id " + id_text(e.id) +
                                       ", which is not down"};
      break;
  }
  // After the phase rules: a hover is a move of a contact that is not down.
  if (auto r = check_buttons(e, e.phase == PointerPhase::move && !is_down)) return TraceIssue{"buttons", *r};
  return std::nullopt;
}

std::optional<TraceIssue> TraceValidator::accept(InputEvent& event) {
  const double t = event_time(event);
  if (auto r = check_time(t)) return TraceIssue{"t", *r};
  if (t < m_last_time)
    return TraceIssue{"t", format_double(t) + " is earlier than the previous event's " +
                               format_double(m_last_time)};

  if (auto* p = std::get_if<PointerEvent>(&event)) {
    if (auto issue = check_pointer(*p)) return issue;
    if (p->phase == PointerPhase::down) m_down.emplace(p->id, p->source);
    if (p->phase == PointerPhase::up || p->phase == PointerPhase::cancel) m_down.erase(p->id);
  } else {
    auto& a = std::get<ActionEvent>(event);
    const ActionInfo* info = m_actions->find(a.name);
    if (!info) return TraceIssue{"name", quoted_excerpt(a.name) + " is not a known action (docs/actions.md)"};
    auto value = validate_action_value(*info, a.value);
    if (!value) return TraceIssue{"value", a.name + ": " + value.error()};
    a.value = std::move(*value);
  }
  m_last_time = t;
  return std::nullopt;
}

std::optional<PointerSource> TraceValidator::down_source(std::int32_t id) const {
  const auto it = m_down.find(id);
  if (it == m_down.end()) return std::nullopt;
  return it->second;
}

}  // namespace bs
