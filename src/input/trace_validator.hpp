#pragma once
// The rules a trace's events obey, checked one event at a time against the events before
// it: times finite, >= 0 and non-decreasing; positions, pressure and size in [0,1]; tilt
// in [-90,90] degrees; eraser and tilt only on pens; a pointer goes down before it moves
// (except pen and mouse hover moves), up or cancel; an id is down at most once at a time
// (whatever its source, so consumers may key contacts by id alone); buttons and modifiers
// only the known bits, a finger holding only the primary button, a hover no button and a
// contact at least one (pointer_event.hpp); action names registered and their values
// valid (actions.hpp).
//
// parse_trace checks each parsed event with it; TraceRecorder checks each live event so
// that what it saves always loads again.
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "input/actions.hpp"
#include "input/pointer_event.hpp"

namespace bs {

struct TraceIssue {
  std::string field;   // the place in the event at fault ("x", "phase", "tilt[1]", "value", ...)
  std::string reason;  // e.g. "1.7 is outside [0,1]"
};

class TraceValidator {
public:
  // Actions are checked against `actions` (edit/action_vocabulary.hpp), which must outlive
  // the validator.
  explicit TraceValidator(const ActionRegistry& actions) : m_actions(&actions) {}

  // Checks `event`; when it is acceptable, canonicalises an action's value in place,
  // updates the contact state and returns nullopt. A refused event changes nothing.
  std::optional<TraceIssue> accept(InputEvent& event);

  // The source of contact `id` when it is down.
  std::optional<PointerSource> down_source(std::int32_t id) const;
  double last_time() const { return m_last_time; }
  const ActionRegistry& actions() const { return *m_actions; }
  std::size_t contacts_down() const { return m_down.size(); }

private:
  std::optional<TraceIssue> check_pointer(const PointerEvent& e) const;

  const ActionRegistry* m_actions;
  double m_last_time = 0.0;
  std::map<std::int32_t, PointerSource> m_down;  // ordered: no hash-order effects
};

}  // namespace bs
